#include "phri/drivers/lwa_driver.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <thread>

namespace phri::drivers {

namespace pc = powercube;

const char* toString(LwaState s) {
  switch (s) {
    case LwaState::Off: return "off";
    case LwaState::Ready: return "ready";
    case LwaState::Running: return "running";
    case LwaState::Braking: return "braking";
    case LwaState::Halted: return "halted";
  }
  return "?";
}

const char* toString(CycleResult r) {
  switch (r) {
    case CycleResult::Ok: return "ok";
    case CycleResult::NoCommand: return "no command";
    case CycleResult::Stale: return "stale command stream";
    case CycleResult::Refused: return "command refused";
    case CycleResult::Halted: return "halted";
  }
  return "?";
}

namespace {
std::string fmt(const char* f, double a, double b = 0, double c = 0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, f, a, b, c);
  return buf;
}
}  // namespace

LwaDriver::LwaDriver(CanPort& port, LwaDriverConfig config, std::function<double()> clock)
    : port_(port), cfg_(std::move(config)), clock_(std::move(clock)) {
  const std::size_t n = cfg_.addresses.size();
  if (n == 0 || n > 12)
    throw std::invalid_argument("LWA driver: expected 1..12 module addresses, got " +
                                std::to_string(n));
  if (cfg_.limits.size() != n)
    throw std::invalid_argument("LWA driver: expected " + std::to_string(n) + " joint limits (one per module), got " +
                                std::to_string(cfg_.limits.size()));
  if (cfg_.joint_names.size() != n)
    throw std::invalid_argument("LWA driver: expected " + std::to_string(n) + " joint names, got " +
                                std::to_string(cfg_.joint_names.size()));
  for (std::size_t j = 0; j < n; ++j) {
    const int a = cfg_.addresses[j];
    if (a < 1 || a > pc::kMaxAddress)
      throw std::invalid_argument("LWA driver: " + cfg_.joint_names[j] + ": expected a module address 1..31, got " +
                                  std::to_string(a));
    for (std::size_t k = 0; k < j; ++k)
      if (cfg_.addresses[k] == a)
        throw std::invalid_argument("LWA driver: " + cfg_.joint_names[j] + ": module address " + std::to_string(a) +
                                    " already used by " + cfg_.joint_names[k]);
  }
  if (!(cfg_.command_period_s > 0) || !(cfg_.command_deadline_s > 0) || !(cfg_.reply_timeout_s > 0) ||
      !(cfg_.module_silent_s > 0) || !(cfg_.setup_reply_timeout_s > 0))
    throw std::invalid_argument("LWA driver: expected positive periods, deadlines and timeouts");
  if (cfg_.max_skipped_commands < 0)
    throw std::invalid_argument("LWA driver: max_skipped_commands: expected >= 0, got " + std::to_string(cfg_.max_skipped_commands));
  out_.assign(n, 0.0);
  rb_.q = rb_.qdot = rb_.commanded = out_;
  rb_.state_word.assign(n, 0);
  last_reply_s_.assign(n, -1);
  config_.assign(n, 0);
  got_ack_.assign(n, 0);
  got_vel_.assign(n, 0);
}

std::string LwaDriver::jointName(int j) const {
  return cfg_.joint_names[static_cast<std::size_t>(j)] + " (module " + std::to_string(cfg_.addresses[static_cast<std::size_t>(j)]) + ")";
}

bool LwaDriver::request(const CanFrame& f, int joint, pc::Reply& reply, double timeout_s, std::string& why) {
  const int address = cfg_.addresses[static_cast<std::size_t>(joint)];
  const CanResult s = port_.send(f);
  if (s != CanResult::Ok) {
    why = std::string("sending failed on ") + port_.name() + ": " + toString(s);
    return false;
  }
  const double until = clock_() + timeout_s;
  for (;;) {
    const double left = until - clock_();
    if (left <= 0) break;
    CanFrame in;
    CanErrorFrame e;
    const CanResult r = port_.receive(in, e, static_cast<int>(left * 1e6) + 1);
    if (r == CanResult::Timeout) break;
    if (r == CanResult::ErrorFrame) {
      ++counters_.error_frames;
      if (e.bus_off) {
        why = "CAN bus off on " + port_.name();
        return false;
      }
      continue;
    }
    if (r != CanResult::Ok) {
      why = std::string("CAN port ") + port_.name() + ": " + toString(r);
      return false;
    }
    pc::Reply rep;
    if (pc::decodeReply(in, rep) != pc::DecodeResult::Ok) {
      ++counters_.bad_frames;
      continue;
    }
    if (rep.address != address || rep.command != static_cast<pc::Command>(f.data[0])) continue;
    if ((rep.command == pc::Command::GetExtended || rep.command == pc::Command::SetExtended) &&
        static_cast<std::uint8_t>(rep.param) != f.data[1])
      continue;
    reply = rep;
    last_reply_s_[static_cast<std::size_t>(joint)] = clock_();
    return true;
  }
  why = "no reply within " + fmt("%.0f ms", timeout_s * 1e3) + " on " + port_.name();
  return false;
}

