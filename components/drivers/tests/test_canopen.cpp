// CANopen / CiA 402 byte for byte (frames written out from CiA 301's expedited SDO and NMT layouts
// and phri's PDO mapping), and the wheel driver against emulated drives over the test bus.
#include "phri/drivers/canopen.hpp"
#include "phri/drivers/ds402_emulator.hpp"
#include "phri/drivers/wheel_driver.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <thread>

using namespace phri::drivers;
namespace co = phri::drivers::canopen;

namespace {
double now() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}
void expectFrame(const CanFrame& f, std::uint32_t id, std::vector<std::uint8_t> bytes) {
  EXPECT_EQ(f.id, id);
  ASSERT_EQ(f.dlc, bytes.size()) << describe(f);
  for (std::size_t i = 0; i < bytes.size(); ++i) EXPECT_EQ(f.data[i], bytes[i]) << "byte " << i << ": " << describe(f);
}
CanFrame raw(std::uint32_t id, std::vector<std::uint8_t> bytes) {
  CanFrame f;
  f.id = id;
  f.dlc = static_cast<std::uint8_t>(bytes.size());
  for (std::size_t i = 0; i < bytes.size(); ++i) f.data[i] = bytes[i];
  return f;
}
}  // namespace

TEST(CanOpen, FramesAreByteExact) {
  expectFrame(co::nmt(co::NmtCommand::Start, 0), 0x000, {0x01, 0x00});
  expectFrame(co::nmt(co::NmtCommand::ResetCommunication, 2), 0x000, {0x82, 0x02});
  expectFrame(co::sync(), 0x080, {});
  expectFrame(co::heartbeat(1, co::NmtState::Operational), 0x701, {0x05});
  // Expedited downloads: 0x2F one byte, 0x2B two, 0x23 four; index little-endian, then sub.
  expectFrame(co::sdoWrite(1, 0x6060, 0, 3, 1), 0x601, {0x2F, 0x60, 0x60, 0x00, 0x03, 0x00, 0x00, 0x00});
  expectFrame(co::sdoWrite(2, 0x1017, 0, 20, 2), 0x602, {0x2B, 0x17, 0x10, 0x00, 0x14, 0x00, 0x00, 0x00});
  expectFrame(co::sdoWrite(1, 0x1600, 1, 0x60400010, 4), 0x601, {0x23, 0x00, 0x16, 0x01, 0x10, 0x00, 0x40, 0x60});
  expectFrame(co::sdoRead(1, 0x6041, 0), 0x601, {0x40, 0x41, 0x60, 0x00, 0x00, 0x00, 0x00, 0x00});
  // RPDO1: controlword 0x000F, target velocity -1000 counts/s (0xFFFFFC18).
  expectFrame(co::rpdo1(2, 0x000F, -1000), 0x202, {0x0F, 0x00, 0x18, 0xFC, 0xFF, 0xFF});
}

