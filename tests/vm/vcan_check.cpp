// Runs inside the test VM (tests/vm/run_vcan_test.sh): each CAN driver and its emulator on a real
// kernel CAN interface, each on its own SocketCAN socket with the kernel's filters. The arm's bus
// (IFACE) carries the LWA's PowerCube modules (0x0A0..0x100) and the wrist F/T sensor (0x200..0x20F);
// the platform's bus (PLATFORM_IFACE) the wheel drives (CANopen). The LWA: homing, 10 s of
// velocity commands, a stale stream, an emulated module error, a module that stops answering. The
// wheels: enabled, 2 s of cmd_vel, a stale stream, a drive fault. The F/T sensor: 100 readings,
// an error status. Prints one "VCAN-CHECK" line per step and "VCAN-CHECK PASS" or "FAIL" last.
//   vcan_check IFACE PLATFORM_IFACE "name:min,max,vel,acc;..."   (rad, rad/s, rad/s^2, base first)
#include "phri/drivers/ds402_emulator.hpp"
#include "phri/drivers/ft_driver.hpp"
#include "phri/drivers/ft_emulator.hpp"
#include "phri/drivers/lwa_driver.hpp"
#include "phri/drivers/powercube_emulator.hpp"
#include "phri/drivers/wheel_driver.hpp"

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <thread>

using namespace phri::drivers;
namespace pc = phri::drivers::powercube;

