// Child processes with their stdout read line by line (tests only).
#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <sys/types.h>
#include <vector>

namespace phri::testing {

class ChildProcess {
 public:
  explicit ChildProcess(const std::vector<std::string>& argv);
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  // Next complete line of stdout+stderr, or nullopt after `timeout`.
  std::optional<std::string> readLine(std::chrono::milliseconds timeout);
  void signal(int sig);
  // Waits for exit; returns the raw wait status, or nullopt after `timeout`.
  std::optional<int> wait(std::chrono::milliseconds timeout);
  pid_t pid() const { return pid_; }

 private:
  pid_t pid_ = -1;
  int fd_ = -1;
  std::string buffer_;
  bool reaped_ = false;
};

// Reads p's lines into `log` until one contains `needle` (true), or none came for `per_line`.
bool waitForLine(ChildProcess& p, const std::string& needle, std::string& log,
                 std::chrono::seconds per_line = std::chrono::seconds(60));

std::int64_t steadyNowNs();
// A domain id for this test: base + a per-test offset, so parallel tests differ.
int testDomain(int offset);
std::string loopbackProfilesFile();
// The newest process whose command line holds both `exe` and `tag` (0: none).
pid_t findProcess(const std::string& exe, const std::string& tag);
// The DDS options of a test's processes on loopback: --domain, --profiles, --profile.
std::vector<std::string> loopbackDds(int domain);
// argv with `dds` and "--log-level info" appended (a component's command line).
std::vector<std::string> withDds(std::vector<std::string> argv, const std::vector<std::string>& dds);
// `phri topic watch TOPIC` for `seconds` with the DDS options `dds`: the samples it saw (-1: no
// answer).
int samplesOnTopic(const std::vector<std::string>& dds, const std::string& topic, double seconds);

}  // namespace phri::testing
