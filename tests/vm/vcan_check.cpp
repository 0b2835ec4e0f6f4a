// Runs inside the test VM (tests/vm/run_vcan_test.sh): the LWA driver and the PowerCube emulator
// on a real kernel CAN interface (vcan0), each on its own SocketCAN socket. Homing, 10 s of
// velocity commands, a stale stream, an emulated module error, a module that stops answering.
// Prints one "VCAN-CHECK" line per step and "VCAN-CHECK PASS" or "VCAN-CHECK FAIL: why" last.
//   vcan_check IFACE "name:min,max,vel,acc;..."   (limits in rad, rad/s, rad/s^2, base first)
#include "phri/drivers/lwa_driver.hpp"
#include "phri/drivers/powercube_emulator.hpp"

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
  if (argc != 3) {
    std::fprintf(stderr, "usage: vcan_check IFACE \"name:min,max,vel,acc;...\"\n");
    return 2;
  }
  LwaDriverConfig cfg;
  std::vector<pc::EmulatedModule> mods;
  {
    std::stringstream ss(argv[2]);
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
  std::printf("VCAN-CHECK %s after %.1f s\n", failures ? "FAIL" : "PASS", now() - t_boot);
  return failures ? 1 : 0;
}
