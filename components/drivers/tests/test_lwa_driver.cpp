// The LWA driver against the emulated PowerCube chain over the socketpair test bus: set-up,
// homing, velocity commands, and each defence: a stale stream, a command past a limit, a module
// error, a module that stops answering, bus-off, and the modules' own watchdog.
#include "phri/drivers/lwa_driver.hpp"
#include "phri/drivers/powercube_emulator.hpp"
#include "phri/kinematics/model.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <thread>

using namespace phri::drivers;
namespace pc = phri::drivers::powercube;

namespace {

double maxAbs(const std::vector<double>& v) {
  double m = 0;
  for (double x : v) m = std::max(m, std::fabs(x));
  return m;
}

double steadyNow() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

class LwaOverTheTestBus : public ::testing::Test {
 protected:
  void SetUp() override {
    model_ = std::make_unique<phri::kin::ChainModel>(
        phri::kin::ChainModel::fromYamlFile(std::string(PHRI_SOURCE_DIR) + "/config/robots/aros.yaml"));
    std::vector<pc::EmulatedModule> mods;
    for (int j = 0; j < 7; ++j) {
      pc::EmulatedModule m;
      m.address = j + 1;
      m.serial = 41000u + static_cast<unsigned>(j);
      m.position_rad = 0.1 * (j + 1) * (j % 2 ? -1 : 1);
      m.homing_time_s = 0.05;
      m.max_vel_rad_s = 2.0;  // the driver writes the robot file's limits at start
      m.max_acc_rad_s2 = 10.0;
      mods.push_back(m);
    }
    emu_ = std::make_unique<pc::PowerCubeEmulator>(mods);
  }
  void TearDown() override { stopEmulator(); }

  void startEmulator() {
    server_ = std::thread([this] { pc::serve(*emu_, bus_.b, steadyNow, stop_, 500); });
  }
  void stopEmulator() {
    stop_ = true;
    if (server_.joinable()) server_.join();
  }

  LwaDriverConfig config() const {
    LwaDriverConfig c;
    for (int j = 0; j < 7; ++j) c.addresses.push_back(j + 1);
    for (const auto& l : model_->limits()) c.limits.push_back({l.min_rad, l.max_rad, l.max_velocity_rad_s, l.max_acceleration_rad_s2});
    c.joint_names = model_->jointNames();
    c.reply_timeout_s = 0.02;   // generous on a loaded test host; the silent-module test uses the default
    c.module_silent_s = 0.25;
    return c;
  }

  // Cycles at 100 Hz for duration_s; cmd(t) gives the velocities (empty: no new command).
  template <class F>
  CycleResult run(LwaDriver& d, double duration_s, F&& cmd, std::vector<double>& held, double& received) {
    CycleResult last = CycleResult::Ok;
    const double t0 = steadyNow();
    auto next = std::chrono::steady_clock::now();
    while (steadyNow() - t0 < duration_s) {
      const double t = steadyNow();
      if (cmd(t - t0, held)) received = t;
      last = d.cycle(JointCommandIn{held.data(), static_cast<int>(held.size()), received}, t);
      if (last == CycleResult::Halted) break;
      next += std::chrono::milliseconds(10);
      std::this_thread::sleep_until(next);
    }
    return last;
  }

  std::unique_ptr<phri::kin::ChainModel> model_;
  std::unique_ptr<pc::PowerCubeEmulator> emu_;
  SocketPairBus bus_ = makeSocketPairBus();
  std::atomic<bool> stop_{false};
  std::thread server_;
};

}  // namespace

TEST_F(LwaOverTheTestBus, StartsHomesAndFollowsVelocityCommands) {
  startEmulator();
  LwaDriver d(bus_.a, config(), steadyNow);
  d.start();
  EXPECT_EQ(d.state(), LwaState::Ready);
  for (int j = 0; j < 7; ++j) EXPECT_NEAR(d.readback().q[static_cast<std::size_t>(j)], 0.1 * (j + 1) * (j % 2 ? -1 : 1), 1e-6);
  d.home();
  std::vector<double> v(7, 0.0);
  double received = -1;
  // A smooth profile within the limits: 0.2 sin(pi t) rad/s on every joint for 1 s.
  const CycleResult r = run(d, 1.0, [](double t, std::vector<double>& out) {
    for (auto& x : out) x = 0.2 * std::sin(M_PI * t);
    return true;
  }, v, received);
  EXPECT_EQ(r, CycleResult::Ok) << d.message();
  EXPECT_EQ(d.counters().refused_commands, 0u) << d.message();
  EXPECT_EQ(d.state(), LwaState::Running);
  stopEmulator();
  for (int j = 0; j < 7; ++j) {
    const auto& s = emu_->state(j + 1);
    EXPECT_TRUE(s.state & pc::state::kHomeOk);
    // The module moved by the integral of the commands (0.4/pi rad over the half sine), within the
    // ramp and cycle timing of a real-time loop.
    EXPECT_NEAR(s.position_rad - 0.1 * (j + 1) * (j % 2 ? -1 : 1), 0.4 / M_PI, 0.02) << "joint " << j + 1;
    EXPECT_NEAR(d.readback().q[static_cast<std::size_t>(j)], s.position_rad, 0.01);
  }
  EXPECT_GT(d.counters().cycles, 80u);
}

