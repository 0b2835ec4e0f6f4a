// The host-stall bookkeeping on synthetic tick times, and the watch on a stall it is made to see.
#include "phri/core/host_stall.hpp"

#include <gtest/gtest.h>

#include <csignal>
#include <random>
#include <sys/wait.h>
#include <unistd.h>

namespace {
using phri::StallLog;

TEST(StallLog, RecordsOnlyGapsPastTheThreshold) {
  StallLog log(0.001, 0.005);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> jitter(0.0, 0.004);  // late ticks, not stalls
  double t = 0;
  for (int k = 0; k < 5000; ++k) log.tick(t += 0.001 + jitter(rng));
  EXPECT_EQ(log.count(), 0u);
  log.tick(t += 0.040);  // a 40 ms gap: 39 ms stalled
  log.tick(t += 0.001);
  log.tick(t += 0.007);  // 6 ms
  ASSERT_EQ(log.count(), 2u);
  EXPECT_NEAR(log.longestSeconds(), 0.039, 1e-12);
  EXPECT_NEAR(log.totalSeconds(), 0.045, 1e-12);
  EXPECT_NEAR(log.spans()[0].end_s - log.spans()[0].start_s, 0.039, 1e-12);
}

// A gap still open when the log is read counts as a stall up to then (the fault raised as the host
// resumes is judged before the watch's next tick); the log itself is not changed.
TEST(StallLog, ThroughCountsTheGapStillOpen) {
  StallLog log(0.001, 0.005);
  double t = 0;
  for (int k = 0; k < 100; ++k) log.tick(t += 0.001);
  EXPECT_EQ(log.through(t + 0.0015).count(), 0u);  // a tick a little late: no stall
  const StallLog open = log.through(t + 0.016);
  ASSERT_EQ(open.count(), 1u);
  EXPECT_NEAR(open.longestSeconds(), 0.015, 1e-12);
  EXPECT_NEAR(open.stalledWithin(t, t + 0.016), 0.015, 1e-12);
  EXPECT_TRUE(open.explainsSilence(t + 0.016, 0.0188, 0.020));  // Fig 6.13 live: 18.8 ms silent, 15 ms stalled
  EXPECT_FALSE(log.explainsSilence(t + 0.016, 0.0188, 0.020));  // what the fault saw before
  EXPECT_EQ(log.count(), 0u);
  EXPECT_EQ(StallLog().through(1.0).count(), 0u);  // never ticked: nothing to judge from
}

TEST(StallLog, StalledTimeIsTheOverlapWithTheWindow) {
  StallLog log(0.001, 0.005);
  log.tick(1.000);
  log.tick(1.031);  // stalled [1.001, 1.031]
  EXPECT_NEAR(log.stalledWithin(0.0, 2.0), 0.030, 1e-12);
  EXPECT_NEAR(log.stalledWithin(1.011, 1.021), 0.010, 1e-12);
  EXPECT_NEAR(log.stalledWithin(1.021, 1.100), 0.010, 1e-12);
  EXPECT_EQ(log.stalledWithin(1.031, 1.100), 0.0);
  EXPECT_EQ(log.stalledWithin(0.5, 1.001), 0.0);
}

TEST(StallLog, ExplainsASilenceOnlyWhenTheHostStalledThroughMostOfIt) {
  StallLog log(0.001, 0.005);
  for (double t = 0; t < 1.0; t += 0.001) log.tick(t);
  log.tick(1.040);  // stalled [1.000, 1.040]
  const double D = 0.020;
  EXPECT_TRUE(log.explainsSilence(1.045, 0.050, D));   // 40 of 50 ms stalled
  EXPECT_TRUE(log.explainsSilence(1.070, 0.075, D));   // 35 ms not stalled: under 2 D
  EXPECT_FALSE(log.explainsSilence(1.090, 0.095, D));  // 55 ms not stalled: the publisher's own
  EXPECT_FALSE(log.explainsSilence(0.990, 0.025, D));  // before the stall
  // A silence that only touches the stall's end: 5 ms of it stalled, under half the deadline.
  EXPECT_FALSE(log.explainsSilence(1.055, 0.020, D));
}

// A longer deadline (cmd_vel's 40 ms) missed by a step that a 14 ms stall stretched: under half the
// deadline stalled, but without the stall the stream would have held it. Not when the rest alone
// reaches the deadline, nor for a stall shorter than 10 ms.
TEST(StallLog, ExplainsASilenceTheStallMadeTheDifferenceFor) {
  StallLog log(0.001, 0.005);
  for (double t = 0; t < 1.0; t += 0.001) log.tick(t);
  log.tick(1.015);  // stalled [1.000, 1.015]
  for (double t = 1.016; t < 2.0; t += 0.001) log.tick(t);
  log.tick(2.009);  // stalled [2.000, 2.009]
  const double D = 0.040;
  EXPECT_NEAR(log.stalledWithin(0.98, 1.03), 0.015, 1e-6);
  EXPECT_TRUE(log.explainsSilence(1.030, 0.046, D));   // 31 ms not stalled: under D
  EXPECT_FALSE(log.explainsSilence(1.040, 0.056, D));  // 41 ms not stalled: the publisher's own
  EXPECT_FALSE(log.explainsSilence(2.030, 0.042, D));  // 9 ms stalled: too short to explain
}

// Two CPUs' watches: stalled where either was, overlaps counted once.
TEST(StallLog, MergedIsTheUnionOfTheCpusStalls) {
  StallLog a(0.001, 0.005), b(0.001, 0.005);
  a.tick(1.000);
  a.tick(1.021);  // [1.001, 1.021]
  b.tick(1.010);
  b.tick(1.041);  // [1.011, 1.041]
  b.tick(2.000);  // [1.042, 2.000]
  const StallLog u = StallLog::merged({&a, &b});
  ASSERT_EQ(u.count(), 2u);
  EXPECT_NEAR(u.spans()[0].start_s, 1.001, 1e-12);
  EXPECT_NEAR(u.spans()[0].end_s, 1.041, 1e-12);
  EXPECT_NEAR(u.stalledWithin(1.0, 1.05), 0.040 + 0.008, 1e-12);
  EXPECT_NEAR(u.longestSeconds(), 0.958, 1e-12);
  EXPECT_TRUE(StallLog::merged({}).spans().empty());
}

TEST(StallLog, KeepsCountingPastItsSpanCap) {
  StallLog log(0.001, 0.005, 3);
  double t = 0;
  for (int k = 0; k < 10; ++k) log.tick(t += 0.010);
  EXPECT_EQ(log.count(), 9u);
  EXPECT_EQ(log.spans().size(), 3u);
}

// The watch sees a stall it is made to have: a child process runs one and is stopped for 150 ms.
TEST(StallWatch, SeesItsProcessStopped) {
  int fds[2];
  ASSERT_EQ(pipe(fds), 0);
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    close(fds[0]);
    phri::StallWatch watch;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    const char ready = 'r';
    if (write(fds[1], &ready, 1) != 1) _exit(3);
    std::this_thread::sleep_for(std::chrono::milliseconds(400));  // stopped for 150 ms of this
    watch.stop();
    const phri::StallLog log = watch.snapshot();
    _exit(log.longestSeconds() >= 0.140 && log.longestSeconds() < 1.0 ? 0 : 1);
  }
  close(fds[1]);
  char ready;
  ASSERT_EQ(read(fds[0], &ready, 1), 1);
  kill(pid, SIGSTOP);
  std::this_thread::sleep_for(std::chrono::milliseconds(150));
  kill(pid, SIGCONT);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  EXPECT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "the watch's longest stall was not the 150 ms stop";
}
}  // namespace
