#include "phri/drivers/powercube_emulator.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace phri::drivers::powercube {

PowerCubeEmulator::PowerCubeEmulator(std::vector<EmulatedModule> modules) : modules_(std::move(modules)) {
  for (const auto& m : modules_) {
    if (m.address < 1 || m.address > kMaxAddress)
      throw std::invalid_argument("emulated module address: expected 1.." + std::to_string(kMaxAddress) +
                                  ", got " + std::to_string(m.address));
    ModuleState s;
    s.position_rad = m.position_rad;
    s.state = state::kBrakeActive;
    st_.push_back(s);
  }
}

int PowerCubeEmulator::indexOf(int address) const {
  for (std::size_t i = 0; i < modules_.size(); ++i)
    if (modules_[i].address == address) return static_cast<int>(i);
  return -1;
}

const PowerCubeEmulator::ModuleState& PowerCubeEmulator::state(int address) const {
  const int i = indexOf(address);
  if (i < 0) throw std::out_of_range("no emulated module at address " + std::to_string(address));
  return st_[static_cast<std::size_t>(i)];
}

void PowerCubeEmulator::injectState(int address, std::uint32_t bits) {
  const int i = indexOf(address);
  if (i >= 0) halt(i, bits);
}

void PowerCubeEmulator::setSilent(int address, bool silent) {
  const int i = indexOf(address);
  if (i >= 0) st_[static_cast<std::size_t>(i)].silent = silent;
}

void PowerCubeEmulator::halt(int i, std::uint32_t why) {
  auto& s = st_[static_cast<std::size_t>(i)];
  s.state |= state::kHalted | why;
  s.target_rad_s = 0;  // the module brakes at its acceleration limit, then its brake holds
}

void PowerCubeEmulator::advance(double now_s) {
  const double dt = now_s - now_s_;
  if (dt <= 0) return;
  // A real module watches the bus all the time; the emulator only while it runs. After a gap of
  // its own (its process held up: frames then arrive in a burst) it cannot tell a silent bus from
  // its own lateness, so the watchdog judges only silence it watched.
  const bool watched = dt <= kWatchedGapS;
  for (std::size_t i = 0; i < modules_.size(); ++i) {
    const auto& m = modules_[i];
    auto& s = st_[i];
    if (watched && (m.config & kConfigWatchdogEnable) && s.last_rx_s >= 0 && now_s - s.last_rx_s > kWatchdogS &&
        !(s.state & state::kHalted))
      halt(static_cast<int>(i), state::kCommError | state::kError);
    if (s.homing_until_s >= 0 && now_s >= s.homing_until_s) {
      s.homing_until_s = -1;
      s.state |= state::kHomeOk;
    }
    // Velocity ramps to the target at the acceleration limit (the module's profile).
    const double dv = std::clamp(s.target_rad_s - s.velocity_rad_s, -m.max_acc_rad_s2 * dt, m.max_acc_rad_s2 * dt);
    const double v0 = s.velocity_rad_s;
    s.velocity_rad_s += dv;
    s.position_rad += 0.5 * (v0 + s.velocity_rad_s) * dt;
    if ((s.state & state::kHomeOk) && (s.position_rad < m.min_pos_rad || s.position_rad > m.max_pos_rad) &&
        !(s.state & state::kBeyondSoft))
      halt(static_cast<int>(i), state::kBeyondSoft | state::kError);
    if (s.velocity_rad_s != 0) s.state = (s.state | state::kMotion) & ~state::kBrakeActive;
    else s.state = (s.state & ~state::kMotion) | (s.target_rad_s == 0 ? state::kBrakeActive : 0u);
  }
  now_s_ = now_s;
}

