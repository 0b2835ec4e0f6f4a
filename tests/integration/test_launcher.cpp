// phri launch: prefixes output, stops everything at the end of the duration or when one fails,
// and says what failed.
#include "process_util.hpp"

#include <gtest/gtest.h>

#include <csignal>
#include <dirent.h>
#include <fstream>
#include <sstream>
#include <thread>
#include <sys/wait.h>

namespace {
using namespace phri::testing;

struct Result {
  int status = -1;
  std::string output;
};

Result launch(const std::string& system, const std::vector<std::string>& extra) {
  std::vector<std::string> argv{PHRI_BIN, "launch", std::string(PHRI_SOURCE_DIR) + "/tests/integration/systems/" + system};
  argv.insert(argv.end(), extra.begin(), extra.end());
  ChildProcess p(argv);
  Result r;
  while (auto line = p.readLine(std::chrono::seconds(20))) r.output += *line + "\n";
  auto st = p.wait(std::chrono::seconds(10));
  r.status = st ? *st : -1;
  return r;
}

TEST(Launcher, RunsForTheDurationAndStopsCleanly) {
  const Result r = launch("pub_watch.yaml", {"--duration", "2", "--domain", std::to_string(testDomain(3))});
  ASSERT_TRUE(WIFEXITED(r.status)) << r.output;
  EXPECT_EQ(WEXITSTATUS(r.status), 0) << r.output;
  EXPECT_NE(r.output.find("[launch] 2 component(s) on domain " + std::to_string(testDomain(3))), std::string::npos);
  EXPECT_NE(r.output.find("[joint_states_watch] {\"event\":\"first_sample\""), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("[launch] stopping: duration reached"), std::string::npos);
  EXPECT_NE(r.output.find("[launch] all components stopped cleanly"), std::string::npos);
}

// The processes whose parent is `parent`, and whether a pid is still a live process (a zombie is not).
std::vector<pid_t> childrenOf(pid_t parent) {
  std::vector<pid_t> out;
  DIR* d = opendir("/proc");
  while (dirent* e = d ? readdir(d) : nullptr) {
    const pid_t pid = static_cast<pid_t>(std::atoi(e->d_name));
    if (pid <= 0) continue;
    std::ifstream f("/proc/" + std::to_string(pid) + "/stat");
    std::string line;
    if (!std::getline(f, line) || line.rfind(')') == std::string::npos) continue;
    std::istringstream rest(line.substr(line.rfind(')') + 2));
    char state = 0;
    pid_t ppid = 0;
    rest >> state >> ppid;
    if (ppid == parent) out.push_back(pid);
  }
  if (d) closedir(d);
  return out;
}
bool alive(pid_t pid) {
  std::ifstream f("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  if (!std::getline(f, line) || line.rfind(')') == std::string::npos) return false;
  return line[line.rfind(')') + 2] != 'Z';
}

// SIGKILL of the launcher (nothing it can catch): no component survives it unsupervised.
TEST(Launcher, ComponentsDieWithASigkilledLauncher) {
  ChildProcess p({PHRI_BIN, "launch", std::string(PHRI_SOURCE_DIR) + "/tests/integration/systems/pub_watch.yaml",
                  "--duration", "60", "--domain", std::to_string(testDomain(5))});
  std::string out;
  bool seen = false;
  while (auto line = p.readLine(std::chrono::seconds(20))) {
    out += *line + "\n";
    if (line->find("first_sample") != std::string::npos) {
      seen = true;
      break;
    }
  }
  ASSERT_TRUE(seen) << out;
  const std::vector<pid_t> kids = childrenOf(p.pid());
  ASSERT_EQ(kids.size(), 2u) << out;
  p.signal(SIGKILL);
  ASSERT_TRUE(p.wait(std::chrono::seconds(5)));
  std::this_thread::sleep_for(std::chrono::seconds(1));
  for (pid_t k : kids) EXPECT_FALSE(alive(k)) << "component pid " << k << " outlived its launcher by 1 s";
  for (pid_t k : kids)
    if (alive(k)) kill(k, SIGKILL);  // never leave one behind
}

TEST(Launcher, StopsAllWhenOneFailsAndNamesIt) {
  const Result r = launch("one_fails.yaml", {"--duration", "20", "--domain", std::to_string(testDomain(4))});
  ASSERT_TRUE(WIFEXITED(r.status)) << r.output;
  EXPECT_EQ(WEXITSTATUS(r.status), 1) << r.output;
  EXPECT_NE(r.output.find("[launch] FAILED: component 'short_lived' exited with code 2"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("[short_lived] --joints: Value 13 not in range 1 to 12"), std::string::npos) << r.output;
}

TEST(Launcher, BadSystemFileNamesFileLineAndKey) {
  const Result r = launch("bad_key.yaml", {});
  ASSERT_TRUE(WIFEXITED(r.status));
  EXPECT_EQ(WEXITSTATUS(r.status), 2);
  const std::string file = std::string(PHRI_SOURCE_DIR) + "/tests/integration/systems/bad_key.yaml";
  EXPECT_NE(r.output.find("phri launch: " + file +
                          ":5: components[0].argz: unknown key (expected one of: args, common_flags, config, "
                          "ends_run, executable, name, netns, stops_last)"),
            std::string::npos)
      << r.output;
}
// Ctrl-C (SIGINT to the launcher only: the components have their own process group): the
// controller stops first, the hardware settle_s (0.5 s) after it, and the exit code says interrupted.
TEST(Launcher, AnInterruptStopsTheControllersFirstAndExits130) {
  ChildProcess p({PHRI_BIN, "launch", std::string(PHRI_SOURCE_DIR) + "/tests/integration/systems/staged_stop.yaml",
                  "--duration", "60", "--domain", std::to_string(testDomain(21))});
  std::string out;
  int up = 0;
  while (up < 2) {
    auto line = p.readLine(std::chrono::seconds(10));
    ASSERT_TRUE(line) << out;
    out += *line + "\n";
    if (line->find("] up") != std::string::npos) ++up;
  }
  p.signal(SIGINT);
  while (auto line = p.readLine(std::chrono::seconds(10))) out += *line + "\n";
  auto st = p.wait(std::chrono::seconds(10));
  ASSERT_TRUE(st && WIFEXITED(*st)) << out;
  EXPECT_EQ(WEXITSTATUS(*st), 130) << out;
  EXPECT_NE(out.find("[launch] stopping: interrupted"), std::string::npos) << out;
  EXPECT_NE(out.find("[launch] interrupted: all components stopped"), std::string::npos) << out;
  auto stoppedAt = [&](const std::string& name) {
    const auto i = out.find("[" + name + "] stopped ");
    return i == std::string::npos ? -1.0 : std::stod(out.substr(i + name.size() + 11));
  };
  const double controller = stoppedAt("controller"), hardware = stoppedAt("hardware");
  ASSERT_GT(controller, 0) << out;
  ASSERT_GT(hardware, 0) << out;
  EXPECT_GE(hardware - controller, 0.5) << out;
  EXPECT_LT(hardware - controller, 2.0) << out;
}

}  // namespace

namespace {
TEST(Launcher, AComponentInheritsOnlyItsStandardStreams) {
  const Result r = launch("open_fds.yaml", {"--duration", "5"});
  ASSERT_TRUE(WIFEXITED(r.status)) << r.output;
  std::vector<std::string> fds;
  std::istringstream in(r.output);
  for (std::string line; std::getline(in, line);)
    if (line.rfind("[fds] ", 0) == 0) fds.push_back(line.substr(6));
  EXPECT_EQ(fds, (std::vector<std::string>{"0", "1", "2", "3"})) << r.output;
}
}  // namespace