void LwaDriver::start() {
  const double t = std::max(cfg_.setup_reply_timeout_s, cfg_.reply_timeout_s);
  for (int j = 0; j < nq(); ++j) {
    const int a = cfg_.addresses[static_cast<std::size_t>(j)];
    const auto& lim = cfg_.limits[static_cast<std::size_t>(j)];
    pc::Reply r;
    std::string why;
    auto need = [&](const CanFrame& f, const char* what) {
      if (!request(f, j, r, t, why)) throw std::runtime_error("LWA driver: " + jointName(j) + ": " + what + ": " + why);
    };
    if (j == 0) {
      // The modules may still be booting when the bus is up (an emulator process starting beside
      // the driver, an arm just powered on): the first one gets startup_timeout_s to answer.
      const double until = clock_() + cfg_.startup_timeout_s;
      while (!request(pc::getParam(a, pc::Param::DefAddress), j, r, t, why))
        if (clock_() > until) throw std::runtime_error("LWA driver: " + jointName(j) + ": DefAddress request: " + why);
    } else {
      need(pc::getParam(a, pc::Param::DefAddress), "DefAddress request");
    }
    if (static_cast<int>(r.value_u) != a)
      throw std::runtime_error("LWA driver: " + jointName(j) + ": expected address " + std::to_string(a) + ", got " +
                               std::to_string(r.value_u));
    need(pc::getParam(a, pc::Param::CubeState), "CubeState request");
    if (r.value_u & pc::state::kStopping) {
      need(pc::reset(a), "reset");
      need(pc::getParam(a, pc::Param::CubeState), "CubeState request after a reset");
      if (r.value_u & pc::state::kStopping)
        throw std::runtime_error("LWA driver: " + jointName(j) + ": in error after a reset: " + pc::describeState(r.value_u));
    }
    rb_.state_word[static_cast<std::size_t>(j)] = r.value_u;
    // The module enforces the robot file's limits too (its own soft limits stop it with an error).
    need(pc::setParamFloat(a, pc::Param::MinPos, static_cast<float>(lim.min_rad)), "MinPos");
    need(pc::setParamFloat(a, pc::Param::MaxPos, static_cast<float>(lim.max_rad)), "MaxPos");
    need(pc::setParamFloat(a, pc::Param::MaxVel, static_cast<float>(lim.max_velocity_rad_s)), "MaxVel");
    need(pc::setParamFloat(a, pc::Param::MaxAcc, static_cast<float>(lim.max_acceleration_rad_s2)), "MaxAcc");
    if (cfg_.enable_module_watchdog) {
      need(pc::getParam(a, pc::Param::Config), "Config request");
      config_[static_cast<std::size_t>(j)] = r.value_u;
    }
    need(pc::getParam(a, pc::Param::ActPos), "ActPos request");
    rb_.q[static_cast<std::size_t>(j)] = r.value_f;
  }
  state_ = LwaState::Ready;
  message_.clear();
  halted_joint_ = -1;
}

void LwaDriver::home() {
  if (state_ == LwaState::Off) throw std::runtime_error("LWA driver: home() before start()");
  for (int j = 0; j < nq(); ++j) {
    const int a = cfg_.addresses[static_cast<std::size_t>(j)];
    pc::Reply r;
    std::string why;
    if (!request(pc::getParam(a, pc::Param::CubeState), j, r, cfg_.setup_reply_timeout_s, why))
      throw std::runtime_error("LWA driver: homing " + jointName(j) + ": " + why);
    if (r.value_u & pc::state::kHomeOk) continue;
    if (!request(pc::home(a), j, r, cfg_.setup_reply_timeout_s, why)) throw std::runtime_error("LWA driver: homing " + jointName(j) + ": " + why);
    const double until = clock_() + cfg_.homing_timeout_s;
    for (;;) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
      port_.send(pc::watchdogRefreshAll());
      if (!request(pc::getParam(a, pc::Param::CubeState), j, r, cfg_.setup_reply_timeout_s, why))
        throw std::runtime_error("LWA driver: homing " + jointName(j) + ": " + why);
      if (r.value_u & pc::state::kStopping)
        throw std::runtime_error("LWA driver: homing " + jointName(j) + ": " + pc::describeState(r.value_u));
      if (r.value_u & pc::state::kHomeOk) break;
      if (clock_() > until)
        throw std::runtime_error("LWA driver: homing " + jointName(j) + ": not homed after " +
                                 fmt("%.1f s", cfg_.homing_timeout_s));
    }
    rb_.state_word[static_cast<std::size_t>(j)] = r.value_u;
  }
}

