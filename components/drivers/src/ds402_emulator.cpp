#include "phri/drivers/ds402_emulator.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace phri::drivers::canopen {

namespace {
std::uint32_t key(std::uint16_t index, std::uint8_t sub) { return (static_cast<std::uint32_t>(index) << 8) | sub; }
std::uint32_t get(const std::map<std::uint32_t, std::uint32_t>& od, std::uint16_t index, std::uint8_t sub, std::uint32_t dflt) {
  const auto it = od.find(key(index, sub));
  return it == od.end() ? dflt : it->second;
}
// The objects the emulated drive has: writing anything else aborts 0x06020000 (object does not exist).
bool known(std::uint16_t index) {
  switch (index) {
    case obj::kControlword: case obj::kStatusword: case obj::kModesOfOperation: case obj::kPositionActual:
    case obj::kVelocityActual: case obj::kTargetVelocity: case obj::kProfileAcceleration: case obj::kProfileDeceleration:
    case obj::kQuickStopDeceleration: case obj::kErrorCode: case obj::kHeartbeatTime: case obj::kRpdo1Comm:
    case obj::kRpdo1Map: case obj::kTpdo1Comm: case obj::kTpdo2Comm: case obj::kTpdo1Map: case obj::kTpdo2Map:
      return true;
  }
  return false;
}
}  // namespace

Ds402Emulator::Ds402Emulator(std::vector<int> nodes) {
  for (int n : nodes) {
    if (n < 1 || n > 127) throw std::invalid_argument("emulated drive: expected a node id 1..127, got " + std::to_string(n));
    Drive d;
    d.node = n;
    d.boot_pending = true;
    drives_.push_back(d);
  }
}

Ds402Emulator::Drive* Ds402Emulator::find(int node) {
  for (auto& d : drives_)
    if (d.node == node) return &d;
  return nullptr;
}

const Ds402Emulator::Drive& Ds402Emulator::drive(int node) const {
  for (const auto& d : drives_)
    if (d.node == node) return d;
  throw std::out_of_range("no emulated drive " + std::to_string(node));
}

void Ds402Emulator::injectFault(int node, std::uint16_t code) {
  if (Drive* d = find(node)) {
    d->state = DriveState::Fault;
    d->target = 0;
    d->od[key(obj::kErrorCode, 0)] = code;
    d->od[key(0xFFFF, 0xFF)] = code;  // an EMCY to send at the next advance
  }
}

void Ds402Emulator::setSilent(int node, bool silent) {
  if (Drive* d = find(node)) d->silent = silent;
}

std::uint16_t Ds402Emulator::statusword(const Drive& d) const {
  switch (d.state) {
    case DriveState::NotReadyToSwitchOn: return 0x0000;
    case DriveState::SwitchOnDisabled: return 0x0240;
    case DriveState::ReadyToSwitchOn: return 0x0231;
    case DriveState::SwitchedOn: return 0x0233;
    case DriveState::OperationEnabled: return 0x0237;
    case DriveState::QuickStopActive: return 0x0217;
    case DriveState::FaultReactionActive: return 0x021F;
    case DriveState::Fault: return 0x0218;
  }
  return 0;
}

void Ds402Emulator::onControlword(Drive& d, std::uint16_t cw) {
  const bool fault_reset_edge = (cw & 0x80) && !(d.last_controlword & 0x80);
  d.last_controlword = cw;
  if (d.state == DriveState::Fault) {
    if (fault_reset_edge) {
      d.state = DriveState::SwitchOnDisabled;
      d.od[key(obj::kErrorCode, 0)] = 0;
    }
    return;
  }
  if ((cw & 0x82) == 0x00) {  // disable voltage
    d.state = DriveState::SwitchOnDisabled;
    return;
  }
  if ((cw & 0x86) == 0x02) {  // quick stop
    if (d.state == DriveState::OperationEnabled) d.state = DriveState::QuickStopActive;
    else if (d.state != DriveState::QuickStopActive) d.state = DriveState::SwitchOnDisabled;
    return;
  }
  if ((cw & 0x87) == 0x06) {  // shutdown
    d.state = DriveState::ReadyToSwitchOn;
    return;
  }
  if ((cw & 0x8F) == 0x07) {  // switch on (or disable operation)
    if (d.state == DriveState::ReadyToSwitchOn || d.state == DriveState::OperationEnabled) d.state = DriveState::SwitchedOn;
    return;
  }
  if ((cw & 0x8F) == 0x0F) {  // enable operation
    if (d.state == DriveState::SwitchedOn || d.state == DriveState::QuickStopActive) d.state = DriveState::OperationEnabled;
    return;
  }
}