void PowerCubeEmulator::handle(const CanFrame& f, double now_s, std::vector<CanFrame>& out) {
  advance(now_s);
  ++stats_.frames_in;
  Request r;
  if (decodeRequest(f, r) != DecodeResult::Ok) {
    ++stats_.refused;  // a real module ignores what it cannot parse
    return;
  }
  const std::size_t before = out.size();
  for (std::size_t i = 0; i < modules_.size(); ++i) {
    const auto& m = modules_[i];
    auto& s = st_[i];
    if (!r.to_all && r.address != m.address) continue;
    if (s.silent) continue;
    s.last_rx_s = now_s;
    const int a = m.address;
    switch (r.command) {
      case Command::Reset:
        s.state &= ~(state::kError | state::kHalted | state::kCommError | state::kTowError | state::kBeyondSoft);
        if (!r.to_all) out.push_back(ackReply(a, Command::Reset));
        break;
      case Command::Home:
        s.state &= ~state::kHomeOk;
        s.homing_until_s = now_s + m.homing_time_s;
        if (!r.to_all) out.push_back(ackReply(a, Command::Home));
        break;
      case Command::Halt:
        halt(static_cast<int>(i), 0);
        if (!r.to_all) out.push_back(ackReply(a, Command::Halt));
        break;
      case Command::WatchdogRefresh:
        break;
      case Command::GetExtended: {
        switch (r.param) {
          case Param::DefCubeSerial: out.push_back(paramReplyUInt32(a, r.param, m.serial)); break;
          case Param::DefAddress: out.push_back(paramReplyUInt32(a, r.param, static_cast<std::uint32_t>(a))); break;
          case Param::CubeState: out.push_back(paramReplyUInt32(a, r.param, s.state)); break;
          case Param::Config: out.push_back(paramReplyUInt32(a, r.param, m.config)); break;
          case Param::ActPos: out.push_back(paramReplyFloat(a, r.param, static_cast<float>(s.position_rad))); break;
          case Param::ActVel: out.push_back(paramReplyFloat(a, r.param, static_cast<float>(s.velocity_rad_s))); break;
          case Param::MinPos: out.push_back(paramReplyFloat(a, r.param, static_cast<float>(m.min_pos_rad))); break;
          case Param::MaxPos: out.push_back(paramReplyFloat(a, r.param, static_cast<float>(m.max_pos_rad))); break;
          case Param::MaxVel: out.push_back(paramReplyFloat(a, r.param, static_cast<float>(m.max_vel_rad_s))); break;
          case Param::MaxAcc: out.push_back(paramReplyFloat(a, r.param, static_cast<float>(m.max_acc_rad_s2))); break;
          case Param::Cur: out.push_back(paramReplyFloat(a, r.param, 0.0f)); break;
          case Param::TargetVel: out.push_back(paramReplyFloat(a, r.param, static_cast<float>(s.target_rad_s))); break;
          case Param::TargetAcc: out.push_back(paramReplyFloat(a, r.param, static_cast<float>(m.max_acc_rad_s2))); break;
        }
        break;
      }
      case Command::SetExtended: {
        auto& mm = modules_[i];
        switch (r.param) {
          case Param::MinPos: mm.min_pos_rad = r.value_f; break;
          case Param::MaxPos: mm.max_pos_rad = r.value_f; break;
          case Param::MaxVel: mm.max_vel_rad_s = std::fabs(r.value_f); break;
          case Param::MaxAcc: mm.max_acc_rad_s2 = std::fabs(r.value_f); break;
          case Param::Config: mm.config = r.value_u; break;
          default: break;  // read-only here: acknowledged, no effect
        }
        CanFrame ack;
        ack.id = kIdAck + static_cast<std::uint32_t>(a);
        ack.dlc = 3;
        ack.data[0] = static_cast<std::uint8_t>(Command::SetExtended);
        ack.data[1] = r.raw_param;
        ack.data[2] = kAckOk;
        out.push_back(ack);
        break;
      }
      case Command::SetMotion: {
        const bool ok = (s.state & state::kHomeOk) && !(s.state & (state::kHalted | state::kError));
        if (r.motion == Motion::FVelMode || r.motion == Motion::FVelAck) {
          if (ok) s.target_rad_s = std::clamp(static_cast<double>(r.value_f), -m.max_vel_rad_s, m.max_vel_rad_s);
          else ++stats_.motion_refused;
        } else {
          ++stats_.motion_refused;  // phri's driver uses velocity mode only
        }
        if (r.motion == Motion::FVelAck || r.motion == Motion::FRampAck || r.motion == Motion::FStepAck ||
            r.motion == Motion::FCurAck) {
          out.push_back(motionAckReply(a, r.motion, static_cast<float>(s.position_rad), shortStateOf(s.state), 0));
        } else {
          CanFrame ack;
          ack.id = kIdAck + static_cast<std::uint32_t>(a);
          ack.dlc = 3;
          ack.data[0] = static_cast<std::uint8_t>(Command::SetMotion);
          ack.data[1] = static_cast<std::uint8_t>(r.motion);
          ack.data[2] = kAckOk;
          out.push_back(ack);
        }
        break;
      }
      case Command::RecalcPid:
      case Command::SetIStep:
        if (!r.to_all) out.push_back(ackReply(a, r.command));
        break;
    }
  }
  stats_.frames_out += out.size() - before;
}

void serve(PowerCubeEmulator& emu, CanPort& port, const std::function<double()>& clock,
           const std::atomic<bool>& stop, int poll_us) {
  std::vector<CanFrame> out;
  while (!stop.load(std::memory_order_relaxed)) {
    CanFrame f;
    CanErrorFrame e;
    const CanResult r = port.receive(f, e, poll_us);
    const double now = clock();
    if (r == CanResult::Ok) {
      out.clear();
      emu.handle(f, now, out);
      for (const auto& reply : out) port.send(reply);
    } else if (r == CanResult::Closed) {
      return;
    } else {
      emu.advance(now);
    }
  }
}

}  // namespace phri::drivers::powercube
