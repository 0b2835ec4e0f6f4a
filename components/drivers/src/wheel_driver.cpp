#include "phri/drivers/wheel_driver.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <thread>

namespace phri::drivers {

namespace co = canopen;

const char* toString(WheelResult r) {
  switch (r) {
    case WheelResult::Ok: return "ok";
    case WheelResult::NoCommand: return "no command";
    case WheelResult::Stale: return "stale command stream";
    case WheelResult::Refused: return "command refused";
    case WheelResult::Halted: return "halted";
  }
  return "?";
}

WheelDriver::WheelDriver(CanPort& port, WheelDriverConfig cfg, std::function<double()> clock)
    : port_(port), cfg_(cfg), clock_(std::move(clock)) {
  for (int n : cfg_.nodes)
    if (n < 1 || n > 127) throw std::invalid_argument("wheel driver: expected CANopen node ids 1..127, got " + std::to_string(n));
  if (cfg_.nodes[0] == cfg_.nodes[1]) throw std::invalid_argument("wheel driver: the two wheels share node " + std::to_string(cfg_.nodes[0]));
  if (!(cfg_.wheel_radius_mm > 0) || !(cfg_.track_mm > 0) || !(cfg_.counts_per_rad > 0))
    throw std::invalid_argument("wheel driver: expected a positive wheel radius, track and counts per rad");
}

std::string WheelDriver::wheelName(int w) const {
  return std::string(w == 0 ? "left" : "right") + " wheel (node " + std::to_string(cfg_.nodes[static_cast<std::size_t>(w)]) + ")";
}

bool WheelDriver::sdo(int wheel, const CanFrame& req, co::SdoReply& rep, std::string& why) {
  if (port_.send(req) != CanResult::Ok) {
    why = "sending failed on " + port_.name();
    return false;
  }
  const int node = cfg_.nodes[static_cast<std::size_t>(wheel)];
  const std::uint16_t index = static_cast<std::uint16_t>(req.data[1] | (req.data[2] << 8));
  const double until = clock_() + 0.1;
  for (double left = 0.1; left > 0; left = until - clock_()) {
    CanFrame in;
    CanErrorFrame e;
    const CanResult r = port_.receive(in, e, static_cast<int>(left * 1e6) + 1);
    if (r == CanResult::Timeout) break;
    if (r == CanResult::ErrorFrame && e.bus_off) {
      why = "CAN bus off on " + port_.name();
      return false;
    }
    if (r != CanResult::Ok) continue;
    co::SdoReply s;
    if (co::decodeSdoReply(in, s) != co::DecodeResult::Ok || s.node != node || s.index != index || s.sub != req.data[3]) continue;
    if (s.abort) {
      char b[64];
      std::snprintf(b, sizeof b, "SDO abort 0x%08X", s.value);
      why = b;
      return false;
    }
    rep = s;
    return true;
  }
  why = "no SDO answer within 100 ms on " + port_.name();
  return false;
}

void WheelDriver::sdoWrite(int wheel, std::uint16_t index, std::uint8_t sub, std::uint32_t value, int bytes, const char* what) {
  co::SdoReply r;
  std::string why;
  if (!sdo(wheel, co::sdoWrite(cfg_.nodes[static_cast<std::size_t>(wheel)], index, sub, value, bytes), r, why) || !r.write_ack) {
    char b[48];
    std::snprintf(b, sizeof b, " (0x%04X:%u)", index, sub);
    throw std::runtime_error("wheel driver: " + wheelName(wheel) + ": " + what + b + ": " + (why.empty() ? "not a write acknowledge" : why));
  }
}

void WheelDriver::configure() {
  port_.send(co::nmt(co::NmtCommand::ResetCommunication, 0));
  // Each node announces itself with a boot-up heartbeat.
  std::array<bool, 2> booted{};
  const double until = clock_() + 1.0;
  while (!(booted[0] && booted[1]) && clock_() < until) {
    CanFrame in;
    CanErrorFrame e;
    if (port_.receive(in, e, 10000) != CanResult::Ok) continue;
    int node = 0;
    co::NmtState st;
    if (co::decodeHeartbeat(in, node, st) == co::DecodeResult::Ok && st == co::NmtState::BootUp)
      for (int w = 0; w < 2; ++w)
        if (node == cfg_.nodes[static_cast<std::size_t>(w)]) booted[static_cast<std::size_t>(w)] = true;
  }
  for (int w = 0; w < 2; ++w)
    if (!booted[static_cast<std::size_t>(w)])
      throw std::runtime_error("wheel driver: " + wheelName(w) + ": no boot-up heartbeat within 1 s of a communication reset on " + port_.name());
  const auto acc = static_cast<std::uint32_t>(std::lround(cfg_.max_wheel_acceleration_rad_s2 * cfg_.counts_per_rad));
  for (int w = 0; w < 2; ++w) {
    const auto node = static_cast<std::uint32_t>(cfg_.nodes[static_cast<std::size_t>(w)]);
    sdoWrite(w, co::obj::kModesOfOperation, 0, static_cast<std::uint8_t>(co::kProfileVelocityMode), 1, "profile velocity mode");
    sdoWrite(w, co::obj::kProfileAcceleration, 0, acc, 4, "profile acceleration");
    sdoWrite(w, co::obj::kProfileDeceleration, 0, acc, 4, "profile deceleration");
    sdoWrite(w, co::obj::kQuickStopDeceleration, 0, acc, 4, "quick stop deceleration");
    sdoWrite(w, co::obj::kHeartbeatTime, 0, static_cast<std::uint32_t>(cfg_.heartbeat_ms), 2, "heartbeat time");
    // PDO mapping (CiA 301): disable, map, enable. RPDO1 controlword + target velocity; TPDO1
    // statusword + velocity actual, TPDO2 position actual, both on every SYNC.
    sdoWrite(w, co::obj::kRpdo1Comm, 1, 0x80000000u | (co::kRpdo1 + node), 4, "RPDO1 off");
    sdoWrite(w, co::obj::kRpdo1Map, 0, 0, 1, "RPDO1 mapping count");
    sdoWrite(w, co::obj::kRpdo1Map, 1, 0x60400010u, 4, "RPDO1 controlword");
    sdoWrite(w, co::obj::kRpdo1Map, 2, 0x60FF0020u, 4, "RPDO1 target velocity");
    sdoWrite(w, co::obj::kRpdo1Map, 0, 2, 1, "RPDO1 mapping count");
    sdoWrite(w, co::obj::kRpdo1Comm, 2, 1, 1, "RPDO1 synchronous (applied at the SYNC)");
    sdoWrite(w, co::obj::kRpdo1Comm, 5, static_cast<std::uint32_t>(cfg_.drive_rpdo_deadline_ms), 2, "RPDO1 deadline");
    sdoWrite(w, co::obj::kRpdo1Comm, 1, co::kRpdo1 + node, 4, "RPDO1 on");
    sdoWrite(w, co::obj::kTpdo1Comm, 1, 0x80000000u | (co::kTpdo1 + node), 4, "TPDO1 off");
    sdoWrite(w, co::obj::kTpdo1Map, 0, 0, 1, "TPDO1 mapping count");
    sdoWrite(w, co::obj::kTpdo1Map, 1, 0x60410010u, 4, "TPDO1 statusword");
    sdoWrite(w, co::obj::kTpdo1Map, 2, 0x606C0020u, 4, "TPDO1 velocity actual");
    sdoWrite(w, co::obj::kTpdo1Map, 0, 2, 1, "TPDO1 mapping count");
    sdoWrite(w, co::obj::kTpdo1Comm, 2, 1, 1, "TPDO1 on every SYNC");
    sdoWrite(w, co::obj::kTpdo1Comm, 1, co::kTpdo1 + node, 4, "TPDO1 on");
    sdoWrite(w, co::obj::kTpdo2Comm, 1, 0x80000000u | (co::kTpdo2 + node), 4, "TPDO2 off");
    sdoWrite(w, co::obj::kTpdo2Map, 0, 0, 1, "TPDO2 mapping count");
    sdoWrite(w, co::obj::kTpdo2Map, 1, 0x60640020u, 4, "TPDO2 position actual");
    sdoWrite(w, co::obj::kTpdo2Map, 0, 1, 1, "TPDO2 mapping count");
    sdoWrite(w, co::obj::kTpdo2Comm, 2, 1, 1, "TPDO2 on every SYNC");
    sdoWrite(w, co::obj::kTpdo2Comm, 1, co::kTpdo2 + node, 4, "TPDO2 on");
  }
}

void WheelDriver::enable() {
  port_.send(co::nmt(co::NmtCommand::Start, 0));
  // The CiA 402 state machine: (fault reset,) shutdown, switch on, enable operation.
  const std::array<std::uint16_t, 4> steps{co::cw::kFaultReset, co::cw::kShutdown, co::cw::kSwitchOn, co::cw::kEnableOperation};
  const std::array<co::DriveState, 4> expect{co::DriveState::SwitchOnDisabled, co::DriveState::ReadyToSwitchOn,
                                             co::DriveState::SwitchedOn, co::DriveState::OperationEnabled};
  for (std::size_t k = 0; k < steps.size(); ++k) {
    // A drive changes state within its own cycle; each SYNC's TPDO1 says whether it has. The
    // controlword is sent every 5 ms until both say so, for at most 200 ms (a protocol wait,
    // not a retry of something that failed).
    bool reached = false;
    const double give_up = clock_() + 0.2;
    while (!reached && clock_() < give_up) {
      exchange(steps[k], {0, 0}, clock_());
      reached = co::driveState(status_[0]) == expect[k] && co::driveState(status_[1]) == expect[k];
      if (!reached) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    if (!reached) {
      const int w = co::driveState(status_[0]) == expect[k] ? 1 : 0;
      throw std::runtime_error("wheel driver: " + wheelName(w) + ": expected '" + co::toString(expect[k]) + "', got '" +
                               co::toString(co::driveState(status_[static_cast<std::size_t>(w)])) + "'");
    }
  }
  halted_ = false;
  message_.clear();
  last_cycle_s_ = -1;
  for (auto& t : last_seen_s_) t = clock_();
}

void WheelDriver::take(const CanFrame& in, double now_s, std::array<bool, 2>& got1, std::array<bool, 2>& got2) {
  co::Emergency em;
  if (co::decodeEmergency(in, em) == co::DecodeResult::Ok) {
    for (int w = 0; w < 2; ++w)
      if (em.node == cfg_.nodes[static_cast<std::size_t>(w)] && em.error_code != 0) {
        char b[64];
        std::snprintf(b, sizeof b, ": emergency 0x%04X (error register 0x%02X)", em.error_code, em.error_register);
        halt(wheelName(w) + b, w);
      }
    return;
  }
  co::Tpdo t;
  if (co::decodeTpdo(in, t) != co::DecodeResult::Ok) return;
  for (int w = 0; w < 2; ++w) {
    const auto uw = static_cast<std::size_t>(w);
    if (t.node != cfg_.nodes[uw]) continue;
    last_seen_s_[uw] = now_s;
    if (t.which == 1) {
      got1[uw] = true;
      status_[uw] = t.statusword;
      odom_.wheel_rad_s[uw] = t.velocity / cfg_.counts_per_rad;
    } else {
      got2[uw] = true;
      position_[uw] = t.position;
    }
  }
}

bool WheelDriver::exchange(std::uint16_t controlword, const std::array<std::int32_t, 2>& target, double now_s) {
  // Frames still queued from before (a TPDO that came after the last cycle gave up on it, an EMCY
  // between cycles): taken first, so that this cycle's answers are this SYNC's, never one behind.
  std::array<bool, 2> got1{}, got2{};
  for (int k = 0; k < 64; ++k) {
    CanFrame in;
    CanErrorFrame e;
    const CanResult r = port_.receive(in, e, 0);
    if (r == CanResult::ErrorFrame && e.bus_off) {
      halt("CAN bus off on " + port_.name() + ": the drives' RPDO deadline stops them", -1);
      return false;
    }
    if (r == CanResult::Ok) take(in, now_s, got1, got2);
    else if (r != CanResult::ErrorFrame) break;
  }
  got1 = {}, got2 = {};
  for (int w = 0; w < 2; ++w)
    if (port_.send(co::rpdo1(cfg_.nodes[static_cast<std::size_t>(w)], controlword, target[static_cast<std::size_t>(w)])) == CanResult::BusOff) {
      halt("CAN bus off on " + port_.name() + " (sending): the drives' RPDO deadline stops them", -1);
      return false;
    }
  sync_s_ = clock_();  // the drives sample their positions at the SYNC
  port_.send(co::sync());
  const double until = clock_() + cfg_.reply_timeout_s;
  while (!(got1[0] && got1[1] && got2[0] && got2[1])) {
    const double left = until - clock_();
    if (left <= 0) break;
    CanFrame in;
    CanErrorFrame e;
    const CanResult r = port_.receive(in, e, static_cast<int>(left * 1e6) + 1);
    if (r == CanResult::Timeout) break;
    if (r == CanResult::ErrorFrame) {
      if (e.bus_off) {
        halt("CAN bus off on " + port_.name() + ": the drives' RPDO deadline stops them", -1);
        return false;
      }
      continue;
    }
    if (r == CanResult::Ok) take(in, now_s, got1, got2);
  }
  return got1[0] && got1[1] && got2[0] && got2[1];
}

void WheelDriver::halt(const std::string& why, int wheel) {
  for (int w = 0; w < 2; ++w) port_.send(co::rpdo1(cfg_.nodes[static_cast<std::size_t>(w)], co::cw::kQuickStop, 0));
  port_.send(co::sync());
  out_rad_s_ = {0, 0};
  if (!halted_) {
    message_ = why;
    halted_wheel_ = wheel;
  }
  halted_ = true;
}

WheelResult WheelDriver::cycle(const TwistIn& cmd, double now_s) {
  if (halted_) {
    exchange(co::cw::kQuickStop, {0, 0}, now_s);
    return WheelResult::Halted;
  }
  const double dt = last_cycle_s_ < 0 ? 0.01 : std::max(now_s - last_cycle_s_, 0.01);
  last_cycle_s_ = now_s;
  WheelResult result = WheelResult::Ok;
  std::array<double, 2> want{0, 0};
  if (!cmd.present || cmd.received_s < 0) {
    result = WheelResult::NoCommand;
  } else if (now_s - cmd.received_s > cfg_.command_deadline_s) {
    result = WheelResult::Stale;
  } else if (!std::isfinite(cmd.v_mm_s) || !std::isfinite(cmd.w_rad_s)) {
    message_ = "cmd_vel: not finite";
    result = WheelResult::Refused;
  } else {
    const double half = 0.5 * cfg_.track_mm * cmd.w_rad_s;
    const double span = std::isfinite(cmd.written_s) && std::isfinite(last_written_s_) ? cmd.written_s - last_written_s_ : 0.0;
    const double judge_dt = std::max(dt, std::min(span, cfg_.command_deadline_s));
    want = {(cmd.v_mm_s - half) / cfg_.wheel_radius_mm, (cmd.v_mm_s + half) / cfg_.wheel_radius_mm};
    for (int w = 0; w < 2 && result == WheelResult::Ok; ++w) {
      const auto uw = static_cast<std::size_t>(w);
      const double slack = 1 + cfg_.tolerance;
      char b[128];
      if (std::fabs(want[uw]) > cfg_.max_wheel_speed_rad_s * slack) {
        std::snprintf(b, sizeof b, ": %.3f rad/s beyond its limit %.3f rad/s", want[uw], cfg_.max_wheel_speed_rad_s);
        message_ = wheelName(w) + b;
        result = WheelResult::Refused;
      } else {
        const double step = std::min(std::fabs(want[uw] - out_rad_s_[uw]), std::fabs(want[uw] - odom_.wheel_rad_s[uw]));
        if (step > cfg_.max_wheel_acceleration_rad_s2 * judge_dt * slack + 1e-9) {
          std::snprintf(b, sizeof b, ": %.2f rad/s^2 beyond its limit %.2f rad/s^2", step / judge_dt, cfg_.max_wheel_acceleration_rad_s2);
          message_ = wheelName(w) + b;
          result = WheelResult::Refused;
        }
      }
    }
    if (result != WheelResult::Ok) want = {0, 0};
    else last_written_s_ = cmd.written_s;
  }
  // Zero lets the drives decelerate at their profile deceleration (the wheels' limit): a controlled stop.
  out_rad_s_ = want;
  const std::array<std::int32_t, 2> target{static_cast<std::int32_t>(std::lround(want[0] * cfg_.counts_per_rad)),
                                           static_cast<std::int32_t>(std::lround(want[1] * cfg_.counts_per_rad))};
  const bool fresh = exchange(co::cw::kEnableOperation, target, now_s);
  if (halted_) return WheelResult::Halted;
  for (int w = 0; w < 2; ++w) {
    const auto uw = static_cast<std::size_t>(w);
    const co::DriveState s = co::driveState(status_[uw]);
    if (s == co::DriveState::Fault || s == co::DriveState::FaultReactionActive) {
      halt(wheelName(w) + ": drive in fault", w);
      return WheelResult::Halted;
    }
    if (now_s - last_seen_s_[uw] > cfg_.drive_silent_s) {
      char b[64];
      std::snprintf(b, sizeof b, ": no PDO for %.0f ms", (now_s - last_seen_s_[uw]) * 1e3);
      halt(wheelName(w) + b, w);
      return WheelResult::Halted;
    }
  }
  // Odometry from the wheels' positions (midpoint rule), when both answered this SYNC: a cycle
  // without them adds nothing, the next one the whole way since, stamped at its own SYNC.
  odom_.fresh = fresh;
  if (!fresh) return result;
  odom_.measured_s = sync_s_;
  if (have_position_[0] && have_position_[1]) {
    const double dl = (position_[0] - last_position_[0]) / cfg_.counts_per_rad * cfg_.wheel_radius_mm;
    const double dr = (position_[1] - last_position_[1]) / cfg_.counts_per_rad * cfg_.wheel_radius_mm;
    const double ds = 0.5 * (dl + dr), dth = (dr - dl) / cfg_.track_mm;
    odom_.x_mm += ds * std::cos(odom_.theta_rad + 0.5 * dth);
    odom_.y_mm += ds * std::sin(odom_.theta_rad + 0.5 * dth);
    odom_.theta_rad += dth;
  }
  last_position_ = position_;
  have_position_ = {true, true};
  odom_.v_mm_s = 0.5 * (odom_.wheel_rad_s[0] + odom_.wheel_rad_s[1]) * cfg_.wheel_radius_mm;
  odom_.w_rad_s = (odom_.wheel_rad_s[1] - odom_.wheel_rad_s[0]) * cfg_.wheel_radius_mm / cfg_.track_mm;
  return result;
}

void WheelDriver::stop() {
  halt("stopped", -1);
  for (int w = 0; w < 2; ++w) port_.send(co::rpdo1(cfg_.nodes[static_cast<std::size_t>(w)], co::cw::kDisableVoltage, 0));
  port_.send(co::sync());
}

}  // namespace phri::drivers