void Ds402Emulator::handle(const CanFrame& f, double now_s, std::vector<CanFrame>& out) {
  advance(now_s, out);
  if (f.extended || f.rtr) return;
  if (f.id == kNmt && f.dlc >= 2) {
    for (auto& d : drives_) {
      if (f.data[1] != 0 && f.data[1] != d.node) continue;
      switch (static_cast<NmtCommand>(f.data[0])) {
        case NmtCommand::Start: d.nmt = NmtState::Operational; break;
        case NmtCommand::Stop: d.nmt = NmtState::Stopped; break;
        case NmtCommand::PreOperational: d.nmt = NmtState::PreOperational; break;
        case NmtCommand::ResetNode:
          d.od.clear();
          d.state = DriveState::SwitchOnDisabled;
          d.velocity = d.target = 0;
          [[fallthrough]];
        case NmtCommand::ResetCommunication:
          d.nmt = NmtState::PreOperational;
          d.boot_pending = true;
          d.last_rpdo_s = -1;
          break;
      }
    }
    return;
  }
  if (f.id == kSync) {
    for (auto& d : drives_) {
      if (d.nmt != NmtState::Operational) continue;
      // Synchronous RPDOs take effect at the SYNC: both wheels start their ramps at one instant.
      if (d.rpdo_pending) {
        d.rpdo_pending = false;
        onControlword(d, d.pending_controlword);
        d.target = d.pending_target;
      }
      if (d.silent) continue;
      out.push_back(tpdo1(d.node, statusword(d), static_cast<std::int32_t>(std::lround(d.velocity))));
      out.push_back(tpdo2(d.node, static_cast<std::int32_t>(std::lround(d.position))));
    }
    return;
  }
  SdoRequest q;
  if (decodeSdoRequest(f, q) == DecodeResult::Ok) {
    Drive* d = find(q.node);
    if (!d || d->silent) return;
    if (!known(q.index)) return out.push_back(sdoAbort(d->node, q.index, q.sub, 0x06020000));
    if (q.write) {
      d->od[key(q.index, q.sub)] = q.value;
      out.push_back(sdoWriteAck(d->node, q.index, q.sub));
    } else {
      std::uint32_t v = get(d->od, q.index, q.sub, 0);
      if (q.index == obj::kStatusword) v = statusword(*d);
      if (q.index == obj::kVelocityActual) v = static_cast<std::uint32_t>(static_cast<std::int32_t>(std::lround(d->velocity)));
      if (q.index == obj::kPositionActual) v = static_cast<std::uint32_t>(static_cast<std::int32_t>(std::lround(d->position)));
      out.push_back(sdoReadReply(d->node, q.index, q.sub, v, 4));
    }
    return;
  }
  Rpdo r;
  if (decodeRpdo(f, r) == DecodeResult::Ok) {
    Drive* d = find(r.node);
    if (!d || d->nmt != NmtState::Operational) return;
    d->last_rpdo_s = now_s;
    // Transmission type (0x1400 sub 2): 0..240 synchronous (applied at the next SYNC), else at once.
    const auto type = get(d->od, obj::kRpdo1Comm, 2, 255);
    if (type <= 240) {
      d->rpdo_pending = true;
      d->pending_controlword = r.controlword;
      d->pending_target = r.target_velocity;
    } else {
      onControlword(*d, r.controlword);
      d->target = r.target_velocity;
    }
  }
}

void Ds402Emulator::advance(double now_s, std::vector<CanFrame>& out) {
  const double dt = std::max(0.0, now_s - now_);
  now_ = now_s;
  for (auto& d : drives_) {
    if (d.boot_pending && !d.silent) {
      d.boot_pending = false;
      out.push_back(heartbeat(d.node, NmtState::BootUp));
      d.next_heartbeat_s = now_s;
    }
    const auto pending = d.od.find(key(0xFFFF, 0xFF));
    if (pending != d.od.end()) {
      if (!d.silent) out.push_back(emergency(d.node, static_cast<std::uint16_t>(pending->second), 0x01));
      d.od.erase(pending);
    }
    const auto hb_ms = get(d.od, obj::kHeartbeatTime, 0, 0);
    if (hb_ms > 0 && now_s >= d.next_heartbeat_s && !d.silent) {
      out.push_back(heartbeat(d.node, d.nmt));
      d.next_heartbeat_s = now_s + hb_ms * 1e-3;
    }
    // The drive's RPDO deadline (0x1400 sub 5, ms): a master that falls silent gets a quick stop.
    const auto deadline_ms = get(d.od, obj::kRpdo1Comm, 5, 0);
    if (deadline_ms > 0 && d.last_rpdo_s >= 0 && now_s - d.last_rpdo_s > deadline_ms * 1e-3 &&
        d.state == DriveState::OperationEnabled) {
      d.state = DriveState::QuickStopActive;
      if (!d.silent) out.push_back(emergency(d.node, 0x8250, 0x11));  // RPDO timeout
    }
    const double acc = get(d.od, obj::kProfileAcceleration, 0, 10000);
    const double dec = get(d.od, obj::kProfileDeceleration, 0, 10000);
    const double qs = get(d.od, obj::kQuickStopDeceleration, 0, 10000);
    const double goal = d.state == DriveState::OperationEnabled ? d.target : 0.0;
    const double rate = d.state == DriveState::OperationEnabled
                            ? (std::fabs(goal) > std::fabs(d.velocity) && goal * d.velocity >= 0 ? acc : dec)
                            : qs;
    const double v0 = d.velocity;
    d.velocity += std::clamp(goal - d.velocity, -rate * dt, rate * dt);
    d.position += 0.5 * (v0 + d.velocity) * dt;
  }
}

void serve(Ds402Emulator& emu, CanPort& port, const std::function<double()>& clock, const std::atomic<bool>& stop) {
  std::vector<CanFrame> out;
  while (!stop.load(std::memory_order_relaxed)) {
    CanFrame f;
    CanErrorFrame e;
    const CanResult r = port.receive(f, e, 500);
    const double now = clock();
    out.clear();
    if (r == CanResult::Ok) emu.handle(f, now, out);
    else if (r == CanResult::Closed) return;
    else emu.advance(now, out);
    for (const auto& o : out) port.send(o);
  }
}

}  // namespace phri::drivers::canopen