TEST_F(LwaOverTheTestBus, AStaleCommandStreamBrakesToRestAtTheLimits) {
  startEmulator();
  LwaDriver d(bus_.a, config(), steadyNow);
  d.start();
  d.home();
  std::vector<double> v(7, 0.0);
  double received = -1;
  // Ramp to 0.3 rad/s within the limits, then the stream falls silent.
  run(d, 0.5, [](double t, std::vector<double>& out) {
    for (auto& x : out) x = std::min(0.3, 0.6 * t);
    return true;
  }, v, received);
  ASSERT_EQ(d.state(), LwaState::Running) << d.message();
  const CycleResult r = run(d, 0.6, [](double, std::vector<double>&) { return false; }, v, received);
  EXPECT_EQ(r, CycleResult::Stale);
  EXPECT_GT(d.counters().stale_cycles, 10u);
  EXPECT_EQ(maxAbs(d.readback().commanded), 0.0);  // at rest, not holding the last command
  EXPECT_NEAR(maxAbs(d.readback().qdot), 0.0, 1e-6);
  EXPECT_EQ(d.state(), LwaState::Ready);
}

TEST_F(LwaOverTheTestBus, RefusesACommandPastEachLimitAndBrakes) {
  startEmulator();
  LwaDriver d(bus_.a, config(), steadyNow);
  d.start();
  d.home();
  const double t = steadyNow();
  std::vector<double> v(7, 0.0);
  v[3] = 0.9;  // joint4's limit: 41.2 deg/s = 0.7191 rad/s
  EXPECT_EQ(d.cycle(JointCommandIn{v.data(), 7, t}, t), CycleResult::Refused);
  EXPECT_EQ(d.message(), "joint4: velocity 0.9000 rad/s beyond its limit 0.7191 rad/s");
  v[3] = 0.5;  // within the velocity limit, but 0.5 rad/s in 10 ms: 50 rad/s^2 against 2.876
  EXPECT_EQ(d.cycle(JointCommandIn{v.data(), 7, t + 0.01}, t + 0.01), CycleResult::Refused);
  EXPECT_EQ(d.message(), "joint4: acceleration 50.000 rad/s^2 beyond its limit 2.876 rad/s^2");
  std::vector<double> wrong(6, 0.0);
  EXPECT_EQ(d.cycle(JointCommandIn{wrong.data(), 6, t + 0.02}, t + 0.02), CycleResult::Refused);
  EXPECT_EQ(d.message(), "command: expected 7 velocities, got 6");
  v.assign(7, 0.0);
  v[0] = std::nan("");
  EXPECT_EQ(d.cycle(JointCommandIn{v.data(), 7, t + 0.03}, t + 0.03), CycleResult::Refused);
  EXPECT_EQ(d.message(), "joint1: velocity not finite");
  EXPECT_EQ(d.counters().refused_commands, 4u);
  EXPECT_EQ(maxAbs(d.readback().commanded), 0.0);  // nothing refused reached a module
}

