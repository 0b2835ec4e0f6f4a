#include "phri/supervisor/speech_synth.hpp"
#include "phri/supervisor/process_params.hpp"
#include "phri/supervisor/task_manager.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

using namespace phri::supervisor;
namespace config = phri::config;

TEST(TaskManager, UnknownBusyEstopAndBadParametersAreRejectedWithTheReason) {
  TaskManager m;
  auto v = m.request({1, "dance", false, {}}, false);
  EXPECT_EQ(v.state, TaskState::Rejected);
  EXPECT_EQ(v.detail,
            "unknown task 'dance' (expected one of: guided_walk, joint_transportation, track_grasp_drop, fragile_drawing, "
            "ready_from_compact)");
  v = m.request({2, "guided_walk", false, {}}, true);
  EXPECT_EQ(v.detail, "the emergency stop is latched: reset it first (phri estop --reset)");
  v = m.request({3, "guided_walk", false, {{"speed", 1}}}, false);
  EXPECT_EQ(v.detail, "task 'guided_walk': unknown parameter 'speed' (expected one of: duration_s)");
  v = m.request({4, "guided_walk", false, {{"duration_s", -1}}}, false);
  EXPECT_EQ(v.detail, "task 'guided_walk': duration_s: expected a value in [0, 86400], got -1");
  EXPECT_FALSE(m.running());
  v = m.request({5, "guided_walk", false, {{"duration_s", 30}}}, false);
  EXPECT_EQ(v.state, TaskState::Running);
  EXPECT_EQ(v.parameters.at("duration_s"), 30);
  v = m.request({6, "guided_walk", false, {}}, false);
  EXPECT_EQ(v.state, TaskState::Rejected);
  EXPECT_EQ(v.detail, "task 'guided_walk' (request 5) is running: stop it first");
  EXPECT_TRUE(m.running());  // the running task is untouched by a rejected request
  TaskManager n;
  v = n.request({7, "joint_transportation", false, {{"arrive_drop_mm", 10}}}, false);
  EXPECT_EQ(v.detail, "task 'joint_transportation': arrive_drop_mm: expected a value in [30, 500], got 10");
  v = n.request({7, "joint_transportation", false, {{"lift_mm", 80}}}, false);
  EXPECT_EQ(v.state, TaskState::Running);
  EXPECT_EQ(v.parameters.at("lift_mm"), 80);
  EXPECT_EQ(v.parameters.at("release_drop_mm"), 100);
  n = TaskManager();
  v = n.request({9, "track_grasp_drop", false, {{"attempts", 0}}}, false);
  EXPECT_EQ(v.detail, "task 'track_grasp_drop': attempts: expected a value in [1, 10], got 0");
  // The emergency stop aborts the running task; a cancel without one is rejected.
  const auto a = m.onEstop();
  ASSERT_TRUE(a);
  EXPECT_EQ(a->state, TaskState::Failed);
  EXPECT_EQ(a->detail, "aborted by the emergency stop");
  EXPECT_EQ(m.request({8, "", true, {}}, false).detail, "no task is running");
}

TEST(TaskManager, CancelEndsTheRunningTask) {
  TaskManager m;
  m.request({1, "guided_walk", false, {}}, false);
  const auto v = m.request({2, "", true, {}}, false);
  EXPECT_EQ(v.state, TaskState::Cancelled);
  EXPECT_EQ(v.task, "guided_walk");
  EXPECT_EQ(v.detail, "stopped by request 2");
  EXPECT_FALSE(m.running());
}

TEST(SpeechProcessParams, StrictAndValidated) {
  EXPECT_TRUE(SpeechProcessParams{}.validate().empty());
  try {
    config::loadString<SpeechProcessParams>("output: speakers\n", "speech.yaml");
    FAIL();
  } catch (const config::Error& e) {
    EXPECT_STREQ(e.what(), "speech.yaml:1: output: expected auto, device or wav, got 'speakers'");
  }
}

TEST(SpeechSynth, SaysTheThesisPhrasesIntoAWavFile) {
  SpeechSynth s("en", 150, false);
  ASSERT_GT(s.sampleRate(), 8000);
  const PhraseBook b;
  const auto samples = s.synthesize(b.text(Phrase::MoveRight));
  const double seconds = static_cast<double>(samples.size()) / s.sampleRate();
  EXPECT_GT(seconds, 0.5);  // "Move to my right" at 150 words per minute
  EXPECT_LT(seconds, 3.0);
  int loud = 0;
  for (auto v : samples) loud += std::abs(v) > 1000;
  EXPECT_GT(loud, 1000);  // sound, not silence
  const std::string file = testing::TempDir() + "phri_move_right.wav";
  writeWav(file, samples, s.sampleRate());
  std::ifstream in(file, std::ios::binary);
  std::string head(44, '\0');
  in.read(head.data(), 44);
  EXPECT_EQ(head.substr(0, 4), "RIFF");
  EXPECT_EQ(head.substr(8, 8), "WAVEfmt ");
  EXPECT_EQ(head.substr(36, 4), "data");
  EXPECT_EQ(std::filesystem::file_size(file), 44 + 2 * samples.size());
}

TEST(SpeechSynth, AnUnknownVoiceIsNamed) {
  try {
    SpeechSynth s("no-such-voice", 150, false);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "espeak-ng: unknown voice 'no-such-voice'");
  }
}

TEST(AudioDevice, DetectsPlaybackNodesOnly) {
  const std::string dir = testing::TempDir() + "phri_snd";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/controlC0").put('x');
  std::ofstream(dir + "/pcmC0D0c").put('x');  // capture only
  EXPECT_FALSE(audioDevicePresent(dir));
  std::ofstream(dir + "/pcmC0D0p").put('x');
  EXPECT_TRUE(audioDevicePresent(dir));
  EXPECT_FALSE(audioDevicePresent(dir + "/missing"));
}