void LwaDriver::haltAll(const std::string& why, int joint) {
  port_.send(pc::haltAll());
  std::fill(out_.begin(), out_.end(), 0.0);
  if (state_ != LwaState::Halted) {
    message_ = why;
    halted_joint_ = joint;
  }
  state_ = LwaState::Halted;
}

// Two loops at one rate alias: a late command and its successor can arrive within one cycle, and
// the cycle then passes a step the controller took over two periods. The step is judged over the
// periods the controller's sequence numbers say it spans (a few at most: beyond them the stream
// is stale anyway), and only right after a command passed on (after braking, over the cycle), or
// from rest at the start of a stream (its first commands can arrive within one cycle too).
double LwaDriver::judgedOver(const JointCommandIn& cmd, double cycle_dt) const {
  std::uint64_t since = applied_sequence_;
  if (since == 0 && maxAbsOut() == 0 && cmd.stream_start_sequence > 0 && cmd.sequence >= cmd.stream_start_sequence)
    since = cmd.stream_start_sequence - 1;  // the step from rest began with the stream's first command
  if (since == 0 || cmd.sequence <= since) return cycle_dt;
  const auto periods = std::min<std::uint64_t>(cmd.sequence - since, static_cast<std::uint64_t>(cfg_.max_skipped_commands) + 1);
  return std::max(cycle_dt, static_cast<double>(periods) * cfg_.command_period_s);
}

bool LwaDriver::checkCommand(const JointCommandIn& cmd, double dt) {
  if (cmd.size != nq()) {
    message_ = "command: expected " + std::to_string(nq()) + " velocities, got " + std::to_string(cmd.size);
    return false;
  }
  for (int j = 0; j < nq(); ++j) {
    const double v = cmd.velocity_rad_s[j];
    const auto& lim = cfg_.limits[static_cast<std::size_t>(j)];
    const double slack = 1 + cfg_.tolerance;
    if (!std::isfinite(v)) {
      message_ = cfg_.joint_names[static_cast<std::size_t>(j)] + ": velocity not finite";
      return false;
    }
    if (std::fabs(v) > lim.max_velocity_rad_s * slack) {
      message_ = cfg_.joint_names[static_cast<std::size_t>(j)] +
                 fmt(": velocity %.4f rad/s beyond its limit %.4f rad/s", v, lim.max_velocity_rad_s);
      return false;
    }
    // The step is judged from what the modules were told and from what they do (after braking,
    // the controller continues from the measured velocities); the nearer one counts.
    const double step = std::min(std::fabs(v - out_[static_cast<std::size_t>(j)]), std::fabs(v - rb_.qdot[static_cast<std::size_t>(j)]));
    if (step > lim.max_acceleration_rad_s2 * dt * slack + 1e-9) {
      message_ = cfg_.joint_names[static_cast<std::size_t>(j)] +
                 fmt(": acceleration %.3f rad/s^2 beyond its limit %.3f rad/s^2", step / dt, lim.max_acceleration_rad_s2);
      return false;
    }
    const double next = rb_.q[static_cast<std::size_t>(j)] + v * cfg_.command_period_s;
    if ((v > 0 && next > lim.max_rad + cfg_.tolerance * std::fabs(lim.max_rad)) ||
        (v < 0 && next < lim.min_rad - cfg_.tolerance * std::fabs(lim.min_rad))) {
      message_ = cfg_.joint_names[static_cast<std::size_t>(j)] +
                 fmt(": would pass its position limit %.2f deg (at %.2f deg, %.4f rad/s)",
                     (v > 0 ? lim.max_rad : lim.min_rad) * 180 / M_PI, rb_.q[static_cast<std::size_t>(j)] * 180 / M_PI, v);
      return false;
    }
  }
  return true;
}