// Two 100 Hz loops alias: a late command and its successor arrive within one driver cycle, which
// then passes on a step the controller took over two periods. Judged over the periods its sequence
// numbers span (two skipped at most), it passes; the same step with no command skipped, or a step
// of many periods' worth behind a large gap, is refused.
TEST_F(LwaOverTheTestBus, AStepOverSkippedCommandsIsJudgedOverTheirPeriods) {
  startEmulator();
  LwaDriver d(bus_.a, config(), steadyNow);
  d.start();
  d.home();
  const double a = model_->limits()[3].max_acceleration_rad_s2;  // joint4: 2.876 rad/s^2
  const double t = steadyNow();
  std::vector<double> v(7, 0.0);
  std::uint64_t seq = 10;
  ASSERT_EQ(d.cycle(JointCommandIn{v.data(), 7, t, seq}, t), CycleResult::Ok) << d.message();
  v[3] = 1.9 * a * 0.01;  // command 12 after 10: two periods' steps in one cycle
  seq += 2;
  EXPECT_EQ(d.cycle(JointCommandIn{v.data(), 7, t + 0.01, seq}, t + 0.01), CycleResult::Ok) << d.message();
  v[3] += 1.9 * a * 0.01;  // the next one in sequence with the same step: refused
  ++seq;
  EXPECT_EQ(d.cycle(JointCommandIn{v.data(), 7, t + 0.02, seq}, t + 0.02), CycleResult::Refused);
  EXPECT_EQ(d.message(), "joint4: acceleration 5.465 rad/s^2 beyond its limit 2.876 rad/s^2");
  // After a refusal (braking) the step is judged over the cycle again, whatever the gap.
  const double braking = d.readback().commanded[3];
  ASSERT_GT(braking, 0.0);
  v[3] = braking + 1.5 * a * 0.01;
  seq += 2;
  EXPECT_EQ(d.cycle(JointCommandIn{v.data(), 7, t + 0.03, seq}, t + 0.03), CycleResult::Refused);
  EXPECT_EQ(d.message(), "joint4: acceleration 4.314 rad/s^2 beyond its limit 2.876 rad/s^2");
  // At rest, then a gap of 10 commands carrying 5 periods' step: 3 periods count at most.
  v.assign(7, 0.0);
  double now = t + 0.04;
  for (int k = 0; k < 10; ++k, now += 0.01) {  // in real time: the modules' own ramp to rest
    d.cycle(JointCommandIn{v.data(), 7, now, ++seq}, now);
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_EQ(d.cycle(JointCommandIn{v.data(), 7, now, ++seq}, now), CycleResult::Ok) << d.message();
  ASSERT_LT(maxAbs(d.readback().qdot), 1e-9);
  v[3] = 5 * a * 0.01;
  seq += 10;
  now += 0.01;
  EXPECT_EQ(d.cycle(JointCommandIn{v.data(), 7, now, seq}, now), CycleResult::Refused);
  EXPECT_EQ(d.message(), "joint4: acceleration 4.794 rad/s^2 beyond its limit 2.876 rad/s^2");
  // A command without a sequence number (0) is judged over the cycle.
  v[3] = 0;
  for (int k = 0; k < 10; ++k) now += 0.01, d.cycle(JointCommandIn{v.data(), 7, now, ++seq}, now);
  ASSERT_EQ(d.state(), LwaState::Running) << d.message();
  v[3] = 1.5 * a * 0.01;
  now += 0.01;
  EXPECT_EQ(d.cycle(JointCommandIn{v.data(), 7, now, 0}, now), CycleResult::Refused);
  EXPECT_EQ(d.message(), "joint4: acceleration 4.314 rad/s^2 beyond its limit 2.876 rad/s^2");
  LwaDriverConfig bad = config();
  bad.max_skipped_commands = -1;
  try {
    LwaDriver x(bus_.a, bad, steadyNow);
    ADD_FAILURE() << "accepted max_skipped_commands -1";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "LWA driver: max_skipped_commands: expected >= 0, got -1");
  }
}


