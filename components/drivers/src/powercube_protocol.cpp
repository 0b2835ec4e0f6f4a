#include "phri/drivers/powercube_protocol.hpp"

#include <cmath>
#include <cstring>

namespace phri::drivers::powercube {

namespace {

CanFrame frame(std::uint32_t id, std::initializer_list<std::uint8_t> bytes) {
  CanFrame f;
  f.id = id;
  f.dlc = static_cast<std::uint8_t>(bytes.size());
  std::size_t i = 0;
  for (auto b : bytes) f.data[i++] = b;
  return f;
}

// Little-endian on the wire whatever the host is.
void putU32(CanFrame& f, int at, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) f.data[at + i] = static_cast<std::uint8_t>(v >> (8 * i));
}
std::uint32_t getU32(const CanFrame& f, int at) {
  std::uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v |= static_cast<std::uint32_t>(f.data[at + i]) << (8 * i);
  return v;
}
std::uint32_t floatBits(float x) {
  std::uint32_t u;
  std::memcpy(&u, &x, 4);
  return u;
}
float bitsFloat(std::uint32_t u) {
  float x;
  std::memcpy(&x, &u, 4);
  return x;
}

std::uint32_t put(int address) { return kIdPut + static_cast<std::uint32_t>(address); }

bool knownCommand(std::uint8_t b) {
  switch (static_cast<Command>(b)) {
    case Command::Reset: case Command::Home: case Command::Halt: case Command::WatchdogRefresh:
    case Command::SetExtended: case Command::RecalcPid: case Command::GetExtended: case Command::SetMotion:
    case Command::SetIStep:
      return true;
  }
  return false;
}

bool knownMotion(std::uint8_t b) {
  switch (static_cast<Motion>(b)) {
    case Motion::FRampMode: case Motion::FStepMode: case Motion::FVelMode: case Motion::FCurMode:
    case Motion::FRampAck: case Motion::FStepAck: case Motion::FVelAck: case Motion::FCurAck:
      return true;
  }
  return false;
}

// Reads the value of a parameter at bytes 2..5 (or 2 for UInt8) into value_f / value_u.
DecodeResult readValue(const CanFrame& f, Param p, float& value_f, std::uint32_t& value_u) {
  const ValueType t = *valueType(p);
  const int need = t == ValueType::UInt8 ? 3 : 6;
  if (f.dlc < need) return DecodeResult::TooShort;
  if (t == ValueType::UInt8) {
    value_u = f.data[2];
    value_f = static_cast<float>(value_u);
    return DecodeResult::Ok;
  }
  value_u = getU32(f, 2);
  if (t == ValueType::Float) {
    value_f = bitsFloat(value_u);
    if (!std::isfinite(value_f)) return DecodeResult::NotFinite;
  } else {
    value_f = t == ValueType::Int32 ? static_cast<float>(static_cast<std::int32_t>(value_u)) : static_cast<float>(value_u);
  }
  return DecodeResult::Ok;
}

}  // namespace

std::optional<ValueType> valueType(Param p) {
  switch (p) {
    case Param::ActPos: case Param::ActVel: case Param::MinPos: case Param::MaxPos: case Param::MaxVel:
    case Param::MaxAcc: case Param::Cur: case Param::TargetVel: case Param::TargetAcc:
      return ValueType::Float;
    case Param::DefCubeSerial: case Param::CubeState: case Param::Config:
      return ValueType::UInt32;
    case Param::DefAddress:
      return ValueType::UInt8;
  }
  return std::nullopt;
}

std::optional<Param> toParam(std::uint8_t byte) {
  const auto p = static_cast<Param>(byte);
  if (valueType(p)) return p;
  return std::nullopt;
}

std::string describeState(std::uint32_t w) {
  static const std::pair<std::uint32_t, const char*> kNames[] = {
      {state::kError, "error"}, {state::kHalted, "halted"}, {state::kPowerFault, "power fault"},
      {state::kTowError, "tow error"}, {state::kCommError, "communication error"},
      {state::kPowVoltErr, "voltage error"}, {state::kPowFetTemp, "power transistors overheated"},
      {state::kPowWdgTemp, "motor overheated"}, {state::kPowShortCurr, "short circuit"},
      {state::kPowHallErr, "Hall sensor error"}, {state::kPowIntegralErr, "integral error"},
      {state::kCpuOverload, "CPU overload"}, {state::kBeyondHard, "beyond hard limit"},
      {state::kBeyondSoft, "beyond soft limit"}, {state::kPowSetupErr, "current setup error"}};
  if (!(w & state::kStopping)) return "";
  std::string s;
  for (const auto& [bit, name] : kNames)
    if (w & bit) s += (s.empty() ? "" : ", ") + std::string(name);
  return s;
}

