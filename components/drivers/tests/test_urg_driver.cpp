// The URG-04LX driver against its emulator over a pseudo-terminal: set-up, REP 117 scans, and the
// faults: a garbled checksum (dropped, said), a line that stays garbled (stale within one
// deadline), a serial port unplugged (the pty closed: reported at once), a sensor of another model.
#include "phri/drivers/urg_driver.hpp"
#include "phri/drivers/urg_emulator.hpp"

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

// A room: 1500 mm everywhere, no return beyond the left (code 0), an erroneous step (code 7), and
// 300 mm straight ahead.
std::vector<std::uint32_t> room(double) {
  std::vector<std::uint32_t> r(682, 1500);
  for (int i = 0; i < 40; ++i) r[static_cast<std::size_t>(i)] = 0;
  r[100] = 7;
  r[384 - 44] = 300;
  return r;
}

// Polls until the first scan (or 4 s): the stream is running.
UrgPoll firstScan(UrgDriver& d, LaserScanOut& s) {
  UrgPoll p = UrgPoll::Nothing;
  for (int k = 0; k < 20 && p != UrgPoll::Scan; ++k) p = d.poll(0.2, s);
  return p;
}

class UrgOverAPty : public ::testing::Test {
 protected:
  void SetUp() override {
    pty_ = openPty();
    master_ = std::make_unique<SerialPort>(pty_.master, "pty master");
    emu_ = std::make_unique<UrgEmulator>(UrgEmulatorConfig{}, room);
  }
  void TearDown() override { stopServer(); }
  void startServer() { server_ = std::thread([this] { serve(*emu_, *master_, now, stop_); }); }
  void stopServer() {
    stop_ = true;
    if (server_.joinable()) server_.join();
  }
  Pty pty_;
  std::unique_ptr<SerialPort> master_;
  std::unique_ptr<UrgEmulator> emu_;
  std::atomic<bool> stop_{false};
  std::thread server_;
};

}  // namespace

TEST_F(UrgOverAPty, StartsAndStreamsScansInREP117Form) {
  startServer();
  SerialPort port(pty_.slave_path, 115200);
  UrgDriver d(port, UrgDriverConfig{}, now);
  d.start();
  EXPECT_EQ(d.model(), "SOKUIKI Sensor URG-04LX (phri emulator)");
  int scans = 0;
  LaserScanOut s;
  const double t0 = now();
  while (now() - t0 < 1.05) {
    const UrgPoll p = d.poll(0.2, s);
    ASSERT_TRUE(p == UrgPoll::Scan || p == UrgPoll::Nothing) << toString(p) << ": " << d.message();
    scans += p == UrgPoll::Scan;
  }
  EXPECT_GE(scans, 9);
  EXPECT_LE(scans, 11);
  ASSERT_EQ(s.ranges_m.size(), 682u);
  EXPECT_NEAR(s.angle_min_rad, -340 * 2 * M_PI / 1024, 1e-12);  // step 44, 340 steps right of the front
  EXPECT_NEAR(s.angle_increment_rad, 2 * M_PI / 1024, 1e-15);
  EXPECT_TRUE(std::isinf(s.ranges_m[0]) && s.ranges_m[0] > 0);    // code 0: no return
  EXPECT_TRUE(std::isnan(s.ranges_m[100]));                       // code 7: erroneous
  EXPECT_FLOAT_EQ(s.ranges_m[340], 0.3f);                         // straight ahead
  EXPECT_FLOAT_EQ(s.ranges_m[500], 1.5f);
  EXPECT_EQ(d.counters().dropped, 0u);
  d.stop();
}

TEST_F(UrgOverAPty, AGarbledChecksumDropsTheScanAndSaysWhere) {
  startServer();
  SerialPort port(pty_.slave_path, 115200);
  UrgDriver d(port, UrgDriverConfig{}, now);
  d.start();
  LaserScanOut s;
  UrgPoll p = firstScan(d, s);
  ASSERT_EQ(p, UrgPoll::Scan);
  emu_->garbleNextScans(1);
  bool dropped = false, recovered = false;
  for (int k = 0; k < 40 && !recovered; ++k) {
    p = d.poll(0.2, s);
    if (p == UrgPoll::Dropped) {
      dropped = true;
      EXPECT_EQ(d.message(), "scan dropped: data checksum mismatch in data line 3");
    }
    if (dropped && p == UrgPoll::Scan) recovered = true;
  }
  EXPECT_TRUE(dropped);
  EXPECT_TRUE(recovered);
  EXPECT_EQ(d.counters().dropped, 1u);
}

TEST_F(UrgOverAPty, ALineThatStaysGarbledIsStaleWithinOneDeadline) {
  startServer();
  SerialPort port(pty_.slave_path, 115200);
  UrgDriver d(port, UrgDriverConfig{}, now);
  d.start();
  LaserScanOut s;
  UrgPoll p = firstScan(d, s);
  ASSERT_EQ(p, UrgPoll::Scan);
  const double last_good = s.received_s;
  emu_->garbleNextScans(1000);
  double stale_at = -1;
  for (int k = 0; k < 100 && stale_at < 0; ++k)
    if (d.poll(0.05, s) == UrgPoll::Stale) stale_at = now();
  ASSERT_GT(stale_at, 0);
  // The deadline is 0.3 s (three scans); noticed within the poll that passes it.
  EXPECT_GE(stale_at - last_good, 0.3);
  EXPECT_LT(stale_at - last_good, 0.3 + 0.1);
}

TEST_F(UrgOverAPty, AnUnpluggedPortIsReportedAtOnce) {
  startServer();
  SerialPort port(pty_.slave_path, 115200);
  UrgDriver d(port, UrgDriverConfig{}, now);
  d.start();
  LaserScanOut s;
  UrgPoll p = firstScan(d, s);
  ASSERT_EQ(p, UrgPoll::Scan);
  stopServer();
  const double t = now();
  master_->close();  // the sensor's end of the line is gone
  for (int k = 0; k < 20 && p != UrgPoll::Closed; ++k) p = d.poll(0.05, s);
  EXPECT_EQ(p, UrgPoll::Closed);
  EXPECT_EQ(d.message(), "serial port " + pty_.slave_path + " closed");
  EXPECT_LT(now() - t, 0.3);
}

TEST_F(UrgOverAPty, ASensorOfAnotherGeometryIsRefusedAtStart) {
  UrgEmulatorConfig other;
  other.afrt = 540;  // a UTM-30LX's front step
  other.ares = 1440;
  emu_ = std::make_unique<UrgEmulator>(other, room);
  startServer();
  SerialPort port(pty_.slave_path, 115200);
  UrgDriver d(port, UrgDriverConfig{}, now);
  try {
    d.start();
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "URG driver on " + pty_.slave_path + ": PP: ARES: expected 1024, got 1440");
  }
}

TEST(SerialPortOpen, AMissingDeviceIsAClearError) {
  try {
    SerialPort p("/dev/phri-no-such-tty", 115200);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "serial port /dev/phri-no-such-tty: No such file or directory");
  }
  EXPECT_THROW(SerialPort("/dev/null", 12345), std::runtime_error);
}
