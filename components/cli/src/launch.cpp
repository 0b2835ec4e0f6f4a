#include "launch.hpp"

#include "phri/core/process.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sched.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <set>

namespace phri::launch {
namespace fs = std::filesystem;

void ComponentEntry::read(config::Reader& r) {
  r.required("name", name);
  r.required("executable", executable);
  r.optional("args", args);
  r.optional("config", config);
  r.optional("common_flags", common_flags);
  r.optional("ends_run", ends_run);
  r.optional("stops_last", stops_last);
  r.optional("netns", netns);
}

config::Issues ComponentEntry::validate() const {
  config::Issues is;
  config::requireThat(is, !name.empty(), "name", "must not be empty");
  config::requireThat(is, !executable.empty(), "executable", "must not be empty");
  config::requireThat(is, netns.find('/') == std::string::npos && netns != "." && netns != "..", "netns",
                      "expected a name under /run/netns, got '" + netns + "'");
  return is;
}

void SystemConfig::read(config::Reader& r) {
  r.optional("profiles", profiles);
  r.optional("profile", profile);
  r.optional("domain_id", domain_id);
  r.optional("stop_timeout_s", stop_timeout_s);
  r.optional("settle_s", settle_s);
  r.required("components", components);
}

config::Issues SystemConfig::validate() const {
  config::Issues is;
  config::requireThat(is, domain_id >= -1 && domain_id <= 232, "domain_id",
                      "expected -1 (fresh) or a domain id in [0, 232], got " + std::to_string(domain_id));
  config::requireThat(is, stop_timeout_s > 0 && stop_timeout_s <= 60, "stop_timeout_s",
                      "expected a value in (0, 60], got " + config::formatNumber(stop_timeout_s));
  config::requireThat(is, settle_s >= 0 && settle_s <= 10, "settle_s",
                      "expected a value in [0, 10], got " + config::formatNumber(settle_s));
  config::requireThat(is, !components.empty(), "components", "expected at least 1 component, got 0");
  std::set<std::string> names;
  for (std::size_t i = 0; i < components.size(); ++i)
    config::requireThat(is, names.insert(components[i].name).second,
                        "components[" + std::to_string(i) + "].name",
                        "duplicate component name '" + components[i].name + "'");
  return is;
}

namespace {
struct Child {
  std::string name;
  pid_t pid = -1;
  int fd = -1;
  std::string partial;
  bool exited = false;
  int status = 0;
  bool ends_run = false;
  bool stops_last = false;
};

std::string resolveExecutable(const std::string& exe, const std::string& self_dir) {
  if (exe.find('/') != std::string::npos) return exe;
  if (!self_dir.empty()) {
    fs::path p = fs::path(self_dir) / exe;
    if (fs::exists(p)) return p.string();
  }
  return exe;  // execvp searches PATH
}

void flushLines(Child& c, bool all) {
  std::size_t pos;
  while ((pos = c.partial.find('\n')) != std::string::npos) {
    std::printf("[%s] %s\n", c.name.c_str(), c.partial.substr(0, pos).c_str());
    c.partial.erase(0, pos + 1);
  }
  if (all && !c.partial.empty()) {
    std::printf("[%s] %s\n", c.name.c_str(), c.partial.c_str());
    c.partial.clear();
  }
  std::fflush(stdout);
}

std::string describeExit(int status) {
  if (WIFEXITED(status)) return "exited with code " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return std::string("was killed by signal ") + strsignal(WTERMSIG(status));
  return "ended";
}
}  // namespace

int freshDomain() { return 100 + static_cast<int>(getpid() % 120); }

int run(const LaunchOptions& options) {
  SystemConfig sys;
  try {
    sys = config::loadFile<SystemConfig>(options.system_file);
  } catch (const config::Error& e) {
    std::cerr << "phri launch: " << e.what() << "\n";
    return 2;
  }
  return runSystem(sys, fs::absolute(options.system_file).parent_path().string(), options);
}

int runSystem(const SystemConfig& sys, const std::string& base_dir, const LaunchOptions& options) {
  const fs::path base = base_dir;
  int domain = options.domain_id >= 0 ? options.domain_id : sys.domain_id;
  if (domain < 0) domain = freshDomain();
  std::string profiles = sys.profiles.empty() ? dds::resolveProfilesFile("") : (base / sys.profiles).string();

  installStopHandlers();
  std::vector<Child> children;
  for (const auto& c : sys.components) {
    std::vector<std::string> argv{resolveExecutable(c.executable, options.self_dir)};
    argv.insert(argv.end(), c.args.begin(), c.args.end());
    if (!c.config.empty()) {
      argv.push_back("--config");
      argv.push_back((base / c.config).string());
    }
    if (c.common_flags) {
      argv.insert(argv.end(), {"--domain", std::to_string(domain), "--log-level", options.log_level});
      if (!sys.profile.empty()) argv.insert(argv.end(), {"--profile", sys.profile});
      if (!profiles.empty()) argv.insert(argv.end(), {"--profiles", profiles});
    }
    int fds[2];
    if (pipe(fds) != 0) { std::perror("pipe"); return 1; }
    const pid_t launcher = getpid();
    pid_t pid = fork();
    if (pid == 0) {
      // A component dies with its launcher (SIGKILLed included): SIGTERM, so it stops the way it
      // always stops, its safe stop first. The check after it covers a launcher that died before.
      prctl(PR_SET_PDEATHSIG, SIGTERM);
      if (getppid() != launcher) _exit(1);
      // Its own process group: a Ctrl-C on the terminal reaches the launcher only, which stops the
      // components in order (the controllers first, the hardware after them).
      setpgid(0, 0);
      dup2(fds[1], STDOUT_FILENO);
      dup2(fds[1], STDERR_FILENO);
      close(fds[0]);
      close(fds[1]);
      setenv("PHRI_DOMAIN_ID", std::to_string(domain).c_str(), 1);
      // Another host, emulated: the component's sockets live in its own network namespace (its
      // shared-memory segments do not: a profile without shared memory keeps every sample on the wire).
      if (!c.netns.empty()) {
        const std::string path = "/run/netns/" + c.netns;
        const int ns = open(path.c_str(), O_RDONLY | O_CLOEXEC);
        if (ns < 0 || setns(ns, CLONE_NEWNET) != 0) {
          std::fprintf(stderr, "cannot enter network namespace '%s' (%s): %s\n", c.netns.c_str(), path.c_str(),
                       std::strerror(errno));
          _exit(127);
        }
        close(ns);
      }
      // Nothing of the launcher's but stdio: its DDS participant's sockets (phri run records the
      // run) were inherited by every component, so datagrams for the run's participant id went to
      // whichever process read first, and the other children's output pipes too.
      close_range(3, ~0U, 0);
      std::vector<char*> cargv;
      for (auto& a : argv) cargv.push_back(a.data());
      cargv.push_back(nullptr);
      execvp(cargv[0], cargv.data());
      std::fprintf(stderr, "cannot start '%s': %s\n", cargv[0], std::strerror(errno));
      _exit(127);
    }
    close(fds[1]);
    fcntl(fds[0], F_SETFL, O_NONBLOCK);
    children.push_back({c.name, pid, fds[0], "", false, 0, c.ends_run, c.stops_last});
  }
  std::printf("[launch] %zu component(s) on domain %d\n", children.size(), domain);
  std::fflush(stdout);

  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  std::string failure;
  bool interrupted = false;
  // Stopping in phases: the controllers (SIGTERM: each sends its safe stop), then, once they have
  // exited and settle_s has passed, the stops_last ones (the hardware or its simulator).
  enum class Phase { Running, Controllers, Settling, Last } phase = Phase::Running;
  const bool staged = std::any_of(children.begin(), children.end(), [](const Child& c) { return c.stops_last; });
  Clock::time_point stop_deadline{}, settle_until{};
  auto signalPhase = [&](bool last) {
    for (auto& c : children)
      if (!c.exited && c.stops_last == last) kill(c.pid, SIGTERM);
    stop_deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                       std::chrono::duration<double>(sys.stop_timeout_s));
  };
  auto beginStop = [&](const std::string& why) {
    if (phase != Phase::Running) return;
    std::printf("[launch] stopping: %s\n", why.c_str());
    std::fflush(stdout);
    phase = staged ? Phase::Controllers : Phase::Last;
    signalPhase(false);
    if (!staged) signalPhase(true);
  };
  auto allExited = [&](bool last) {
    return std::all_of(children.begin(), children.end(), [&](const Child& c) { return c.exited || c.stops_last != last; });
  };

