#include "process_util.hpp"

#include <dirent.h>
#include <fstream>
#include <iterator>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstring>
#include <stdexcept>
#include <thread>

namespace phri::testing {

ChildProcess::ChildProcess(const std::vector<std::string>& argv) {
  int fds[2];
  if (pipe(fds) != 0) throw std::runtime_error("pipe failed");
  pid_ = fork();
  if (pid_ == 0) {
    dup2(fds[1], STDOUT_FILENO);
    dup2(fds[1], STDERR_FILENO);
    close(fds[0]);
    close(fds[1]);
    std::vector<char*> a;
    for (const auto& s : argv) a.push_back(const_cast<char*>(s.c_str()));
    a.push_back(nullptr);
    execv(a[0], a.data());
    _exit(127);
  }
  close(fds[1]);
  fd_ = fds[0];
}

ChildProcess::~ChildProcess() {
  if (!reaped_ && pid_ > 0) {
    kill(pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
  }
  if (fd_ >= 0) close(fd_);
}

std::optional<std::string> ChildProcess::readLine(std::chrono::milliseconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    auto pos = buffer_.find('\n');
    if (pos != std::string::npos) {
      std::string line = buffer_.substr(0, pos);
      buffer_.erase(0, pos + 1);
      return line;
    }
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(end - std::chrono::steady_clock::now());
    if (left.count() <= 0 || fd_ < 0) return std::nullopt;
    pollfd p{fd_, POLLIN, 0};
    if (poll(&p, 1, static_cast<int>(left.count())) <= 0) continue;
    char buf[4096];
    ssize_t n = read(fd_, buf, sizeof buf);
    if (n <= 0) {
      close(fd_);
      fd_ = -1;
      continue;
    }
    buffer_.append(buf, static_cast<std::size_t>(n));
  }
}

void ChildProcess::signal(int sig) { kill(pid_, sig); }

std::optional<int> ChildProcess::wait(std::chrono::milliseconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  int status = 0;
  while (std::chrono::steady_clock::now() < end) {
    if (waitpid(pid_, &status, WNOHANG) == pid_) {
      reaped_ = true;
      return status;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return std::nullopt;
}

std::int64_t steadyNowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

int testDomain(int offset) {
  // PHRI_TEST_DOMAIN_BASE lets a CI run move the whole suite; each test adds its own offset.
  const char* env = std::getenv("PHRI_TEST_DOMAIN_BASE");
  const int base = env ? std::atoi(env) : 40;
  return base + offset;
}

std::string loopbackProfilesFile() { return std::string(PHRI_SOURCE_DIR) + "/deploy/fastdds/phri_profiles.xml"; }

std::vector<std::string> loopbackDds(int domain) {
  return {"--domain", std::to_string(domain), "--profiles", loopbackProfilesFile(), "--profile", "phri_loopback"};
}

std::vector<std::string> withDds(std::vector<std::string> argv, const std::vector<std::string>& dds) {
  argv.insert(argv.end(), dds.begin(), dds.end());
  argv.insert(argv.end(), {"--log-level", "info"});
  return argv;
}

int samplesOnTopic(const std::vector<std::string>& dds, const std::string& topic, double seconds) {
  std::vector<std::string> argv{PHRI_BIN, "topic", "watch", topic, "--duration", std::to_string(seconds)};
  argv.insert(argv.end(), dds.begin(), dds.end());
  ChildProcess watch(argv);
  std::string log;
  if (!waitForLine(watch, "\"event\":\"stopped\"", log, std::chrono::seconds(10))) return -1;
  const auto at = log.find("\"samples\":");
  return at == std::string::npos ? -1 : std::stoi(log.substr(at + 10));
}

pid_t findProcess(const std::string& exe, const std::string& tag) {
  DIR* d = opendir("/proc");
  pid_t found = 0;
  while (dirent* e = d ? readdir(d) : nullptr) {
    const pid_t pid = static_cast<pid_t>(std::atoi(e->d_name));
    if (pid <= 0) continue;
    std::ifstream f("/proc/" + std::to_string(pid) + "/cmdline");
    std::string cmd((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    if (cmd.find(exe) != std::string::npos && cmd.find(tag) != std::string::npos) found = pid;
  }
  if (d) closedir(d);
  return found;
}

bool waitForLine(ChildProcess& p, const std::string& needle, std::string& log, std::chrono::seconds per_line) {
  // A process that keeps talking (a deadline warning a second) must not hold a test for ever when
  // the line never comes (found: the wheel driver's test hung 5 min on a command it never got).
  const auto give_up = std::chrono::steady_clock::now() + 6 * per_line;
  while (std::chrono::steady_clock::now() < give_up) {
    auto line = p.readLine(per_line);
    if (!line) return false;
    log += *line + "\n";
    if (line->find(needle) != std::string::npos) return true;
  }
  log += "[waitForLine: no '" + needle + "' within " + std::to_string(6 * per_line.count()) + " s of lines]\n";
  return false;
}

}  // namespace phri::testing
