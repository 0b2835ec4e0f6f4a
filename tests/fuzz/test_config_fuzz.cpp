// A seeded config fuzzer over the shipped configs, robot files, scenarios and system files: byte
// flips, deletions, insertions, line duplications and value swaps between two keys. Each mutated
// file is loaded by the loader its kind has (the process's own); every outcome must be either
// accepted or a config::Error that names the file and line ("FILE:LINE: ..."), never another
// exception, a crash, or a load slower than 10 s. A failing case prints its seed, file and the
// mutated text; fixed ones become regression tests with their exact messages (test_config.cpp).
//   PHRI_FUZZ_CASES=N overrides the number of cases (default 6000).
#include "launch.hpp"
#include "phri/arm_control/process_params.hpp"
#include "phri/base_control/process_params.hpp"
#include "phri/drivers/process_params.hpp"
#include "phri/core/config.hpp"
#include "phri/force_sensing/compensation.hpp"
#include "phri/force_sensing/process_params.hpp"
#include "phri/kinematics/kinematics.hpp"
#include "phri/scenario/scenario.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <random>
#include <regex>
#include <sstream>

namespace {
namespace fs = std::filesystem;
using namespace phri;

std::string readAll(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

struct Corpus {
  fs::path rel;  // relative to config/
  std::string text;
  std::function<void(const std::string&)> load;
};

std::vector<Corpus> corpus() {
  const fs::path root = fs::path(PHRI_SOURCE_DIR) / "config";
  std::vector<Corpus> c;
  auto add = [&](const fs::path& rel, std::function<void(const std::string&)> load) {
    c.push_back({rel, readAll(root / rel), std::move(load)});
  };
  for (const char* r : {"robots/aros.yaml", "robots/aros11.yaml", "robots/srs7_iiwa_like.yaml"})
    add(r, [](const std::string& f) { (void)kin::ChainModel::fromYamlFile(f); });
  for (const auto& e : fs::directory_iterator(root / "scenarios"))
    if (e.path().extension() == ".yaml")
      add(fs::path("scenarios") / e.path().filename(), [](const std::string& f) { (void)scenario::loadScenario(f); });
  for (const char* r : {"arm_control/default.yaml", "arm_control/calibration.yaml"})
    add(r, [](const std::string& f) { (void)config::loadFile<arm::ArmProcessParams>(f); });
  add("drivers/lwa.yaml", [](const std::string& f) { (void)config::loadFile<drivers::LwaDriverProcessParams>(f); });
  add("drivers/lwa_emulator.yaml", [](const std::string& f) { (void)config::loadFile<drivers::LwaEmulatorProcessParams>(f); });
  add("drivers/urg.yaml", [](const std::string& f) { (void)config::loadFile<drivers::UrgDriverProcessParams>(f); });
  add("drivers/urg_emulator.yaml", [](const std::string& f) { (void)config::loadFile<drivers::UrgEmulatorProcessParams>(f); });
  add("drivers/ft.yaml", [](const std::string& f) { (void)config::loadFile<drivers::FtDriverProcessParams>(f); });
  add("drivers/ft_emulator.yaml", [](const std::string& f) { (void)config::loadFile<drivers::FtEmulatorProcessParams>(f); });
  add("drivers/wheels.yaml", [](const std::string& f) { (void)config::loadFile<drivers::WheelDriverProcessParams>(f); });
  add("drivers/wheel_emulator.yaml", [](const std::string& f) { (void)config::loadFile<drivers::WheelEmulatorProcessParams>(f); });
  add("drivers/bh8.yaml", [](const std::string& f) { (void)config::loadFile<drivers::Bh8DriverProcessParams>(f); });
  add("drivers/bh8_emulator.yaml", [](const std::string& f) { (void)config::loadFile<drivers::Bh8EmulatorProcessParams>(f); });
  add("drivers/ftc50_calibration.yaml", [](const std::string& f) { (void)config::loadFile<drivers::FtCalibrationFile>(f); });
  for (const char* r : {"systems/demo.yaml", "systems/calibration.yaml", "systems/emulated_robot.yaml"})
    add(r, [](const std::string& f) { (void)config::loadFile<launch::SystemConfig>(f); });
  // Configs phri run writes (base control, force sensing): from their defaults, beside the robots.
  base::BaseProcessParams b;
  b.robot = "aros.yaml";
  c.push_back({"robots/base_control_fuzz.yaml", config::toYaml(b),
               [](const std::string& f) { (void)config::loadFile<base::BaseProcessParams>(f); }});
  force::ForceProcessParams fp;
  fp.robot = "aros.yaml";
  fp.end_effector = "hand";
  c.push_back({"robots/force_sensing_fuzz.yaml", config::toYaml(fp),
               [](const std::string& f) { (void)config::loadFile<force::ForceProcessParams>(f); }});
  return c;
}

// One mutation of `text`, chosen by `rng`.
std::string mutate(const std::string& text, std::mt19937& rng, std::string& what) {
  std::string s = text;
  auto pick = [&](std::size_t n) { return n == 0 ? std::size_t{0} : static_cast<std::size_t>(rng() % n); };
  const int kind = static_cast<int>(rng() % 6);
  const int repeats = 1 + static_cast<int>(rng() % 3);
  for (int k = 0; k < repeats && !s.empty(); ++k) {
    const std::size_t i = pick(s.size());
    switch (kind) {
      case 0: {  // a bit flip
        s[i] = static_cast<char>(s[i] ^ (1 << (rng() % 8)));
        what += "flip@" + std::to_string(i) + " ";
        break;
      }
      case 1: {  // a deletion of 1-8 bytes
        s.erase(i, 1 + pick(8));
        what += "delete@" + std::to_string(i) + " ";
        break;
      }
      case 2: {  // an insertion of a character YAML cares about
        static const std::string special = ":-[]{},#&*!|>'\"%@` \t\n0-9.e+x";
        s.insert(i, 1, special[pick(special.size())]);
        what += "insert@" + std::to_string(i) + " ";
        break;
      }
      case 3: {  // a line duplicated (a duplicate key, or a list item more)
        const std::size_t b = s.rfind('\n', i) == std::string::npos ? 0 : s.rfind('\n', i) + 1;
        const std::size_t e = s.find('\n', i);
        const std::string line = s.substr(b, e == std::string::npos ? std::string::npos : e - b + 1);
        s.insert(b, line);
        what += "dupline@" + std::to_string(b) + " ";
        break;
      }
      case 4: {  // two scalar values swapped (after ": ")
        std::vector<std::pair<std::size_t, std::size_t>> values;
        for (std::size_t p = s.find(": "); p != std::string::npos; p = s.find(": ", p + 2)) {
          const std::size_t v = p + 2, end = s.find_first_of("\n,}#", v);
          if (end != std::string::npos && end > v && s[v] != '{' && s[v] != '[') values.push_back({v, end - v});
        }
        if (values.size() < 2) break;
        auto a = values[pick(values.size())], b = values[pick(values.size())];
        if (a.first > b.first) std::swap(a, b);
        if (a.first == b.first || a.first + a.second > b.first) break;
        const std::string va = s.substr(a.first, a.second), vb = s.substr(b.first, b.second);
        s.replace(b.first, b.second, va);
        s.replace(a.first, a.second, vb);
        what += "swap@" + std::to_string(a.first) + "," + std::to_string(b.first) + " ";
        break;
      }
      default: {  // a number replaced by an extreme one
        static const char* extremes[] = {"-1", "0", "1e308", "-1e308", "nan", ".inf", "-.inf", "4294967303",
                                         "-0", "1e-320", "99999999999999999999", "0x1F", "1_000", "true", "~"};
        std::vector<std::size_t> digits;
        for (std::size_t p = 0; p < s.size(); ++p)
          if (std::isdigit(static_cast<unsigned char>(s[p])) && (p == 0 || !std::isalnum(static_cast<unsigned char>(s[p - 1]))))
            digits.push_back(p);
        if (digits.empty()) break;
        const std::size_t p = digits[pick(digits.size())];
        std::size_t e = p;
        while (e < s.size() && (std::isalnum(static_cast<unsigned char>(s[e])) || s[e] == '.' || s[e] == '-' || s[e] == '+')) ++e;
        s.replace(p, e - p, extremes[pick(std::size(extremes))]);
        what += "extreme@" + std::to_string(p) + " ";
        break;
      }
    }
  }
  return s;
}

TEST(ConfigFuzz, EveryMutationIsAcceptedOrRejectedWithFileAndLine) {
  const int cases = std::getenv("PHRI_FUZZ_CASES") ? std::atoi(std::getenv("PHRI_FUZZ_CASES")) : 6000;
  const std::vector<Corpus> files = corpus();
  // A copy of the config tree: a mutated file sits where its original does, so relative paths
  // (a scenario's robot, a system's configs) resolve as they would.
  const fs::path tree = fs::path(testing::TempDir()) / "phri_config_fuzz";
  fs::remove_all(tree);
  fs::create_directories(tree);
  fs::copy(fs::path(PHRI_SOURCE_DIR) / "config", tree / "config", fs::copy_options::recursive);
  fs::create_directories(tree / "deploy" / "fastdds");
  std::mt19937 rng(20261218);
  int accepted = 0, rejected = 0, bad = 0;
  double slowest_s = 0;
  std::map<std::string, int> by_file;
  for (int n = 0; n < cases; ++n) {
    const Corpus& c = files[rng() % files.size()];
    std::string what;
    const std::string text = mutate(c.text, rng, what);
    const fs::path file = tree / "config" / c.rel.parent_path() / ("fuzz_" + c.rel.filename().string());
    std::ofstream(file, std::ios::binary | std::ios::trunc) << text;
    const std::string name = file.string();
    const auto start = std::chrono::steady_clock::now();
    std::string failure;
    try {
      c.load(name);
      ++accepted;
    } catch (const config::Error& e) {
      // "FILE:LINE: ..." with the mutated file's own name and a line within it (or just past it).
      const std::string m = e.what();
      const std::string prefix = name + ":";
      if (m.rfind(prefix, 0) != 0) {
        failure = "does not start with the file's name and line";
      } else {
        std::size_t end = prefix.size();
        while (end < m.size() && std::isdigit(static_cast<unsigned char>(m[end]))) ++end;
        if (end == prefix.size() || m.compare(end, 2, ": ") != 0) failure = "no line number after the file name";
      }
      if (failure.empty()) ++rejected;
      else failure += ": " + m;
    } catch (const std::exception& e) {
      failure = std::string("not a config::Error: ") + e.what();
    }
    const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    slowest_s = std::max(slowest_s, took);
    if (took > 10) failure += " (took " + std::to_string(took) + " s)";
    if (!failure.empty()) {
      ++bad;
      ++by_file[c.rel.string()];
      if (bad <= 10)
        ADD_FAILURE() << "case " << n << " " << c.rel.string() << " [" << what << "]: " << failure << "\n--- text ---\n"
                      << text.substr(0, 3000);
    }
  }
  std::printf("config fuzz: %d cases over %zu files: %d accepted, %d rejected with file:line, %d bad; slowest %.3f s\n",
              cases, files.size(), accepted, rejected, bad, slowest_s);
  for (const auto& [f, k] : by_file) std::printf("  bad in %s: %d\n", f.c_str(), k);
  EXPECT_EQ(bad, 0);
  EXPECT_GE(cases, 5000);
}
}  // namespace

namespace {
// The driver processes' files: what is wrong, said with the file, line and key.
std::string loadError(const std::string& name, const std::string& text, const std::function<void(const std::string&)>& load) {
  const fs::path p = fs::temp_directory_path() / name;
  std::ofstream(p) << text;
  try {
    load(p.string());
  } catch (const phri::config::Error& e) {
    const std::string m = e.what();
    return m.substr(m.find(name));
  }
  return "accepted";
}
}  // namespace

TEST(DriverConfigs, ErrorsSayFileLineAndKey) {
  const std::string row = "  - [1, 0, 0, 0, 0, 0]\n";
  auto cal = [](const std::string& f) { (void)config::loadFile<drivers::FtCalibrationFile>(f); };
  EXPECT_EQ(loadError("cal_short_row.yaml", "counts_per_force: 400\ncounts_per_torque: 8000\nmatrix:\n" + row + row +
                                                "  - [1, 0, 0, 0, 0]\n" + row + row + row,
                      cal),
            "cal_short_row.yaml:6: matrix[2]: expected 6 values, got 5");
  EXPECT_EQ(loadError("cal_counts.yaml", "counts_per_force: 0\ncounts_per_torque: 8000\nmatrix:\n" + row + row + row + row + row + row, cal),
            "cal_counts.yaml:1: counts_per_force: expected > 0, got 0");
  EXPECT_EQ(loadError("cal_missing.yaml", "counts_per_force: 400\nmatrix:\n" + row + row + row + row + row + row, cal),
            "cal_missing.yaml:1: counts_per_torque: missing required key");
  auto ft = [](const std::string& f) { (void)config::loadFile<drivers::FtDriverProcessParams>(f); };
  EXPECT_EQ(loadError("ft_timeout.yaml", "can: unix:ft\nrate_hz: 200\nreply_timeout_s: 0.008\n", ft),
            "ft_timeout.yaml:3: reply_timeout_s: expected a value in (0, one period), got 0.008");
  EXPECT_EQ(loadError("ft_base.yaml", "base: 200\n", ft), "ft_base.yaml:1: base: expected a base identifier 0..127, got 200");
  auto urg = [](const std::string& f) { (void)config::loadFile<drivers::UrgDriverProcessParams>(f); };
  EXPECT_EQ(loadError("urg_serial.yaml", "serial: ttyACM0\n", urg),
            "urg_serial.yaml:1: serial: expected a device path (/dev/ttyACM0) or pty:NAME, got 'ttyACM0'");
  EXPECT_EQ(loadError("urg_baud.yaml", "baud: 9600\n", urg),
            "urg_baud.yaml:1: baud: expected one of the URG's rates 19200, 57600, 115200, 500000, 750000, got 9600");
  auto urge = [](const std::string& f) { (void)config::loadFile<drivers::UrgEmulatorProcessParams>(f); };
  EXPECT_EQ(loadError("urge_serial.yaml", "serial: /dev/ttyS0\n", urge), "urge_serial.yaml:1: serial: expected pty:NAME, got '/dev/ttyS0'");
  EXPECT_EQ(loadError("urg_ok.yaml", "serial: pty:urg\n", urg), "accepted");
  auto wheels = [](const std::string& f) { (void)config::loadFile<drivers::WheelDriverProcessParams>(f); };
  EXPECT_EQ(loadError("wheels_nodes.yaml", "can: unix:wheels\nnodes: [3, 3]\n", wheels),
            "wheels_nodes.yaml:2: nodes: expected two different node ids, got 3 twice");
  EXPECT_EQ(loadError("wheels_deadline.yaml", "rate_hz: 50\ncommand_deadline_s: 0.02\n", wheels),
            "wheels_deadline.yaml:2: command_deadline_s: expected more than one period, got 0.02");
  EXPECT_EQ(loadError("wheels_three.yaml", "nodes: [1, 2, 3]\n", wheels), "wheels_three.yaml:1: nodes: expected 2 values, got 3");
  EXPECT_EQ(loadError("wheels_ok.yaml", "can: vcan1\n", wheels), "accepted");
  auto bh8 = [](const std::string& f) { (void)config::loadFile<drivers::Bh8DriverProcessParams>(f); };
  EXPECT_EQ(loadError("bh8_baud.yaml", "serial: pty:bh8\nbaud: 115200\n", bh8),
            "bh8_baud.yaml:2: baud: expected one of the hand's rates 9600, 19200, 38400, got 115200");
  auto bh8e = [](const std::string& f) { (void)config::loadFile<drivers::Bh8EmulatorProcessParams>(f); };
  EXPECT_EQ(loadError("bh8e_object.yaml", "object_counts: [9000, 20000, -1]\n", bh8e),
            "bh8e_object.yaml:1: object_counts: expected -1 (none) or 1..17800, got 20000");
}
