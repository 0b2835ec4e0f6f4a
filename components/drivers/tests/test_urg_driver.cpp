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
#include <future>
#include <cstdio>
#include <cstdlib>

#include <algorithm>
#include <filesystem>
#include <limits>
#include <unistd.h>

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

// A zero timeout still takes what the line holds (the process polls at 200 Hz without waiting).
TEST_F(UrgOverAPty, AZeroTimeoutPollTakesWhatTheLineHolds) {
  startServer();
  SerialPort port(pty_.slave_path, 115200);
  UrgDriver d(port, {}, now);
  d.start();
  LaserScanOut s;
  int scans = 0;
  const double t0 = now();
  while (now() - t0 < 0.55) {
    if (d.poll(0.0, s) == UrgPoll::Scan) ++scans;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  EXPECT_GE(scans, 4);
  EXPECT_LE(scans, 6);
  EXPECT_EQ(s.ranges_m.size(), 682u);
}

// phri-sim's ray cast (682 rays over 239.77 deg, sim.laser's defaults) at the URG's 682 steps
// (239.41 deg): each step takes the nearest ray; inf is the URG's "no return" (code 1, which the
// driver turns back into +inf), NaN its error code 0, a range clamped to [20, dmax] mm; steps
// outside the cast are code 0.
TEST(UrgEmulatorRays, TheRayCastIsServedAtTheSensorsSteps) {
  const UrgEmulatorConfig c;
  const int rays = 682;
  const double fov = 239.77 * M_PI / 180, a0 = -fov / 2, inc = fov / (rays - 1);
  std::vector<float> r(rays);
  for (int i = 0; i < rays; ++i) r[static_cast<std::size_t>(i)] = 1.0f + 0.001f * static_cast<float>(i);
  const int front = static_cast<int>(std::lround(-a0 / inc));  // the ray straight ahead
  r[static_cast<std::size_t>(front)] = std::numeric_limits<float>::infinity();
  r[static_cast<std::size_t>(front + 1)] = std::nanf("");
  r[0] = 0.005f;    // nearer than the sensor's 20 mm
  r[rays - 1] = 9.0f;  // beyond its 5600 mm
  std::vector<std::uint32_t> out;
  rangesAtSteps(a0, inc, r.data(), r.size(), c, out);
  ASSERT_EQ(out.size(), 682u);
  for (int s = c.amin; s <= c.amax; ++s) {
    const double a = (s - c.afrt) * 2 * M_PI / c.ares;
    const auto k = static_cast<std::size_t>(std::lround((a - a0) / inc));
    const std::uint32_t v = out[static_cast<std::size_t>(s - c.amin)];
    if (k == static_cast<std::size_t>(front)) EXPECT_EQ(v, 1u) << "step " << s;
    else if (k == static_cast<std::size_t>(front + 1)) EXPECT_EQ(v, 0u) << "step " << s;
    else if (k == 0) EXPECT_EQ(v, 20u);
    else if (k == static_cast<std::size_t>(rays - 1)) EXPECT_EQ(v, 5600u);
    else EXPECT_EQ(v, static_cast<std::uint32_t>(std::lround(1000.0 * r[k]))) << "step " << s;
  }
  EXPECT_EQ(out[static_cast<std::size_t>(c.afrt - c.amin)], 1u);  // step 384 is straight ahead
  // A narrower cast: the steps outside it are code 0.
  rangesAtSteps(-0.5, 0.01, r.data(), 101, c, out);
  EXPECT_EQ(out.front(), 0u);
  EXPECT_EQ(out.back(), 0u);
  EXPECT_EQ(out[static_cast<std::size_t>(c.afrt - c.amin)], 1050u);  // ray 50 of the narrow cast
  rangesAtSteps(0, 0, r.data(), r.size(), c, out);  // no increment: nothing usable
  EXPECT_EQ(std::count(out.begin(), out.end(), 0u), 682);
}

// The emulator's line by name: pty:NAME links the slave per domain; a stale link (a killed
// emulator's) is replaced, and the link goes with its owner.
TEST(PtyLinks, ALinkPerDomainReplacesAStaleOneAndGoesWithItsOwner) {
  EXPECT_EQ(serialDevicePath("/dev/ttyACM0", 7), "/dev/ttyACM0");
  const std::string path = serialDevicePath("pty:urg-test", 7);
  EXPECT_EQ(path, ptyLinkPath("urg-test-7"));
  Pty a = openPty(), b = openPty();
  {
    PtyLink first(path, a.slave_path);
    char target[256] = {};
    ASSERT_GT(::readlink(path.c_str(), target, sizeof target - 1), 0);
    EXPECT_EQ(std::string(target), a.slave_path);
    PtyLink second(path, b.slave_path);  // as a new emulator after a SIGKILL
    const ssize_t n = ::readlink(path.c_str(), target, sizeof target - 1);
    ASSERT_GT(n, 0);
    EXPECT_EQ(std::string(target, static_cast<std::size_t>(n)), b.slave_path);
    SerialPort opened(path, 115200);  // a driver opens it as a device
    EXPECT_TRUE(opened.open());
  }
  EXPECT_FALSE(std::filesystem::exists(path));
  ::close(a.master);
  ::close(b.master);
}

// An emulator's write to a pty whose driver closed its end (or never read): the line fills, and
// poll() then reports the hang-up, not room to write. SerialPort::write took any poll answer for
// room and retried for ever: phri-urg-emulator spun in one tick (16517 loop overruns in a
// make demo run), served no scan and ignored SIGTERM. It now returns within its time bound.
TEST(SerialPortWrite, AFullLineWhoseReaderLeftReturnsInsteadOfSpinning) {
  for (const bool slave_opened_then_closed : {false, true}) {
    Pty pty = openPty();
    SerialPort master(pty.master, "pty master");
    if (slave_opened_then_closed) {
      SerialPort slave(pty.slave_path, 115200);
      slave.write("hello");
    }  // the driver's end closed again
    const std::string chunk(4096, 'x');
    auto writer = std::async(std::launch::async, [&] {
      SerialResult last = SerialResult::Ok;
      for (int i = 0; i < 64 && last == SerialResult::Ok; ++i) last = master.write(chunk);  // 256 kB: more than a pty holds
      return last;
    });
    const bool done = writer.wait_for(std::chrono::seconds(3)) == std::future_status::ready;
    if (!done) {
      ADD_FAILURE() << "SerialPort::write still spinning after 3 s (slave opened then closed: " << slave_opened_then_closed << ")";
      std::fflush(stdout);
      std::_Exit(1);  // the writer thread cannot be joined
    }
    EXPECT_NE(writer.get(), SerialResult::Ok) << slave_opened_then_closed;
  }
}