namespace {

double now() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

int failures = 0;
void expect(bool ok, const std::string& what) {
  std::printf("VCAN-CHECK %s %s\n", ok ? "ok  " : "FAIL", what.c_str());
  std::fflush(stdout);
  if (!ok) ++failures;
}

struct Run {
  int cycles = 0, ok = 0, stale = 0, refused = 0, halted = 0;
  CycleResult last = CycleResult::Ok;
};

// 100 Hz cycles for duration_s; fresh(t) says whether a new command arrives, vel(t) what it is.
template <class Fresh, class Vel>
Run cycleFor(LwaDriver& d, double duration_s, Fresh fresh, Vel vel, std::vector<double>& cmd, double& received) {
  Run r;
  const double t0 = now();
  auto next = std::chrono::steady_clock::now();
  while (now() - t0 < duration_s) {
    const double t = now();
    if (fresh(t - t0)) {
      for (int j = 0; j < d.nq(); ++j) cmd[static_cast<std::size_t>(j)] = vel(t - t0);
      received = t;
    }
    r.last = d.cycle(JointCommandIn{cmd.data(), d.nq(), received}, t);
    ++r.cycles;
    r.ok += r.last == CycleResult::Ok;
    r.stale += r.last == CycleResult::Stale;
    r.refused += r.last == CycleResult::Refused;
    if (r.last == CycleResult::Halted) {
      ++r.halted;
      break;
    }
    next += std::chrono::milliseconds(10);
    std::this_thread::sleep_until(next);
  }
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: vcan_check IFACE PLATFORM_IFACE \"name:min,max,vel,acc;...\"\n");
    return 2;
  }
  LwaDriverConfig cfg;
  std::vector<pc::EmulatedModule> mods;
  {
    std::stringstream ss(argv[3]);
    std::string item;
    int a = 1;
    while (std::getline(ss, item, ';')) {
      const auto colon = item.find(':');
      JointLimit l;
      if (colon == std::string::npos ||
          std::sscanf(item.c_str() + colon + 1, "%lf,%lf,%lf,%lf", &l.min_rad, &l.max_rad, &l.max_velocity_rad_s,
                      &l.max_acceleration_rad_s2) != 4) {
        std::fprintf(stderr, "vcan_check: limits item %d: expected name:min,max,vel,acc, got '%s'\n", a, item.c_str());
        return 2;
      }
      cfg.joint_names.push_back(item.substr(0, colon));
      cfg.limits.push_back(l);
      cfg.addresses.push_back(a);
      pc::EmulatedModule m;
      m.address = a;
      m.serial = 41250u + static_cast<unsigned>(a);
      m.position_rad = 0.05 * a;
      m.homing_time_s = 0.3;
      mods.push_back(m);
      ++a;
    }
  }
  const double t_boot = now();
  try {
    SocketCanPort driver_port(argv[1]), emulator_port(argv[1]);
    driver_port.setFilters({{pc::kIdAck, 0x7E0}});                      // 0x0A0..0x0BF: replies
    emulator_port.setFilters({{pc::kIdGet, 0x7C0}, {pc::kIdAll, 0x7FF}});  // 0x0C0..0x0FF, 0x100
    pc::PowerCubeEmulator emu(mods);
    std::atomic<bool> stop{false};
    std::thread server([&] { pc::serve(emu, emulator_port, now, stop, 500); });

    LwaDriver d(driver_port, cfg, now);
    d.start();
    expect(d.state() == LwaState::Ready, "start: " + std::to_string(d.nq()) + " modules found on " + argv[1]);
    const double th = now();
    d.home();
    bool homed = true;
    for (const auto& m : mods) homed = homed && (emu.state(m.address).state & pc::state::kHomeOk);
    char b[256];
    std::snprintf(b, sizeof b, "homing: every module homed in %.2f s", now() - th);
    expect(homed, b);

    std::vector<double> cmd(cfg.addresses.size(), 0.0);
    double received = -1;
    // 10 s of velocity commands: 0.2 sin(2 pi 0.25 t) rad/s on every joint.
    Run r = cycleFor(d, 10.0, [](double) { return true; }, [](double t) { return 0.2 * std::sin(2 * M_PI * 0.25 * t); },
                     cmd, received);
    double worst = 0;
    for (std::size_t j = 0; j < mods.size(); ++j)
      worst = std::max(worst, std::fabs(d.readback().q[j] - emu.state(mods[j].address).position_rad));
    std::snprintf(b, sizeof b,
                  "10 s of velocity commands: %d cycles, %d ok, %d refused, %llu replies missed, %llu bad frames, "
                  "read-back within %.4f rad of the modules",
                  r.cycles, r.ok, r.refused, static_cast<unsigned long long>(d.counters().missed_replies),
                  static_cast<unsigned long long>(d.counters().bad_frames), worst);
    expect(r.halted == 0 && r.refused == 0 && r.ok >= 950 && worst < 0.01, b);

    // A stale stream: commands stop arriving at 0.2 rad/s... first reach a speed, then silence.
    cycleFor(d, 0.5, [](double) { return true; }, [](double t) { return std::min(0.2, 0.5 * t); }, cmd, received);
    const double silent_from = now();
    r = cycleFor(d, 0.8, [](double) { return false; }, [](double) { return 0.0; }, cmd, received);
    double vmax = 0;
    for (const auto& m : mods) vmax = std::max(vmax, std::fabs(emu.state(m.address).velocity_rad_s));
    std::snprintf(b, sizeof b, "stale stream: %d stale cycles after %.0f ms of silence, modules at rest (max %.5f rad/s)",
                  r.stale, (now() - silent_from) * 1e3, vmax);
    expect(r.stale > 40 && r.halted == 0 && vmax < 1e-6 && d.state() == LwaState::Ready, b);

    // An emulated module error: module 4 reports a tow error.
    bool injected = false;
    r = cycleFor(d, 1.0, [&](double t) {
      if (t > 0.3 && !injected) {
        emu.injectState(4, pc::state::kError | pc::state::kTowError);
        injected = true;
      }
      return true;
    }, [](double t) { return std::min(0.1, 0.5 * t); }, cmd, received);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    int halted = 0;
    for (const auto& m : mods) halted += (emu.state(m.address).state & pc::state::kHalted) != 0;
    expect(r.last == CycleResult::Halted && d.message() == "joint4 (module 4): error, halted, tow error" &&
               halted == static_cast<int>(mods.size()),
           "module error: halted, \"" + d.message() + "\", " + std::to_string(halted) + " modules halted");

    // Reset, then module 3 stops answering.
    std::string why;
    expect(d.reset(why), "reset after the error " + why);
    bool silenced = false;
    double silenced_at = 0;
    r = cycleFor(d, 1.0, [&](double t) {
      if (t > 0.3 && !silenced) {
        emu.setSilent(3, true);
        silenced = true;
        silenced_at = now();
      }
      return true;
    }, [](double) { return 0.0; }, cmd, received);
    std::snprintf(b, sizeof b, "silent module: halted %.0f ms after it fell silent, \"%s\"", (now() - silenced_at) * 1e3,
                  d.message().c_str());
    expect(r.last == CycleResult::Halted && d.message().rfind("joint3 (module 3): no reply for ", 0) == 0 &&
               now() - silenced_at < 0.1,
           b);
    stop = true;
    server.join();
  } catch (const std::exception& e) {
    expect(false, std::string("exception: ") + e.what());
  }

  // The wheel drives on the platform's bus.
  try {
    namespace co = phri::drivers::canopen;
    SocketCanPort driver_port(argv[2]), emulator_port(argv[2]);
    driver_port.setFilters({{co::kTpdo1, 0x780}, {co::kTpdo2, 0x780}, {co::kSdoTx, 0x780}, {co::kHeartbeat, 0x780},
                            {co::kEmcy, 0x780}});
    emulator_port.setFilters({{co::kNmt, 0x7FF}, {co::kSync, 0x7FF}, {co::kRpdo1, 0x780}, {co::kSdoRx, 0x780}});
    co::Ds402Emulator emu({1, 2});
    std::atomic<bool> stop{false};
    std::thread server([&] { co::serve(emu, emulator_port, now, stop); });
    WheelDriver d(driver_port, WheelDriverConfig{}, now);
    d.start();
    expect(emu.drive(1).state == co::DriveState::OperationEnabled && emu.drive(2).state == co::DriveState::OperationEnabled,
           std::string("wheels: both drives in 'operation enabled' on ") + argv[2]);
    auto drive = [&](double seconds, bool fresh, double v) {
      TwistIn in{true, 0, 0, -1};
      WheelResult last = WheelResult::Ok;
      int ok = 0, n = 0;
      const double t0 = now();
      auto next = std::chrono::steady_clock::now();
      static double received = -1;
      while (now() - t0 < seconds) {
        const double t = now();
        if (fresh) received = t;
        in.v_mm_s = std::min(v, 1000.0 * (t - t0));
        in.received_s = received;
        last = d.cycle(in, t);
        ok += last == WheelResult::Ok;
        ++n;
        if (last == WheelResult::Halted) break;
        next += std::chrono::milliseconds(10);
        std::this_thread::sleep_until(next);
      }
      return std::make_pair(last, std::to_string(ok) + " of " + std::to_string(n) + " cycles ok");
    };
    auto [r1, c1] = drive(2.0, true, 200);
    char b[200];
    std::snprintf(b, sizeof b, "wheels: 2 s of cmd_vel at 200 mm/s: %s, odometry %.0f mm ahead, %.1f mm/s", c1.c_str(),
                  d.odometry().x_mm, d.odometry().v_mm_s);
    expect(r1 == WheelResult::Ok && std::fabs(d.odometry().v_mm_s - 200) < 2 && d.odometry().x_mm > 300, b);
    auto [r2, c2] = drive(0.6, false, 200);
    expect(r2 == WheelResult::Stale && emu.drive(1).velocity == 0 && emu.drive(2).velocity == 0,
           "wheels: stale cmd_vel: at rest (" + c2 + ")");
    drive(0.5, true, 150);
    emu.injectFault(2, 0x2310);
    auto [r3, c3] = drive(0.5, true, 150);
    expect(r3 == WheelResult::Halted && d.message() == "right wheel (node 2): emergency 0x2310 (error register 0x01)",
           "wheels: drive fault: \"" + d.message() + "\"");
    stop = true;
    server.join();
  } catch (const std::exception& e) {
    expect(false, std::string("exception: ") + e.what());
  }

  // The wrist F/T sensor on the arm's bus.
  try {
    SocketCanPort driver_port(argv[1]), emulator_port(argv[1]);
    driver_port.setFilters({{0x200, 0x7F0}});
    emulator_port.setFilters({{0x200, 0x7F0}});
    ati::Calibration cal;
    for (std::size_t i = 0; i < 6; ++i)
      for (std::size_t k = 0; k < 6; ++k) cal.matrix[i][k] = i == k ? 10.0 : 0.3;
    cal.counts_per_force = cal.counts_per_torque = 1000;
    const std::array<double, 6> truth{12, -4, 30, 0.8, -0.3, 0.05};
    FtEmulator emu(0x20, cal, [&](double) { return truth; });
    std::atomic<bool> stop{false};
    std::thread server([&] { serve(emu, emulator_port, now, stop); });
    FtDriver d(driver_port, FtDriverConfig{}, now);
    d.start();
    int ok = 0, no_answer = 0, stale = 0;
    double worst = 0;
    for (int k = 0; k < 100; ++k) {
      WrenchOut w;
      const FtResult r = d.read(w, now());
      if (r == FtResult::Ok) {
        ++ok;
        for (std::size_t i = 0; i < 6; ++i) worst = std::max(worst, std::fabs(w.wrench[i] - truth[i]));
      }
      no_answer += r == FtResult::NoAnswer;
      stale += r == FtResult::Stale;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    char b[200];
    std::snprintf(b, sizeof b,
                  "F/T: %d of 100 readings at 100 Hz (%d answers later than the 4 ms window, %d stale), within %.4f N (N m) "
                  "of the applied wrench",
                  ok, no_answer, stale, worst);
    // Under TCG a reply misses the window now and then (counted), and rarely for a whole deadline
    // (stale: counted); the wrench is never wrong.
    expect(ok >= 80 && stale <= 5 && worst < 0.02, b);
    emu.setStatus(0x8040);
    WrenchOut w;
    const FtResult r = d.read(w, now());
    expect(r == FtResult::SensorError && d.message() == "sensor status 0x8040: bad active calibration",
           "F/T: the sensor's error reported: \"" + d.message() + "\"");
    stop = true;
    server.join();
  } catch (const std::exception& e) {
    expect(false, std::string("exception: ") + e.what());
  }
  std::printf("VCAN-CHECK %s after %.1f s\n", failures ? "FAIL" : "PASS", now() - t_boot);
  return failures ? 1 : 0;
}
