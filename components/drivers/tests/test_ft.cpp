// The wrist F/T sensor's CAN protocol (ATI Net CAN OEM) byte for byte, and the F/T driver against
// its emulator over the test bus: the wrench in N and N m, tare, the sensor's error status,
// saturation, a silent sensor, a calibration from a file.
#include "phri/drivers/ft_driver.hpp"
#include "phri/drivers/ft_emulator.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <thread>

using namespace phri::drivers;

namespace {
double now() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}
CanFrame raw(std::uint32_t id, std::vector<std::uint8_t> bytes) {
  CanFrame f;
  f.id = id;
  f.dlc = static_cast<std::uint8_t>(bytes.size());
  for (std::size_t i = 0; i < bytes.size(); ++i) f.data[i] = bytes[i];
  return f;
}
// A calibration with cross-coupling: C = 10 (I + 0.05 off-diagonal), 1000 counts per N and per N m.
ati::Calibration calibration() {
  ati::Calibration c;
  for (std::size_t i = 0; i < 6; ++i)
    for (std::size_t k = 0; k < 6; ++k) c.matrix[i][k] = 10.0 * (i == k ? 1.0 : 0.05 * (static_cast<double>((i + k) % 3) - 1));
  c.counts_per_force = 1000;
  c.counts_per_torque = 1000;
  return c;
}
}  // namespace

TEST(AtiCan, RequestsAndAnswersAreByteExact) {
  const CanFrame rg = ati::request(0x20, ati::Opcode::ReadGaugesA);
  EXPECT_EQ(rg.id, 0x200u);
  EXPECT_EQ(rg.dlc, 0);
  const CanFrame rm = ati::request(0x20, ati::Opcode::MatrixRowA, 3);
  EXPECT_EQ(rm.id, 0x202u);
  ASSERT_EQ(rm.dlc, 1);
  EXPECT_EQ(rm.data[0], 3);
  EXPECT_EQ(ati::request(0x01, ati::Opcode::FirmwareVersion).id, 0x01Fu);
  // Gauges, big-endian: status 0x0000, g0 = 1000 (03 E8), g2 = -200 (FF 38), g4 = 1.
  ati::Reply r;
  ASSERT_EQ(ati::decode(raw(0x200, {0x00, 0x00, 0x03, 0xE8, 0xFF, 0x38, 0x00, 0x01}), 0x20, r), ati::DecodeResult::Ok);
  EXPECT_EQ(r.op, ati::Opcode::ReadGaugesA);
  EXPECT_EQ(ati::u16(r, 0), 0);
  EXPECT_EQ(ati::i16(r, 2), 1000);
  EXPECT_EQ(ati::i16(r, 4), -200);
  EXPECT_EQ(ati::i16(r, 6), 1);
  // A matrix row's floats, big-endian: 1.0f = 3F 80 00 00, -2.5f = C0 20 00 00.
  ASSERT_EQ(ati::decode(raw(0x203, {0x3F, 0x80, 0x00, 0x00, 0xC0, 0x20, 0x00, 0x00}), 0x20, r), ati::DecodeResult::Ok);
  EXPECT_EQ(ati::f32(r, 0), 1.0f);
  EXPECT_EQ(ati::f32(r, 4), -2.5f);
  const CanFrame ga = ati::gaugesA(0x20, 0x8040, 1000, -200, 1);
  EXPECT_EQ(ga.id, 0x200u);
  EXPECT_EQ(std::vector<std::uint8_t>(ga.data.begin(), ga.data.end()),
            (std::vector<std::uint8_t>{0x80, 0x40, 0x03, 0xE8, 0xFF, 0x38, 0x00, 0x01}));
  EXPECT_EQ(ati::decode(raw(0x200, {0x00}), 0x20, r), ati::DecodeResult::TooShort);
  EXPECT_EQ(ati::decode(raw(0x210, {0, 0, 0, 0, 0, 0, 0, 0}), 0x20, r), ati::DecodeResult::NotMine);
  EXPECT_EQ(ati::describeStatus(0x8040), "bad active calibration");
  EXPECT_EQ(ati::describeStatus(0x8021), "watchdog reset, supply voltage too low");
}

class FtOverTheTestBus : public ::testing::Test {
 protected:
  void SetUp() override {
    emu_ = std::make_unique<FtEmulator>(0x20, calibration(), [this](double) { return wrench_; });
  }
  void TearDown() override { stopEmulator(); }
  void startEmulator() { server_ = std::thread([this] { serve(*emu_, bus_.b, now, stop_); }); }
  void stopEmulator() {
    stop_ = true;
    if (server_.joinable()) server_.join();
  }
  FtDriverConfig config() const {
    FtDriverConfig c;
    c.reply_timeout_s = 0.02;
    c.setup_timeout_s = 0.05;
    return c;
  }
  std::array<double, 6> wrench_{10, -5, 20, 0.5, -0.2, 0.1};
  std::unique_ptr<FtEmulator> emu_;
  SocketPairBus bus_ = makeSocketPairBus();
  std::atomic<bool> stop_{false};
  std::thread server_;
};