// The same aliasing at a stream's start: the controller's first two commands (from rest) arrive
// within the driver's first cycle with one. Judged from the stream's first sequence number, the
// second one's step (two periods' worth from zero) passes; without it, over the cycle, it is refused.
TEST_F(LwaOverTheTestBus, AStreamsFirstStepFromRestIsJudgedFromItsFirstCommand) {
  startEmulator();
  LwaDriver d(bus_.a, config(), steadyNow);
  d.start();
  d.home();
  const double a = model_->limits()[3].max_acceleration_rad_s2;
  const double t = steadyNow();
  std::vector<double> v(7, 0.0);
  v[3] = 1.9 * a * 0.01;  // command 21 of a stream that began at 20
  JointCommandIn in{v.data(), 7, t, 21};
  EXPECT_EQ(d.cycle(in, t), CycleResult::Refused) << "no stream start known: over the cycle";
  EXPECT_EQ(d.message(), "joint4: acceleration 5.465 rad/s^2 beyond its limit 2.876 rad/s^2");
  for (int k = 0; k < 20 && maxAbs(d.readback().qdot) > 0; ++k) {  // back at rest
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    d.cycle(JointCommandIn{}, steadyNow());
  }
  ASSERT_EQ(maxAbs(d.readback().commanded), 0.0);
  in.stream_start_sequence = 20;
  const double t2 = steadyNow();
  in.received_s = t2;
  EXPECT_EQ(d.cycle(in, t2), CycleResult::Ok) << d.message();
}
TEST_F(LwaOverTheTestBus, RefusesAVelocityThatWouldPassAPositionLimit) {
  // joint2 stands 0.0002 rad short of its upper limit.
  std::vector<pc::EmulatedModule> mods;
  for (int j = 0; j < 7; ++j) {
    pc::EmulatedModule m;
    m.address = j + 1;
    m.homing_time_s = 0.01;
    m.position_rad = j == 1 ? model_->limits()[1].max_rad - 0.0002 : 0.0;
    mods.push_back(m);
  }
  emu_ = std::make_unique<pc::PowerCubeEmulator>(mods);
  startEmulator();
  LwaDriver d(bus_.a, config(), steadyNow);
  d.start();
  d.home();
  const double t = steadyNow();
  std::vector<double> v(7, 0.0);
  v[1] = 0.03;  // within the acceleration limit, but 0.0003 rad in one period: past the limit
  EXPECT_EQ(d.cycle(JointCommandIn{v.data(), 7, t}, t), CycleResult::Refused);
  EXPECT_EQ(d.message(), "joint2: would pass its position limit 91.00 deg (at 90.99 deg, 0.0300 rad/s)");
  v[1] = -0.03;  // away from the limit: allowed
  EXPECT_EQ(d.cycle(JointCommandIn{v.data(), 7, t + 0.01}, t + 0.01), CycleResult::Ok) << d.message();
}

TEST_F(LwaOverTheTestBus, AModuleErrorHaltsEveryModuleNamingTheJoint) {
  startEmulator();
  LwaDriver d(bus_.a, config(), steadyNow);
  d.start();
  d.home();
  std::vector<double> v(7, 0.0);
  double received = -1;
  bool injected = false;
  const CycleResult r = run(d, 1.0, [&](double t, std::vector<double>& out) {
    for (auto& x : out) x = std::min(0.2, 0.5 * t);
    if (t > 0.4 && !injected) {
      emu_->injectState(4, pc::state::kError | pc::state::kTowError);
      injected = true;
    }
    return true;
  }, v, received);
  EXPECT_EQ(r, CycleResult::Halted);
  EXPECT_EQ(d.message(), "joint4 (module 4): error, halted, tow error");
  EXPECT_EQ(d.haltedJoint(), 3);
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  stopEmulator();
  for (int j = 0; j < 7; ++j) EXPECT_TRUE(emu_->state(j + 1).state & pc::state::kHalted) << "module " << j + 1;
  // Latched: a later command does not move anything.
  const double t = steadyNow();
  EXPECT_EQ(d.cycle(JointCommandIn{v.data(), 7, t}, t), CycleResult::Halted);
}

TEST_F(LwaOverTheTestBus, AModuleThatStopsAnsweringHaltsWithinOneDeadline) {
  startEmulator();
  LwaDriverConfig c = config();
  c.reply_timeout_s = LwaDriverConfig{}.reply_timeout_s;
  c.module_silent_s = LwaDriverConfig{}.module_silent_s;
  LwaDriver d(bus_.a, c, steadyNow);
  d.start();
  d.home();
  std::vector<double> v(7, 0.0);
  double received = -1;
  double silenced_at = -1, halted_at = -1;
  const double t0 = steadyNow();
  run(d, 1.0, [&](double t, std::vector<double>& out) {
    if (t > 0.3 && silenced_at < 0) {
      emu_->setSilent(3, true);
      silenced_at = steadyNow();
    }
    for (auto& x : out) x = 0;
    return true;
  }, v, received);
  ASSERT_EQ(d.state(), LwaState::Halted);
  halted_at = steadyNow();
  (void)t0;
  EXPECT_EQ(d.haltedJoint(), 2);
  EXPECT_EQ(d.message().rfind("joint3 (module 3): no reply for ", 0), 0u) << d.message();
  // Within one deadline (30 ms) plus the cycle that notices it.
  EXPECT_LT(halted_at - silenced_at, 0.03 + 0.02 + 0.05) << d.message();
}