CanFrame reset(int a) { return frame(put(a), {static_cast<std::uint8_t>(Command::Reset)}); }
CanFrame home(int a) { return frame(put(a), {static_cast<std::uint8_t>(Command::Home)}); }
CanFrame halt(int a) { return frame(put(a), {static_cast<std::uint8_t>(Command::Halt)}); }
CanFrame haltAll() { return frame(kIdAll, {static_cast<std::uint8_t>(Command::Halt)}); }
CanFrame resetAll() { return frame(kIdAll, {static_cast<std::uint8_t>(Command::Reset)}); }
CanFrame watchdogRefreshAll() { return frame(kIdAll, {static_cast<std::uint8_t>(Command::WatchdogRefresh)}); }

CanFrame getParam(int a, Param p) {
  return frame(kIdGet + static_cast<std::uint32_t>(a),
               {static_cast<std::uint8_t>(Command::GetExtended), static_cast<std::uint8_t>(p)});
}

CanFrame setParamUInt32(int a, Param p, std::uint32_t value) {
  CanFrame f = frame(put(a), {static_cast<std::uint8_t>(Command::SetExtended), static_cast<std::uint8_t>(p), 0, 0, 0, 0});
  putU32(f, 2, value);
  return f;
}

CanFrame setParamFloat(int a, Param p, float value) { return setParamUInt32(a, p, floatBits(value)); }

CanFrame velocityAck(int a, float v) {
  CanFrame f = frame(put(a), {static_cast<std::uint8_t>(Command::SetMotion), static_cast<std::uint8_t>(Motion::FVelAck), 0, 0, 0, 0});
  putU32(f, 2, floatBits(v));
  return f;
}

const char* toString(DecodeResult r) {
  switch (r) {
    case DecodeResult::Ok: return "ok";
    case DecodeResult::NotAReply: return "not a PowerCube reply identifier";
    case DecodeResult::Extended: return "29-bit identifier";
    case DecodeResult::Remote: return "remote frame";
    case DecodeResult::TooShort: return "too short for its command";
    case DecodeResult::UnknownCommand: return "unknown command byte";
    case DecodeResult::UnknownParam: return "unknown parameter id";
    case DecodeResult::UnknownMotion: return "unknown motion id";
    case DecodeResult::NotFinite: return "value not finite";
    case DecodeResult::BadAck: return "acknowledge byte is not 0x64";
  }
  return "?";
}

DecodeResult decodeReply(const CanFrame& f, Reply& out) {
  if (f.extended) return DecodeResult::Extended;
  if (f.rtr) return DecodeResult::Remote;
  if (f.id <= kIdAck || f.id > kIdAck + kMaxAddress) return DecodeResult::NotAReply;
  if (f.dlc < 2 || f.dlc > 8) return DecodeResult::TooShort;
  Reply r;
  r.address = static_cast<int>(f.id - kIdAck);
  if (!knownCommand(f.data[0])) return DecodeResult::UnknownCommand;
  r.command = static_cast<Command>(f.data[0]);
  switch (r.command) {
    case Command::GetExtended: {
      const auto p = toParam(f.data[1]);
      if (!p) return DecodeResult::UnknownParam;
      r.kind = Reply::Kind::Param;
      r.param = *p;
      const DecodeResult v = readValue(f, *p, r.value_f, r.value_u);
      if (v != DecodeResult::Ok) return v;
      break;
    }
    case Command::SetExtended: {
      if (!toParam(f.data[1])) return DecodeResult::UnknownParam;
      if (f.dlc < 3) return DecodeResult::TooShort;
      if (f.data[2] != kAckOk) return DecodeResult::BadAck;
      r.kind = Reply::Kind::Ack;
      r.param = *toParam(f.data[1]);
      break;
    }
    case Command::SetMotion: {
      if (!knownMotion(f.data[1])) return DecodeResult::UnknownMotion;
      r.motion = static_cast<Motion>(f.data[1]);
      const bool extended_ack = static_cast<std::uint8_t>(r.motion) >= static_cast<std::uint8_t>(Motion::FRampAck);
      if (!extended_ack) {
        if (f.dlc < 3) return DecodeResult::TooShort;
        if (f.data[2] != kAckOk) return DecodeResult::BadAck;
        r.kind = Reply::Kind::Ack;
        break;
      }
      if (f.dlc < 8) return DecodeResult::TooShort;
      r.kind = Reply::Kind::MotionAck;
      r.position_rad = bitsFloat(getU32(f, 2));
      if (!std::isfinite(r.position_rad)) return DecodeResult::NotFinite;
      r.short_state = f.data[6];
      r.dio = f.data[7];
      break;
    }
    default:
      if (f.data[1] != kAckOk) return DecodeResult::BadAck;
      r.kind = Reply::Kind::Ack;
      break;
  }
  out = r;
  return DecodeResult::Ok;
}