  for (;;) {
    std::vector<pollfd> pfds;
    for (auto& c : children)
      if (c.fd >= 0) pfds.push_back({c.fd, POLLIN, 0});
    poll(pfds.data(), pfds.size(), 20);
    char buf[4096];
    for (auto& c : children) {
      if (c.fd < 0) continue;
      for (;;) {
        ssize_t n = read(c.fd, buf, sizeof buf);
        if (n > 0) { c.partial.append(buf, static_cast<std::size_t>(n)); continue; }
        if (n == 0) { close(c.fd); c.fd = -1; }
        break;
      }
      flushLines(c, c.fd < 0);
    }
    for (auto& c : children) {
      if (c.exited) continue;
      if (waitpid(c.pid, &c.status, WNOHANG) == c.pid) {
        c.exited = true;
        const bool finished = c.ends_run && WIFEXITED(c.status) && WEXITSTATUS(c.status) == 0;
        if (phase == Phase::Running && finished) {
          beginStop("'" + c.name + "' finished");
        } else if (phase == Phase::Running && options.keep_going) {
          if (failure.empty()) failure = "component '" + c.name + "' " + describeExit(c.status);
          std::printf("[launch] component '%s' %s: the others keep running (keep going)\n", c.name.c_str(),
                      describeExit(c.status).c_str());
          std::fflush(stdout);
        } else if (phase == Phase::Running) {
          if (failure.empty()) failure = "component '" + c.name + "' " + describeExit(c.status);
          beginStop("component '" + c.name + "' " + describeExit(c.status));
        }
      }
    }
    bool all_done = true;
    for (auto& c : children) all_done = all_done && c.exited && c.fd < 0;
    if (all_done) break;
    if (phase == Phase::Running && stopRequested()) interrupted = true, beginStop("interrupted");
    if (phase == Phase::Running && options.duration_s > 0 &&
        Clock::now() - start >= std::chrono::duration<double>(options.duration_s))
      beginStop("duration reached");
    if (phase == Phase::Controllers && allExited(false)) {
      phase = Phase::Settling;
      settle_until = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(sys.settle_s));
      stop_deadline = Clock::now() + std::chrono::hours(1);
    }
    if (phase == Phase::Settling && Clock::now() >= settle_until) {
      phase = Phase::Last;
      signalPhase(true);
    }
    if (phase != Phase::Running && Clock::now() > stop_deadline) {
      for (auto& c : children)
        if (!c.exited && (phase == Phase::Last || !c.stops_last)) {
          std::printf("[launch] '%s' did not stop in %.1f s: SIGKILL\n", c.name.c_str(), sys.stop_timeout_s);
          kill(c.pid, SIGKILL);
          if (failure.empty()) failure = "component '" + c.name + "' did not stop on SIGTERM";
        }
      stop_deadline = Clock::now() + std::chrono::hours(1);
    }
  }
  // A component that fails during a requested stop is a failure too.
  for (auto& c : children) {
    bool clean = WIFEXITED(c.status) && WEXITSTATUS(c.status) == 0;
    if (!clean && failure.empty()) failure = "component '" + c.name + "' " + describeExit(c.status);
  }
  if (!failure.empty()) {
    std::printf("[launch] FAILED: %s\n", failure.c_str());
    return 1;
  }
  if (interrupted) {
    std::printf("[launch] interrupted: all components stopped\n");
    return 130;
  }
  std::printf("[launch] all components stopped cleanly\n");
  return 0;
}

}  // namespace phri::launch
