#include "phri/core/writer_switches.hpp"

#include <gtest/gtest.h>

#include <random>

namespace {
using Clock = std::chrono::steady_clock;
using ms = std::chrono::milliseconds;
using Switches = phri::WriterSwitches<int, Clock>;
const Clock::time_point t0{};

TEST(WriterSwitches, OneWriterIsOne) {
  Switches s;
  for (int i = 0; i < 100; ++i) EXPECT_EQ(s.sample(7, t0 + ms(10 * i)), 1);
}

// A restarted controller's first command 5 ms after the killed one's last: one switch, a handover.
TEST(WriterSwitches, AHandoverWithinTheWindowIsNotASecondWriter) {
  Switches s;
  for (int i = 0; i < 50; ++i) s.sample(1, t0 + ms(10 * i));
  for (int i = 0; i < 50; ++i) EXPECT_EQ(s.sample(2, t0 + ms(495 + 10 * i)), 1) << i;
  // and again, later
  for (int i = 0; i < 50; ++i) EXPECT_EQ(s.sample(3, t0 + ms(1000 + 10 * i)), 1) << i;
}

TEST(WriterSwitches, TwoControllersAtOnceAreTwo) {
  Switches s;
  for (int i = 0; i < 10; ++i) s.sample(1, t0 + ms(10 * i));
  int first_two = -1;
  for (int i = 10; i < 60; ++i) {
    s.sample(1, t0 + ms(10 * i));
    if (s.sample(2, t0 + ms(10 * i + 3)) == 2 && first_two < 0) first_two = i;
  }
  EXPECT_EQ(first_two, 11);  // the second switch back to writer 2
  EXPECT_EQ(s.count(), 2);
  // Writer 2 stops: one window later the count is 1 again.
  for (int i = 60; i < 69; ++i) EXPECT_EQ(s.sample(1, t0 + ms(10 * i)), 2) << i;
  for (int i = 70; i < 100; ++i) EXPECT_EQ(s.sample(1, t0 + ms(10 * i)), 1) << i;
}

// A rogue writer at 2 Hz among a controller's 100 Hz: each of its samples is two switches 10 ms apart.
TEST(WriterSwitches, ASlowRogueWriterIsSeen) {
  Switches s;
  int seen = 0;
  for (int i = 0; i < 300; ++i) {
    if (i % 50 == 25) s.sample(9, t0 + ms(10 * i + 5));
    seen += s.sample(1, t0 + ms(10 * i)) == 2 ? 1 : 0;
  }
  EXPECT_GT(seen, 0);
}

// Property: writers that hand over one at a time, each writing for at least one window (>= 11
// samples 10 ms apart) and the next starting 0-150 ms later, count 1 throughout; five writers, so
// the four slots are reused.
TEST(WriterSwitches, SequentialWritersAreAlwaysOne) {
  std::mt19937 rng(20261217);
  for (int run = 0; run < 200; ++run) {
    Switches s;
    Clock::time_point t = t0;
    for (int k = 0; k < 12; ++k) {
      const int writer = k % 5;
      const int n = 11 + static_cast<int>(rng() % 30);
      for (int i = 0; i < n; ++i, t += ms(10)) ASSERT_EQ(s.sample(writer, t), 1) << "run " << run << " writer " << k;
      t += ms(rng() % 150);
    }
  }
}
}  // namespace