DecodeResult decodeRequest(const CanFrame& f, Request& out) {
  if (f.extended) return DecodeResult::Extended;
  if (f.rtr) return DecodeResult::Remote;
  Request r;
  if (f.id == kIdAll) {
    r.to_all = true;
  } else if (f.id > kIdPut && f.id <= kIdPut + kMaxAddress) {
    r.address = static_cast<int>(f.id - kIdPut);
  } else if (f.id > kIdGet && f.id <= kIdGet + kMaxAddress) {
    r.address = static_cast<int>(f.id - kIdGet);
    r.get = true;
  } else {
    return DecodeResult::NotAReply;
  }
  if (f.dlc < 1 || f.dlc > 8) return DecodeResult::TooShort;
  if (!knownCommand(f.data[0])) return DecodeResult::UnknownCommand;
  r.command = static_cast<Command>(f.data[0]);
  if (r.get != (r.command == Command::GetExtended)) return DecodeResult::UnknownCommand;
  switch (r.command) {
    case Command::GetExtended:
    case Command::SetExtended: {
      if (f.dlc < 2) return DecodeResult::TooShort;
      r.raw_param = f.data[1];
      const auto p = toParam(f.data[1]);
      if (!p) return DecodeResult::UnknownParam;
      r.param = *p;
      if (r.command == Command::SetExtended) {
        const DecodeResult v = readValue(f, *p, r.value_f, r.value_u);
        if (v != DecodeResult::Ok) return v;
      }
      break;
    }
    case Command::SetMotion: {
      if (f.dlc < 2) return DecodeResult::TooShort;
      if (!knownMotion(f.data[1])) return DecodeResult::UnknownMotion;
      r.motion = static_cast<Motion>(f.data[1]);
      if (f.dlc < 6) return DecodeResult::TooShort;
      r.value_u = getU32(f, 2);
      r.value_f = bitsFloat(r.value_u);
      if (!std::isfinite(r.value_f)) return DecodeResult::NotFinite;
      break;
    }
    default:
      break;
  }
  out = r;
  return DecodeResult::Ok;
}

CanFrame ackReply(int a, Command c) {
  return frame(kIdAck + static_cast<std::uint32_t>(a), {static_cast<std::uint8_t>(c), kAckOk});
}

CanFrame paramReplyUInt32(int a, Param p, std::uint32_t value) {
  if (valueType(p) == ValueType::UInt8)
    return frame(kIdAck + static_cast<std::uint32_t>(a),
                 {static_cast<std::uint8_t>(Command::GetExtended), static_cast<std::uint8_t>(p), static_cast<std::uint8_t>(value)});
  CanFrame f = frame(kIdAck + static_cast<std::uint32_t>(a),
                     {static_cast<std::uint8_t>(Command::GetExtended), static_cast<std::uint8_t>(p), 0, 0, 0, 0});
  putU32(f, 2, value);
  return f;
}

CanFrame paramReplyFloat(int a, Param p, float value) { return paramReplyUInt32(a, p, floatBits(value)); }

CanFrame motionAckReply(int a, Motion m, float position_rad, std::uint8_t s, std::uint8_t dio) {
  CanFrame f = frame(kIdAck + static_cast<std::uint32_t>(a),
                     {static_cast<std::uint8_t>(Command::SetMotion), static_cast<std::uint8_t>(m), 0, 0, 0, 0, s, dio});
  putU32(f, 2, floatBits(position_rad));
  return f;
}

std::uint8_t shortStateOf(std::uint32_t w) {
  std::uint8_t s = 0;
  if ((w & (state::kError | state::kHalted)) || !(w & state::kHomeOk)) s |= short_state::kNotOk;
  if (w & 0x40) s |= short_state::kSwr;
  if (w & 0x80) s |= short_state::kSw1;
  if (w & 0x100) s |= short_state::kSw2;
  if (w & state::kMotion) s |= short_state::kMotion;
  if (w & 0x8000) s |= short_state::kRampEnd;
  return s;
}

}  // namespace phri::drivers::powercube