TEST_F(LwaOverTheTestBus, BusOffHaltsAndSaysSo) {
  startEmulator();
  LwaDriver d(bus_.a, config(), steadyNow);
  d.start();
  d.home();
  std::vector<double> v(7, 0.0);
  double t = steadyNow();
  ASSERT_EQ(d.cycle(JointCommandIn{v.data(), 7, t}, t), CycleResult::Ok) << d.message();  // running, watchdogs armed
  CanErrorFrame off;
  off.bus_off = true;
  ASSERT_EQ(bus_.b.sendErrorFrame(off), CanResult::Ok);
  t = steadyNow();
  EXPECT_EQ(d.cycle(JointCommandIn{v.data(), 7, t}, t), CycleResult::Halted);
  EXPECT_EQ(d.message(), "CAN bus off on test-bus:a: the modules' watchdogs halt them");
  EXPECT_EQ(d.haltedJoint(), -1);
}

TEST_F(LwaOverTheTestBus, TheModulesWatchdogHaltsThemWhenTheDriverFallsSilent) {
  startEmulator();
  LwaDriver d(bus_.a, config(), steadyNow);
  d.start();
  d.home();
  std::vector<double> v(7, 0.0);
  double received = -1;
  run(d, 0.3, [](double t, std::vector<double>& out) {
    for (auto& x : out) x = std::min(0.1, 0.5 * t);
    return true;
  }, v, received);
  // The driver process hangs: no frame for 150 ms (the watchdog: 50 ms).
  std::this_thread::sleep_for(std::chrono::milliseconds(150));
  stopEmulator();
  for (int j = 0; j < 7; ++j) {
    const auto& s = emu_->state(j + 1);
    EXPECT_TRUE(s.state & pc::state::kHalted) << "module " << j + 1;
    EXPECT_TRUE(s.state & pc::state::kCommError) << "module " << j + 1;
    EXPECT_LT(std::fabs(s.velocity_rad_s), 0.1);  // braking at its limit from 0.1 rad/s
  }
}

TEST_F(LwaOverTheTestBus, StartNamesTheModuleThatIsMissing) {
  std::vector<pc::EmulatedModule> mods;
  for (int j = 0; j < 6; ++j) {
    pc::EmulatedModule m;
    m.address = j + 1;
    mods.push_back(m);
  }
  emu_ = std::make_unique<pc::PowerCubeEmulator>(mods);
  startEmulator();
  LwaDriver d(bus_.a, config(), steadyNow);
  try {
    d.start();
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "LWA driver: joint7 (module 7): DefAddress request: no reply within 500 ms on test-bus:a");
  }
}

TEST_F(LwaOverTheTestBus, GarbageOnTheBusIsCountedNeverFollowed) {
  startEmulator();
  LwaDriver d(bus_.a, config(), steadyNow);
  d.start();
  d.home();
  // Another node writes garbage in the reply range: short, unknown, NaN.
  for (std::uint8_t k = 0; k < 20; ++k) {
    CanFrame g;
    g.id = 0x0A1 + (k % 7);
    g.dlc = static_cast<std::uint8_t>(k % 9);
    g.data = {0x0A, 0x41, 0x00, 0x00, 0xC0, 0x7F, k, k};
    bus_.b.send(g);
  }
  std::vector<double> v(7, 0.0);
  double received = -1;
  const CycleResult r = run(d, 0.3, [](double, std::vector<double>&) { return true; }, v, received);
  EXPECT_EQ(r, CycleResult::Ok) << d.message();
  EXPECT_GE(d.counters().bad_frames, 10u);
  for (int j = 0; j < 7; ++j) EXPECT_TRUE(std::isfinite(d.readback().qdot[static_cast<std::size_t>(j)]));
}

TEST(LwaDriverConfig, ExpectedCountsAreStated) {
  auto bus = makeSocketPairBus();
  LwaDriverConfig c;
  c.addresses = {1, 2, 3};
  c.limits.resize(2);
  c.joint_names = {"a", "b", "c"};
  try {
    LwaDriver d(bus.a, c, steadyNow);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "LWA driver: expected 3 joint limits (one per module), got 2");
  }
  c.limits.resize(3);
  c.addresses = {1, 2, 2};
  try {
    LwaDriver d(bus.a, c, steadyNow);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "LWA driver: c: module address 2 already used by b");
  }
}