double LwaDriver::maxAbsOut() const {
  double m = 0;
  for (double v : out_) m = std::max(m, std::fabs(v));
  return m;
}

void LwaDriver::brake(double dt) {
  for (int j = 0; j < nq(); ++j) {
    const double a = cfg_.limits[static_cast<std::size_t>(j)].max_acceleration_rad_s2 * dt;
    out_[static_cast<std::size_t>(j)] = std::clamp(0.0, out_[static_cast<std::size_t>(j)] - a, out_[static_cast<std::size_t>(j)] + a);
  }
}

void LwaDriver::exchange(double now_s) {
  const int n = nq();
  for (int j = 0; j < n; ++j) {
    const CanResult s = port_.send(pc::velocityAck(cfg_.addresses[static_cast<std::size_t>(j)], static_cast<float>(out_[static_cast<std::size_t>(j)])));
    if (s == CanResult::BusOff) return haltAll("CAN bus off on " + port_.name() + " (sending): the modules' watchdogs halt them", -1);
    if (s != CanResult::Ok) ++counters_.send_failures;
  }
  port_.send(pc::watchdogRefreshAll());
  for (int j = 0; j < n; ++j) port_.send(pc::getParam(cfg_.addresses[static_cast<std::size_t>(j)], pc::Param::ActVel));
  rb_.commanded = out_;

  std::fill(got_ack_.begin(), got_ack_.end(), 0);
  std::fill(got_vel_.begin(), got_vel_.end(), 0);
  auto& got_ack = got_ack_;
  auto& got_vel = got_vel_;
  int missing = 2 * n;
  const double until = clock_() + cfg_.reply_timeout_s;
  while (missing > 0) {
    const double left = until - clock_();
    if (left <= 0) break;
    CanFrame in;
    CanErrorFrame e;
    const CanResult r = port_.receive(in, e, static_cast<int>(left * 1e6) + 1);
    if (r == CanResult::Timeout) break;
    if (r == CanResult::ErrorFrame) {
      ++counters_.error_frames;
      if (e.bus_off) return haltAll("CAN bus off on " + port_.name() + ": the modules' watchdogs halt them", -1);
      continue;
    }
    if (r == CanResult::BusOff || r == CanResult::Closed)
      return haltAll(std::string("CAN port ") + port_.name() + ": " + toString(r), -1);
    if (r != CanResult::Ok) continue;
    pc::Reply rep;
    if (pc::decodeReply(in, rep) != pc::DecodeResult::Ok) {
      ++counters_.bad_frames;
      continue;
    }
    int j = -1;
    for (int k = 0; k < n; ++k)
      if (cfg_.addresses[static_cast<std::size_t>(k)] == rep.address) j = k;
    if (j < 0) continue;
    const auto uj = static_cast<std::size_t>(j);
    if (rep.kind == pc::Reply::Kind::MotionAck && !got_ack[uj]) {
      got_ack[uj] = 1;
      --missing;
      rb_.q[static_cast<std::size_t>(j)] = rep.position_rad;
      last_reply_s_[uj] = now_s;
      rb_.stamp_ns = std::max(rb_.stamp_ns, in.stamp_ns);
      if ((rep.short_state & pc::short_state::kNotOk) && state_ != LwaState::Halted) {
        pc::Reply st;
        std::string why;
        std::string what = "reports not ready";
        if (request(pc::getParam(rep.address, pc::Param::CubeState), j, st, 0.01, why)) {
          rb_.state_word[uj] = st.value_u;
          const std::string d = pc::describeState(st.value_u);
          what = d.empty() ? (st.value_u & pc::state::kHomeOk ? "reports not ready" : "not homed") : d;
        }
        haltAll(jointName(j) + ": " + what, j);
      }
    } else if (rep.kind == pc::Reply::Kind::Param && rep.param == pc::Param::ActVel && !got_vel[uj]) {
      got_vel[uj] = 1;
      --missing;
      rb_.qdot[static_cast<std::size_t>(j)] = rep.value_f;
      last_reply_s_[uj] = now_s;
    }
  }
  rb_.complete = missing == 0;
  if (missing > 0) counters_.missed_replies += static_cast<std::uint64_t>(missing);
  if (state_ == LwaState::Halted) return;
  for (int j = 0; j < n; ++j) {
    const double since = now_s - last_reply_s_[static_cast<std::size_t>(j)];
    if (last_reply_s_[static_cast<std::size_t>(j)] < 0 || since > cfg_.module_silent_s)
      return haltAll(jointName(j) + fmt(": no reply for %.0f ms", since * 1e3), j);
  }
}