TEST(CanOpen, RepliesDecodeFromTheirBytes) {
  co::SdoReply r;
  ASSERT_EQ(co::decodeSdoReply(raw(0x581, {0x60, 0x60, 0x60, 0x00, 0, 0, 0, 0}), r), co::DecodeResult::Ok);
  EXPECT_TRUE(r.write_ack);
  EXPECT_EQ(r.index, 0x6060);
  ASSERT_EQ(co::decodeSdoReply(raw(0x581, {0x4B, 0x41, 0x60, 0x00, 0x37, 0x02, 0, 0}), r), co::DecodeResult::Ok);
  EXPECT_EQ(r.bytes, 2);
  EXPECT_EQ(r.value, 0x0237u);
  EXPECT_EQ(co::driveState(static_cast<std::uint16_t>(r.value)), co::DriveState::OperationEnabled);
  ASSERT_EQ(co::decodeSdoReply(raw(0x582, {0x80, 0x00, 0x20, 0x00, 0x00, 0x00, 0x02, 0x06}), r), co::DecodeResult::Ok);
  EXPECT_TRUE(r.abort);
  EXPECT_EQ(r.value, 0x06020000u);  // object does not exist
  EXPECT_EQ(co::decodeSdoReply(raw(0x581, {0x4B, 0x41}), r), co::DecodeResult::TooShort);
  EXPECT_EQ(co::decodeSdoReply(raw(0x601, {0x4B, 0x41, 0x60, 0, 0, 0, 0, 0}), r), co::DecodeResult::NotMine);
  EXPECT_EQ(co::decodeSdoReply(raw(0x581, {0x41, 0x41, 0x60, 0, 0, 0, 0, 0}), r), co::DecodeResult::Segmented);
  co::Tpdo t;
  ASSERT_EQ(co::decodeTpdo(raw(0x181, {0x37, 0x02, 0xE8, 0x03, 0x00, 0x00}), t), co::DecodeResult::Ok);
  EXPECT_EQ(t.statusword, 0x0237);
  EXPECT_EQ(t.velocity, 1000);
  ASSERT_EQ(co::decodeTpdo(raw(0x282, {0xFF, 0xFF, 0xFF, 0xFF}), t), co::DecodeResult::Ok);
  EXPECT_EQ(t.position, -1);
  co::Emergency e;
  ASSERT_EQ(co::decodeEmergency(raw(0x081, {0x10, 0x23, 0x01, 0, 0, 0, 0, 0}), e), co::DecodeResult::Ok);
  EXPECT_EQ(e.error_code, 0x2310);  // continuous over-current
  EXPECT_EQ(co::decodeEmergency(raw(0x080, {0x10, 0x23, 0x01}), e), co::DecodeResult::NotMine);  // that is SYNC
  int node = 0;
  co::NmtState st;
  ASSERT_EQ(co::decodeHeartbeat(raw(0x702, {0x7F}), node, st), co::DecodeResult::Ok);
  EXPECT_EQ(node, 2);
  EXPECT_EQ(st, co::NmtState::PreOperational);
  EXPECT_EQ(co::decodeHeartbeat(raw(0x702, {0x33}), node, st), co::DecodeResult::BadCommand);
}

TEST(CanOpen, TheStatuswordTableOfCiA402) {
  EXPECT_EQ(co::driveState(0x0250), co::DriveState::SwitchOnDisabled);
  EXPECT_EQ(co::driveState(0x0231), co::DriveState::ReadyToSwitchOn);
  EXPECT_EQ(co::driveState(0x0233), co::DriveState::SwitchedOn);
  EXPECT_EQ(co::driveState(0x0237), co::DriveState::OperationEnabled);
  EXPECT_EQ(co::driveState(0x0217), co::DriveState::QuickStopActive);
  EXPECT_EQ(co::driveState(0x021F), co::DriveState::FaultReactionActive);
  EXPECT_EQ(co::driveState(0x0208), co::DriveState::Fault);
}

class WheelsOverTheTestBus : public ::testing::Test {
 protected:
  void SetUp() override { emu_ = std::make_unique<co::Ds402Emulator>(std::vector<int>{1, 2}); }
  void TearDown() override { stopEmulator(); }
  void startEmulator() { server_ = std::thread([this] { co::serve(*emu_, bus_.b, now, stop_); }); }
  void stopEmulator() {
    stop_ = true;
    if (server_.joinable()) server_.join();
  }
  WheelDriverConfig config() const {
    WheelDriverConfig c;
    c.reply_timeout_s = 0.02;
    c.drive_silent_s = 0.25;
    return c;
  }
  template <class F>
  WheelResult run(WheelDriver& d, double duration_s, F&& cmd) {
    WheelResult last = WheelResult::Ok;
    const double t0 = now();
    auto next = std::chrono::steady_clock::now();
    TwistIn& in = in_;  // the last command carries over from run to run, as in the process
    while (now() - t0 < duration_s) {
      const double t = now();
      if (cmd(t - t0, in)) in.received_s = t, in.present = true;
      last = d.cycle(in, t);
      if (last == WheelResult::Halted) break;
      next += std::chrono::milliseconds(10);
      std::this_thread::sleep_until(next);
    }
    return last;
  }
  TwistIn in_;
  std::unique_ptr<co::Ds402Emulator> emu_;
  SocketPairBus bus_ = makeSocketPairBus();
  std::atomic<bool> stop_{false};
  std::thread server_;
};

