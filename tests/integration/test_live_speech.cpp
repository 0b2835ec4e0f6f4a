// The spoken advice live (Fig 6.13): phri-base-control's VES state -> phri-supervisor's speech rules
// -> phri-speech (WAV files here) -> phri/speech/utterance -> phri-sim's person, who steps aside.
// The run must say "Move to my right" (Eq 6.27), the person must leave their path to the right,
// and nothing may collide. When "proceed" comes depends on how the platform meets the boxes after
// the side step, which differs between live runs: it is printed, not required. The whole run (70 s)
// passes the boxes (docs/supervisor.md); this test stops at 26 s.
#include "live_metrics.hpp"
#include "process_util.hpp"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/wait.h>

namespace {
using namespace phri::testing;
}

TEST(LiveSpeech, Fig6_13AdviceIsSaidHeardAndFollowed) {
  const std::string out = testing::TempDir() + "phri_live_fig6_13";
  std::filesystem::remove_all(out);
  ChildProcess run({PHRI_BIN, "run", std::string(PHRI_SOURCE_DIR) + "/config/scenarios/mobile_fig6_13_move_right.yaml", "--out",
                    out, "--duration", "26", "--domain", std::to_string(testDomain(80))});
  std::string log;
  while (auto line = run.readLine(std::chrono::seconds(90))) log += *line + "\n";
  auto st = run.wait(std::chrono::seconds(30));
  ASSERT_TRUE(st && WIFEXITED(*st) && WEXITSTATUS(*st) == 0) << log;
  std::ifstream mf(out + "/metrics.json");
  ASSERT_TRUE(mf.good());
  const auto m = nlohmann::json::parse(mf);
  EXPECT_EQ(m["platform_collisions"].get<int>(), 0) << log;
  EXPECT_GE(m["said_move_right"].get<int>(), 1) << log;
  EXPECT_EQ(m["said_move_left"].get<int>(), 0);
  EXPECT_EQ(m["said_pull_hard"].get<int>() + m["said_push_hard"].get<int>(), 0);
  // Since the robot drives on after "proceed" (issue 13's guard fix), the person walking on at
  // 150 mm/s can be told "You move too fast" 2 s later, as offline (twice in 70 s).
  EXPECT_LE(m["said_too_fast"].get<int>(), 2);
  EXPECT_LT(m["speech_request_to_said_max_s"].get<double>(), 0.5);
  // speech.csv: the first utterance is the advice, after its condition held the confirmation time;
  // each has its WAV file.
  std::ifstream sp(out + "/speech.csv");
  std::string header, first;
  std::getline(sp, header);
  std::getline(sp, first);
  EXPECT_NE(first.find("ves.move_right,\"Move to my right\""), std::string::npos) << first;
  // Columns by the header's names (a new column does not shift them).
  const auto split = [](const std::string& line) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    return cells;
  };
  const std::vector<std::string> names = split(header), cells = split(first);
  const auto column = [&](const char* name) {
    return static_cast<std::size_t>(std::find(names.begin(), names.end(), name) - names.begin());
  };
  const std::size_t held = column("condition_held_s"), wav = column("wav_file");
  ASSERT_LT(held, cells.size()) << header << "\n" << first;
  ASSERT_LT(wav, cells.size()) << header << "\n" << first;
  EXPECT_GE(std::stod(cells[held]), 0.3 - 1e-6) << first;
  EXPECT_GT(std::filesystem::file_size(out + "/speech/" + cells[wav]), 10000u) << cells[wav];
  // The person heard it: they left their path (which never goes below y = -333 mm) to the right.
  std::ifstream gt(out + "/recording/ground_truth.csv");
  std::string row;
  std::getline(gt, row);
  double min_y = 1e9;
  while (std::getline(gt, row)) {
    std::vector<double> v;
    std::stringstream rs(row);
    for (std::string c; std::getline(rs, c, ',');) v.push_back(std::atof(c.c_str()));
    if (v.size() > 7) min_y = std::min(min_y, v[7]);  // human_y_mm
  }
  EXPECT_LT(min_y, -600) << "the person did not step aside";
  std::printf("live Fig 6.13: said move_right %d, proceed %d; request -> said max %.3f s; the person down to y = %.0f mm\n",
              m["said_move_right"].get<int>(), m["said_proceed"].get<int>(), m["speech_request_to_said_max_s"].get<double>(),
              min_y);
}