void LwaDriver::armWatchdogs() {
  // Armed when the loop starts, not in set-up: a module's watchdog halts it after 50 ms without a
  // frame for it, and set-up, homing and the process's start leave modules unaddressed longer.
  for (int j = 0; j < nq(); ++j) {
    const int a = cfg_.addresses[static_cast<std::size_t>(j)];
    pc::Reply r;
    std::string why;
    // The modules armed so far hear a frame before each request: on a slow bus the seven requests
    // together may take longer than one watchdog.
    port_.send(pc::watchdogRefreshAll());
    if (!request(pc::setParamUInt32(a, pc::Param::Config, config_[static_cast<std::size_t>(j)] | pc::kConfigWatchdogEnable), j, r,
                 0.05, why)) {
      if (why.rfind("CAN bus off", 0) == 0) return haltAll(why + " while arming the modules' watchdogs", -1);
      return haltAll(jointName(j) + ": arming its watchdog: " + why, j);
    }
  }
  port_.send(pc::watchdogRefreshAll());
}

CycleResult LwaDriver::cycle(const JointCommandIn& cmd, double now_s) {
  if (state_ == LwaState::Off) throw std::logic_error("LWA driver: cycle() before start()");
  if (cfg_.enable_module_watchdog && !watchdogs_armed_) {
    watchdogs_armed_ = true;
    armWatchdogs();
  }
  ++counters_.cycles;
  if (state_ == LwaState::Halted) {
    port_.send(pc::watchdogRefreshAll());  // keeps reading nothing, the modules stay halted
    return CycleResult::Halted;
  }
  const double dt = last_cycle_s_ < 0 ? cfg_.command_period_s : std::max(now_s - last_cycle_s_, cfg_.command_period_s);
  last_cycle_s_ = now_s;
  CycleResult result = CycleResult::Ok;
  if (!cmd.velocity_rad_s || cmd.received_s < 0) {
    brake(dt);
    result = CycleResult::NoCommand;
  } else if (now_s - cmd.received_s > cfg_.command_deadline_s) {
    brake(dt);
    ++counters_.stale_cycles;
    result = CycleResult::Stale;
  } else if (!checkCommand(cmd, judgedOver(cmd, dt))) {
    brake(dt);
    ++counters_.refused_commands;
    result = CycleResult::Refused;
  } else {
    for (int j = 0; j < nq(); ++j) out_[static_cast<std::size_t>(j)] = cmd.velocity_rad_s[j];
  }
  applied_sequence_ = result == CycleResult::Ok ? cmd.sequence : 0;
  state_ = result == CycleResult::Ok ? LwaState::Running : (maxAbsOut() > 0 ? LwaState::Braking : LwaState::Ready);
  exchange(now_s);
  if (state_ == LwaState::Halted) return CycleResult::Halted;
  return result;
}

void LwaDriver::stop() {
  if (state_ == LwaState::Off) return;
  // Ramps down at the limits over real cycles, then halts (the brakes hold).
  for (int k = 0; k < 200 && state_ != LwaState::Halted && maxAbsOut() > 0; ++k) {
    const double t = clock_();
    cycle(JointCommandIn{}, t);
    std::this_thread::sleep_for(std::chrono::duration<double>(cfg_.command_period_s));
  }
  port_.send(pc::haltAll());
  if (state_ != LwaState::Halted) {
    state_ = LwaState::Halted;
    message_ = "stopped";
  }
}

bool LwaDriver::reset(std::string& why) {
  for (int j = 0; j < nq(); ++j) {
    const int a = cfg_.addresses[static_cast<std::size_t>(j)];
    pc::Reply r;
    if (!request(pc::reset(a), j, r, cfg_.setup_reply_timeout_s, why) || !request(pc::getParam(a, pc::Param::CubeState), j, r, cfg_.setup_reply_timeout_s, why)) {
      why = jointName(j) + ": " + why;
      return false;
    }
    if (r.value_u & pc::state::kStopping) {
      why = jointName(j) + ": still " + pc::describeState(r.value_u);
      return false;
    }
  }
  state_ = LwaState::Ready;
  message_.clear();
  halted_joint_ = -1;
  std::fill(out_.begin(), out_.end(), 0.0);
  last_cycle_s_ = -1;
  applied_sequence_ = 0;
  for (auto& t : last_reply_s_) t = clock_();
  return true;
}

}  // namespace phri::drivers