TEST_F(WheelsOverTheTestBus, EnablesTheDrivesAndDrivesStraightWithOdometry) {
  startEmulator();
  WheelDriver d(bus_.a, config(), now);
  d.start();
  for (int n : {1, 2}) {
    EXPECT_EQ(emu_->drive(n).nmt, co::NmtState::Operational);
    EXPECT_EQ(emu_->drive(n).state, co::DriveState::OperationEnabled);
  }
  // Ramp to 200 mm/s within the wheels' limits (2 rad/s at 12 rad/s^2), hold 1 s.
  const WheelResult r = run(d, 1.5, [](double t, TwistIn& in) {
    in.v_mm_s = std::min(200.0, 1000.0 * t);
    in.w_rad_s = 0;
    return true;
  });
  EXPECT_EQ(r, WheelResult::Ok) << d.message();
  EXPECT_NEAR(d.odometry().v_mm_s, 200, 1.0);
  // The RPDOs are synchronous: both drives apply their targets at the same SYNC, however far apart
  // the two frames arrived (before, a loaded host drifted the heading: y 0.015 mm in 1.5 s).
  EXPECT_NEAR(d.odometry().theta_rad, 0, 1e-9);
  EXPECT_NEAR(d.odometry().y_mm, 0, 1e-6);
  EXPECT_GT(d.odometry().x_mm, 200 * 1.2);
  EXPECT_LT(d.odometry().x_mm, 200 * 1.5);
}

TEST_F(WheelsOverTheTestBus, TurnsInPlaceAboutTheAxleCentre) {
  startEmulator();
  WheelDriver d(bus_.a, config(), now);
  d.start();
  run(d, 1.0, [](double t, TwistIn& in) {
    in.v_mm_s = 0;
    in.w_rad_s = std::min(0.5, 2.0 * t);
    return true;
  });
  EXPECT_NEAR(d.odometry().w_rad_s, 0.5, 0.01);
  EXPECT_NEAR(d.odometry().x_mm, 0, 0.01);
  EXPECT_GT(d.odometry().theta_rad, 0.3);
}

TEST_F(WheelsOverTheTestBus, AStaleCmdVelBringsThePlatformToRest) {
  startEmulator();
  WheelDriver d(bus_.a, config(), now);
  d.start();
  run(d, 0.5, [](double t, TwistIn& in) {
    in.v_mm_s = std::min(200.0, 1000.0 * t);
    return true;
  });
  const WheelResult r = run(d, 0.6, [](double, TwistIn&) { return false; });
  EXPECT_EQ(r, WheelResult::Stale);
  EXPECT_EQ(emu_->drive(1).velocity, 0.0);
  EXPECT_EQ(emu_->drive(2).velocity, 0.0);
  EXPECT_NEAR(d.odometry().v_mm_s, 0.0, 1e-9);
}

TEST_F(WheelsOverTheTestBus, RefusesACommandPastTheWheelLimits) {
  startEmulator();
  WheelDriver d(bus_.a, config(), now);
  d.start();
  const double t = now();
  TwistIn in{true, 900, 0, t};  // 9 rad/s against 8
  EXPECT_EQ(d.cycle(in, t), WheelResult::Refused);
  EXPECT_EQ(d.message(), "left wheel (node 1): 9.000 rad/s beyond its limit 8.000 rad/s");
  in = {true, 500, 0, t + 0.01};  // 5 rad/s in 10 ms
  EXPECT_EQ(d.cycle(in, t + 0.01), WheelResult::Refused);
  EXPECT_EQ(d.message(), "left wheel (node 1): 500.00 rad/s^2 beyond its limit 12.00 rad/s^2");
}

