// The BarrettHand's supervisory protocol byte for byte, and the driver against its emulator over
// a pseudo-terminal: initialise, the grasp (every finger stalls on the object), open, spread, an
// error answered by the hand, the line unplugged.
#include "phri/drivers/bh8_driver.hpp"
#include "phri/drivers/bh8_emulator.hpp"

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
}  // namespace

TEST(Bh8Protocol, CommandsAreByteExact) {
  EXPECT_EQ(bh8::initialize(), "HI\r");
  EXPECT_EQ(bh8::close("G"), "GC\r");
  EXPECT_EQ(bh8::open("G"), "GO\r");
  EXPECT_EQ(bh8::terminate(""), "T\r");
  EXPECT_EQ(bh8::move("S", 1575), "SM 1575\r");
  EXPECT_EQ(bh8::get("1234", "P"), "1234FGET P\r");
  EXPECT_EQ(bh8::get("123", "SG"), "123FGET SG\r");
}

TEST(Bh8Protocol, AnswersSplitAtThePromptWithOrWithoutTheEcho) {
  bh8::AnswerSplitter s;
  bh8::Answer a;
  s.push("1234FGET P\r\n7300 7300 7300 1575\r\n=> ");
  ASSERT_EQ(s.next("1234FGET P\r", a), bh8::ParseResult::Ok);
  ASSERT_EQ(a.lines.size(), 1u);
  EXPECT_EQ(a.lines[0], "7300 7300 7300 1575");
  EXPECT_FALSE(a.error);
  s.push("7300 7300 7300 1575\r\n=");
  EXPECT_EQ(s.next("1234FGET P\r", a), bh8::ParseResult::Incomplete);
  s.push("> ");
  ASSERT_EQ(s.next("1234FGET P\r", a), bh8::ParseResult::Ok);  // a hand that does not echo
  EXPECT_EQ(a.lines[0], "7300 7300 7300 1575");
  s.push("GC\r\nERR 16: hand not initialized (HI)\r\n=> ");
  ASSERT_EQ(s.next("GC\r", a), bh8::ParseResult::Ok);
  EXPECT_TRUE(a.error);
  EXPECT_EQ(a.error_text, "ERR 16: hand not initialized (HI)");
  std::vector<long> v;
  EXPECT_TRUE(bh8::parseIntegers("7300 7300 7300 1575", 4, v));
  EXPECT_EQ(v, (std::vector<long>{7300, 7300, 7300, 1575}));
  EXPECT_FALSE(bh8::parseIntegers("7300 7300 x", 3, v));
  EXPECT_FALSE(bh8::parseIntegers("1 2 3 4 5", 4, v));
  EXPECT_FALSE(bh8::parseIntegers("99999999999999999999", 1, v));
}

class Bh8OverAPty : public ::testing::Test {
 protected:
  void SetUp() override {
    pty_ = openPty();
    master_ = std::make_unique<SerialPort>(pty_.master, "pty master");
    Bh8EmulatorConfig c;
    c.object_counts = {9000, 9500, 8800};  // a cylinder between the fingers
    emu_ = std::make_unique<Bh8Emulator>(c);
  }
  void TearDown() override { stopServer(); }
  void startServer() { server_ = std::thread([this] { serve(*emu_, *master_, now, stop_); }); }
  void stopServer() {
    stop_ = true;
    if (server_.joinable()) server_.join();
  }
  Pty pty_;
  std::unique_ptr<SerialPort> master_;
  std::unique_ptr<Bh8Emulator> emu_;
  std::atomic<bool> stop_{false};
  std::thread server_;
};

TEST_F(Bh8OverAPty, InitialisesGraspsOpensAndSpreads) {
  startServer();
  SerialPort port(pty_.slave_path, 9600);
  Bh8Driver d(port, Bh8DriverConfig{}, now);
  d.start();
  HandState s;
  ASSERT_EQ(d.read(s), HandResult::Ok) << d.message();
  for (double f : s.finger_rad) EXPECT_EQ(f, 0.0);  // HI opened the fingers
  ASSERT_EQ(d.close(), HandResult::Ok) << d.message();
  ASSERT_EQ(d.read(s), HandResult::Ok) << d.message();
  EXPECT_TRUE(s.grasped);
  EXPECT_NEAR(s.finger_rad[0], 9000 * bh8::kFingerRadPerCount, 1e-12);
  EXPECT_NEAR(s.finger_rad[2], 8800 * bh8::kFingerRadPerCount, 1e-12);
  EXPECT_GT(s.strain[1], 0.5);
  ASSERT_EQ(d.open(), HandResult::Ok);
  ASSERT_EQ(d.read(s), HandResult::Ok);
  EXPECT_FALSE(s.grasped);
  EXPECT_EQ(s.strain[0], 0.0);
  ASSERT_EQ(d.spread(M_PI / 2), HandResult::Ok);
  ASSERT_EQ(d.read(s), HandResult::Ok);
  EXPECT_NEAR(s.spread_rad, 1575 * bh8::kSpreadRadPerCount, 1e-12);
  EXPECT_EQ(d.spread(4.0), HandResult::Error);
  EXPECT_EQ(d.message(), "spread: expected 0..pi rad, got 4.000000");
  EXPECT_EQ(d.stop(), HandResult::Ok);
}

TEST_F(Bh8OverAPty, AClosingHandWithNothingBetweenItsFingersIsNoGrasp) {
  emu_->setObject({-1, -1, -1});
  startServer();
  SerialPort port(pty_.slave_path, 9600);
  Bh8Driver d(port, Bh8DriverConfig{}, now);
  d.start();
  ASSERT_EQ(d.close(), HandResult::Ok);
  HandState s;
  ASSERT_EQ(d.read(s), HandResult::Ok);
  EXPECT_FALSE(s.grasped);
  EXPECT_NEAR(s.finger_rad[0], 140 * M_PI / 180, 1e-9);  // at the end of travel
}

TEST_F(Bh8OverAPty, AnUnpluggedLineIsReportedAtOnce) {
  startServer();
  SerialPort port(pty_.slave_path, 9600);
  Bh8Driver d(port, Bh8DriverConfig{}, now);
  d.start();
  HandState s;
  ASSERT_EQ(d.read(s), HandResult::Ok);
  stopServer();
  master_->close();
  const double t = now();
  EXPECT_EQ(d.read(s), HandResult::Closed);
  EXPECT_EQ(d.message(), "serial port " + pty_.slave_path + " closed");
  EXPECT_LT(now() - t, 0.5);
}

TEST(Bh8Emulated, AnswersAnUninitialisedHandsMotionWithAnError) {
  Bh8Emulator emu(Bh8EmulatorConfig{});
  std::string out;
  emu.receive("GC\r", 0.0, out);
  EXPECT_EQ(out, "GC\r\nERR 16: hand not initialized (HI)\r\n=> ");
  out.clear();
  emu.receive("XYZ\r", 0.1, out);
  EXPECT_EQ(out, "XYZ\r\nERR 1: unknown command XYZ\r\n=> ");
}
