// A component under a stand-in for systemd's service manager (Type=notify, WatchdogSec=): a
// datagram socket in NOTIFY_SOCKET receives READY=1 once phri-arm-control is active, WATCHDOG=1
// from its control loop at half of WATCHDOG_USEC, none while the loop is stopped (SIGSTOP: a hung
// loop, which systemd would kill and restart), again after SIGCONT, and STOPPING=1 on SIGTERM.
#include "process_util.hpp"

#include <gtest/gtest.h>

#include <csignal>
#include <cstdlib>
#include <string>
#include <sys/socket.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace {
using namespace phri::testing;

class NotifySocket {
 public:
  explicit NotifySocket(const std::string& path) : path_(path) {
    ::unlink(path_.c_str());
    fd_ = ::socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    sockaddr_un a{};
    a.sun_family = AF_UNIX;
    std::snprintf(a.sun_path, sizeof a.sun_path, "%s", path_.c_str());
    bound_ = fd_ >= 0 && ::bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
  }
  ~NotifySocket() {
    if (fd_ >= 0) ::close(fd_);
    ::unlink(path_.c_str());
  }
  bool bound() const { return bound_; }
  // The datagrams received within `for_ms`.
  std::vector<std::string> collect(int for_ms) {
    std::vector<std::string> got;
    const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(for_ms);
    while (std::chrono::steady_clock::now() < until) {
      timeval tv{0, 20000};
      ::setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
      char buf[512];
      const ssize_t n = ::recv(fd_, buf, sizeof buf, 0);
      if (n > 0) got.emplace_back(buf, static_cast<std::size_t>(n));
    }
    return got;
  }
  // Waits up to for_ms for a datagram containing `needle`.
  bool waitFor(const std::string& needle, int for_ms, std::string* seen = nullptr) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(for_ms);
    while (std::chrono::steady_clock::now() < until)
      for (const auto& d : collect(50)) {
        if (seen) *seen += d + "|";
        if (d.find(needle) != std::string::npos) return true;
      }
    return false;
  }

 private:
  std::string path_;
  int fd_ = -1;
  bool bound_ = false;
};

int pings(const std::vector<std::string>& ds) {
  int n = 0;
  for (const auto& d : ds) n += d.find("WATCHDOG=1") != std::string::npos;
  return n;
}

TEST(ServiceNotify, ReadyWatchdogFromTheLoopAndStopping) {
  const std::string path = testing::TempDir() + "phri_notify_" + std::to_string(::getpid()) + ".sock";
  NotifySocket sock(path);
  ASSERT_TRUE(sock.bound());
  ::setenv("NOTIFY_SOCKET", path.c_str(), 1);
  ::setenv("WATCHDOG_USEC", "200000", 1);  // 200 ms: a ping every 100 ms
  const int domain = testDomain(10);
  ChildProcess arm({std::string(PHRI_BIN_DIR) + "/phri-arm-control", "--config",
                    std::string(PHRI_SOURCE_DIR) + "/config/arm_control/default.yaml", "--domain", std::to_string(domain),
                    "--profiles", loopbackProfilesFile(), "--profile", "phri_loopback"});
  ::unsetenv("NOTIFY_SOCKET");
  ::unsetenv("WATCHDOG_USEC");
  std::string seen;
  ASSERT_TRUE(sock.waitFor("READY=1", 15000, &seen)) << seen;
  EXPECT_NE(seen.find("STATUS=active"), std::string::npos) << seen;
  const int running = pings(sock.collect(1000));
  EXPECT_GE(running, 7) << "about 10 in 1 s";
  EXPECT_LE(running, 12);
  arm.signal(SIGSTOP);
  sock.collect(150);  // what was sent before the stop took hold
  const int stopped = pings(sock.collect(1000));
  EXPECT_EQ(stopped, 0) << "a stopped loop must not feed the watchdog";
  arm.signal(SIGCONT);
  const int resumed = pings(sock.collect(1000));
  EXPECT_GE(resumed, 7);
  arm.signal(SIGTERM);
  std::string end;
  EXPECT_TRUE(sock.waitFor("STOPPING=1", 5000, &end)) << end;
  auto st = arm.wait(std::chrono::seconds(10));
  ASSERT_TRUE(st && WIFEXITED(*st)) << "exit";
  EXPECT_EQ(WEXITSTATUS(*st), 0);
  std::printf("watchdog pings per second: %d running, %d stopped (SIGSTOP), %d resumed\n", running, stopped, resumed);
}
}  // namespace