// A late command and its successor read in one driver cycle: the step its writer took over two
// periods (the writer's stamps say so) is judged over them, not over the driver's one cycle.
TEST_F(WheelsOverTheTestBus, JudgesAStepOverTheIntervalItsWriterTookIt) {
  startEmulator();
  WheelDriver d(bus_.a, config(), now);
  d.start();
  const double t = now();
  TwistIn in{true, 0, 0, t, 100.0};
  EXPECT_EQ(d.cycle(in, t), WheelResult::Ok) << d.message();
  in = {true, 20, 0, t + 0.01, 100.02};  // 0.2 rad/s: 20 rad/s^2 over the cycle, 10 over the writer's 20 ms
  EXPECT_EQ(d.cycle(in, t + 0.01), WheelResult::Ok) << d.message();
  in = {true, 40, 0, t + 0.02, 100.03};  // the same step, its stamps 10 ms apart
  EXPECT_EQ(d.cycle(in, t + 0.02), WheelResult::Refused);
  EXPECT_EQ(d.message(), "left wheel (node 1): 20.00 rad/s^2 beyond its limit 12.00 rad/s^2");
}

TEST_F(WheelsOverTheTestBus, ADriveFaultQuickStopsBothNamingTheWheel) {
  startEmulator();
  WheelDriver d(bus_.a, config(), now);
  d.start();
  bool injected = false;
  const WheelResult r = run(d, 1.0, [&](double t, TwistIn& in) {
    in.v_mm_s = std::min(150.0, 1000.0 * t);
    if (t > 0.4 && !injected) {
      emu_->injectFault(2, 0x2310);
      injected = true;
    }
    return true;
  });
  EXPECT_EQ(r, WheelResult::Halted);
  EXPECT_EQ(d.message(), "right wheel (node 2): emergency 0x2310 (error register 0x01)");
  EXPECT_EQ(d.haltedWheel(), 1);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  stopEmulator();
  EXPECT_EQ(emu_->drive(1).state, co::DriveState::QuickStopActive);
  EXPECT_EQ(emu_->drive(1).velocity, 0.0);  // quick-stopped within 300 ms from 1.5 rad/s
}

TEST_F(WheelsOverTheTestBus, ADriveThatFallsSilentHaltsWithinOneDeadline) {
  startEmulator();
  WheelDriverConfig c = config();
  c.reply_timeout_s = WheelDriverConfig{}.reply_timeout_s;
  c.drive_silent_s = WheelDriverConfig{}.drive_silent_s;
  WheelDriver d(bus_.a, c, now);
  d.start();
  double silenced_at = -1;
  run(d, 1.0, [&](double t, TwistIn& in) {
    if (t > 0.3 && silenced_at < 0) {
      emu_->setSilent(1, true);
      silenced_at = now();
    }
    in.v_mm_s = 0;
    return true;
  });
  ASSERT_TRUE(d.halted());
  EXPECT_EQ(d.message().rfind("left wheel (node 1): no PDO for ", 0), 0u) << d.message();
  EXPECT_LT(now() - silenced_at, 0.1);
}

TEST_F(WheelsOverTheTestBus, TheDrivesStopOnTheirOwnWhenTheDriverFallsSilent) {
  startEmulator();
  WheelDriver d(bus_.a, config(), now);
  d.start();
  run(d, 0.4, [](double t, TwistIn& in) {
    in.v_mm_s = std::min(100.0, 1000.0 * t);
    return true;
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(400));  // the RPDO deadline is 100 ms
  stopEmulator();
  for (int n : {1, 2}) {
    EXPECT_EQ(emu_->drive(n).state, co::DriveState::QuickStopActive);
    EXPECT_EQ(emu_->drive(n).velocity, 0.0);
  }
}

TEST_F(WheelsOverTheTestBus, AMissingDriveIsNamedAtStart) {
  emu_ = std::make_unique<co::Ds402Emulator>(std::vector<int>{1});
  startEmulator();
  WheelDriver d(bus_.a, config(), now);
  try {
    d.start();
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "wheel driver: right wheel (node 2): no boot-up heartbeat within 1 s of a communication reset on test-bus:a");
  }
}