TEST_F(FtOverTheTestBus, ReadsTheWrenchInNewtonsWithTheSensorsCalibration) {
  startEmulator();
  FtDriver d(bus_.a, config(), now);
  d.start();
  EXPECT_EQ(d.serial(), "FT04242");
  EXPECT_EQ(d.calibration().counts_per_force, 1000);
  WrenchOut w;
  ASSERT_EQ(d.read(w, now()), FtResult::Ok) << d.message();
  // One gauge count is about 0.01 N (or N m): the quantisation of int16 gauges through C.
  for (std::size_t i = 0; i < 6; ++i) EXPECT_NEAR(w.wrench[i], wrench_[i], 0.02) << "axis " << i;
}

TEST_F(FtOverTheTestBus, TareRemovesTheGaugeOffset) {
  emu_->setOffset({120, -80, 40, 15, -30, 60});
  startEmulator();
  FtDriver d(bus_.a, config(), now);
  d.start();
  wrench_ = {0, 0, 0, 0, 0, 0};
  WrenchOut w;
  ASSERT_EQ(d.read(w, now()), FtResult::Ok);
  EXPECT_GT(std::fabs(w.wrench[0]), 0.5);  // the offset reads as a wrench
  std::string why;
  ASSERT_TRUE(d.tare(20, why)) << why;
  wrench_ = {3, 0, -7, 0, 0.25, 0};
  ASSERT_EQ(d.read(w, now()), FtResult::Ok);
  for (std::size_t i = 0; i < 6; ++i) EXPECT_NEAR(w.wrench[i], wrench_[i], 0.02) << "axis " << i;
}

TEST_F(FtOverTheTestBus, TheSensorsErrorSaturationAndSilenceAreReportedNeverPassedOn) {
  startEmulator();
  FtDriver d(bus_.a, config(), now);
  d.start();
  WrenchOut w;
  emu_->setStatus(0x8040);
  EXPECT_EQ(d.read(w, now()), FtResult::SensorError);
  EXPECT_EQ(d.message(), "sensor status 0x8040: bad active calibration");
  emu_->setStatus(0);
  wrench_ = {5000, 0, 0, 0, 0, 0};  // far past the range: the gauges clip at the int16 limit
  EXPECT_EQ(d.read(w, now()), FtResult::Saturated);
  EXPECT_EQ(d.message().rfind("gauge 0 saturated (", 0), 0u) << d.message();
  wrench_ = {1, 1, 1, 0, 0, 0};
  ASSERT_EQ(d.read(w, now()), FtResult::Ok);
  emu_->setSilent(true);
  const double t0 = now();
  FtResult r = FtResult::Ok;
  while (r != FtResult::Stale && now() - t0 < 1) r = d.read(w, now());
  EXPECT_EQ(r, FtResult::Stale);
  EXPECT_LT(now() - t0, 0.03 + 0.05);
}

TEST_F(FtOverTheTestBus, ACalibrationFromAFileReplacesTheSensors) {
  startEmulator();
  FtDriver d(bus_.a, config(), now);
  ati::Calibration file = calibration();
  file.counts_per_force = 2000;  // a file that halves the forces
  d.start(&file);
  WrenchOut w;
  ASSERT_EQ(d.read(w, now()), FtResult::Ok);
  EXPECT_NEAR(w.wrench[2], wrench_[2] / 2, 0.02);
  EXPECT_NEAR(w.wrench[3], wrench_[3], 0.02);
}

TEST_F(FtOverTheTestBus, AMissingSensorIsNamedAtStart) {
  FtDriver d(bus_.a, config(), now);
  try {
    d.start();
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "F/T driver (base 0x20): serial number: 0 of 1 answer frames within 50 ms on test-bus:a");
  }
}

// An emulated sensor whose load is not known yet (no reading of phri-sim's yet) is silent to gauge
// reads, never reading zero; it answers the set-up and reports its serial number as configured.
TEST_F(FtOverTheTestBus, HeldGaugesAreSilentNotZero) {
  emu_->holdGauges(true);
  emu_->setSerial("FT-EMU1");
  startEmulator();
  FtDriverConfig c = config();
  c.stale_s = 0.05;
  FtDriver d(bus_.a, c, now);
  d.start();
  EXPECT_EQ(d.serial(), "FT-EMU1");
  WrenchOut w;
  EXPECT_EQ(d.read(w, now()), FtResult::NoAnswer);
  std::this_thread::sleep_for(std::chrono::milliseconds(60));
  EXPECT_EQ(d.read(w, now()), FtResult::Stale);
  emu_->holdGauges(false);
  ASSERT_EQ(d.read(w, now()), FtResult::Ok) << d.message();
  EXPECT_NEAR(w.wrench[2], wrench_[2], 0.02);
}
