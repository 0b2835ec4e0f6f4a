#include "phri/drivers/canopen.hpp"

namespace phri::drivers::canopen {

namespace {
CanFrame frame(std::uint32_t id, std::uint8_t dlc) {
  CanFrame f;
  f.id = id;
  f.dlc = dlc;
  return f;
}
void put16(CanFrame& f, int at, std::uint16_t v) {
  f.data[at] = static_cast<std::uint8_t>(v);
  f.data[at + 1] = static_cast<std::uint8_t>(v >> 8);
}
void put32(CanFrame& f, int at, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) f.data[at + i] = static_cast<std::uint8_t>(v >> (8 * i));
}
std::uint16_t get16(const CanFrame& f, int at) {
  return static_cast<std::uint16_t>(f.data[at] | (f.data[at + 1] << 8));
}
std::uint32_t get32(const CanFrame& f, int at) {
  std::uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v |= static_cast<std::uint32_t>(f.data[at + i]) << (8 * i);
  return v;
}
bool nodeOf(const CanFrame& f, std::uint32_t base, int& node) {
  if (f.extended || f.rtr || f.id <= base || f.id > base + 127) return false;
  node = static_cast<int>(f.id - base);
  return true;
}
}  // namespace

CanFrame nmt(NmtCommand c, int node) {
  CanFrame f = frame(kNmt, 2);
  f.data[0] = static_cast<std::uint8_t>(c);
  f.data[1] = static_cast<std::uint8_t>(node);
  return f;
}
CanFrame sync() { return frame(kSync, 0); }
CanFrame heartbeat(int node, NmtState s) {
  CanFrame f = frame(kHeartbeat + static_cast<std::uint32_t>(node), 1);
  f.data[0] = static_cast<std::uint8_t>(s);
  return f;
}

namespace {
// Every expedited SDO frame: [command specifier][index LE][sub][data LE].
CanFrame sdo(std::uint32_t base, int node, std::uint8_t command, std::uint16_t index, std::uint8_t sub, std::uint32_t data) {
  CanFrame f = frame(base + static_cast<std::uint32_t>(node), 8);
  f.data[0] = command;
  put16(f, 1, index);
  f.data[3] = sub;
  put32(f, 4, data);
  return f;
}
std::uint32_t lowBytes(std::uint32_t value, int bytes) { return bytes == 4 ? value : value & ((1u << (8 * bytes)) - 1); }
}  // namespace

CanFrame sdoWrite(int node, std::uint16_t index, std::uint8_t sub, std::uint32_t value, int bytes) {
  // ccs = 1 (download), expedited, size indicated: 0x23 4 bytes, 0x27 3, 0x2B 2, 0x2F 1.
  return sdo(kSdoRx, node, static_cast<std::uint8_t>(0x23 | ((4 - bytes) << 2)), index, sub, lowBytes(value, bytes));
}
CanFrame sdoRead(int node, std::uint16_t index, std::uint8_t sub) { return sdo(kSdoRx, node, 0x40, index, sub, 0); }
CanFrame sdoWriteAck(int node, std::uint16_t index, std::uint8_t sub) { return sdo(kSdoTx, node, 0x60, index, sub, 0); }
CanFrame sdoReadReply(int node, std::uint16_t index, std::uint8_t sub, std::uint32_t value, int bytes) {
  return sdo(kSdoTx, node, static_cast<std::uint8_t>(0x43 | ((4 - bytes) << 2)), index, sub, lowBytes(value, bytes));
}
CanFrame sdoAbort(int node, std::uint16_t index, std::uint8_t sub, std::uint32_t code) {
  return sdo(kSdoTx, node, 0x80, index, sub, code);
}

const char* toString(DecodeResult r) {
  switch (r) {
    case DecodeResult::Ok: return "ok";
    case DecodeResult::NotMine: return "not this service's identifier";
    case DecodeResult::TooShort: return "too short";
    case DecodeResult::BadCommand: return "unknown SDO command specifier";
    case DecodeResult::Segmented: return "segmented SDO (not used by phri)";
  }
  return "?";
}

DecodeResult decodeSdoReply(const CanFrame& f, SdoReply& out) {
  SdoReply r;
  if (!nodeOf(f, kSdoTx, r.node)) return DecodeResult::NotMine;
  if (f.dlc < 8) return DecodeResult::TooShort;
  const std::uint8_t c = f.data[0];
  r.index = get16(f, 1);
  r.sub = f.data[3];
  if (c == 0x80) {
    r.abort = true;
    r.value = get32(f, 4);
  } else if (c == 0x60) {
    r.write_ack = true;
  } else if ((c & 0xE0) == 0x40) {  // scs = 2: upload response
    if (!(c & 0x02)) return DecodeResult::Segmented;
    r.bytes = (c & 0x01) ? 4 - ((c >> 2) & 0x03) : 0;
    r.value = get32(f, 4);
    if (r.bytes > 0 && r.bytes < 4) r.value &= (1u << (8 * r.bytes)) - 1;
  } else {
    return DecodeResult::BadCommand;
  }
  out = r;
  return DecodeResult::Ok;
}

DecodeResult decodeSdoRequest(const CanFrame& f, SdoRequest& out) {
  SdoRequest r;
  if (!nodeOf(f, kSdoRx, r.node)) return DecodeResult::NotMine;
  if (f.dlc < 8) return DecodeResult::TooShort;
  const std::uint8_t c = f.data[0];
  r.index = get16(f, 1);
  r.sub = f.data[3];
  if (c == 0x40) {
    r.write = false;
  } else if ((c & 0xE0) == 0x20) {  // ccs = 1: download
    if (!(c & 0x02)) return DecodeResult::Segmented;
    r.write = true;
    r.bytes = (c & 0x01) ? 4 - ((c >> 2) & 0x03) : 4;
    r.value = get32(f, 4);
    if (r.bytes < 4) r.value &= (1u << (8 * r.bytes)) - 1;
  } else {
    return DecodeResult::BadCommand;
  }
  out = r;
  return DecodeResult::Ok;
}

DriveState driveState(std::uint16_t s) {
  // CiA 402 table: the masks 0x4F / 0x6F over bits 0-3, 5, 6.
  if ((s & 0x4F) == 0x00) return DriveState::NotReadyToSwitchOn;
  if ((s & 0x4F) == 0x40) return DriveState::SwitchOnDisabled;
  if ((s & 0x6F) == 0x21) return DriveState::ReadyToSwitchOn;
  if ((s & 0x6F) == 0x23) return DriveState::SwitchedOn;
  if ((s & 0x6F) == 0x27) return DriveState::OperationEnabled;
  if ((s & 0x6F) == 0x07) return DriveState::QuickStopActive;
  if ((s & 0x4F) == 0x0F) return DriveState::FaultReactionActive;
  if ((s & 0x4F) == 0x08) return DriveState::Fault;
  return DriveState::NotReadyToSwitchOn;
}

const char* toString(DriveState s) {
  switch (s) {
    case DriveState::NotReadyToSwitchOn: return "not ready to switch on";
    case DriveState::SwitchOnDisabled: return "switch on disabled";
    case DriveState::ReadyToSwitchOn: return "ready to switch on";
    case DriveState::SwitchedOn: return "switched on";
    case DriveState::OperationEnabled: return "operation enabled";
    case DriveState::QuickStopActive: return "quick stop active";
    case DriveState::FaultReactionActive: return "fault reaction active";
    case DriveState::Fault: return "fault";
  }
  return "?";
}

CanFrame rpdo1(int node, std::uint16_t controlword, std::int32_t v) {
  CanFrame f = frame(kRpdo1 + static_cast<std::uint32_t>(node), 6);
  put16(f, 0, controlword);
  put32(f, 2, static_cast<std::uint32_t>(v));
  return f;
}
CanFrame tpdo1(int node, std::uint16_t statusword, std::int32_t v) {
  CanFrame f = frame(kTpdo1 + static_cast<std::uint32_t>(node), 6);
  put16(f, 0, statusword);
  put32(f, 2, static_cast<std::uint32_t>(v));
  return f;
}
CanFrame tpdo2(int node, std::int32_t p) {
  CanFrame f = frame(kTpdo2 + static_cast<std::uint32_t>(node), 4);
  put32(f, 0, static_cast<std::uint32_t>(p));
  return f;
}

DecodeResult decodeTpdo(const CanFrame& f, Tpdo& out) {
  Tpdo t;
  if (nodeOf(f, kTpdo1, t.node)) {
    if (f.dlc < 6) return DecodeResult::TooShort;
    t.which = 1;
    t.statusword = get16(f, 0);
    t.velocity = static_cast<std::int32_t>(get32(f, 2));
  } else if (nodeOf(f, kTpdo2, t.node)) {
    if (f.dlc < 4) return DecodeResult::TooShort;
    t.which = 2;
    t.position = static_cast<std::int32_t>(get32(f, 0));
  } else {
    return DecodeResult::NotMine;
  }
  out = t;
  return DecodeResult::Ok;
}

DecodeResult decodeRpdo(const CanFrame& f, Rpdo& out) {
  Rpdo r;
  if (!nodeOf(f, kRpdo1, r.node)) return DecodeResult::NotMine;
  if (f.dlc < 6) return DecodeResult::TooShort;
  r.controlword = get16(f, 0);
  r.target_velocity = static_cast<std::int32_t>(get32(f, 2));
  out = r;
  return DecodeResult::Ok;
}

CanFrame emergency(int node, std::uint16_t code, std::uint8_t reg) {
  CanFrame f = frame(kEmcy + static_cast<std::uint32_t>(node), 8);
  put16(f, 0, code);
  f.data[2] = reg;
  return f;
}

DecodeResult decodeEmergency(const CanFrame& f, Emergency& out) {
  Emergency e;
  if (!nodeOf(f, kEmcy, e.node)) return DecodeResult::NotMine;
  if (f.dlc < 3) return DecodeResult::TooShort;
  e.error_code = get16(f, 0);
  e.error_register = f.data[2];
  out = e;
  return DecodeResult::Ok;
}

DecodeResult decodeHeartbeat(const CanFrame& f, int& node, NmtState& state) {
  int n = 0;
  if (!nodeOf(f, kHeartbeat, n)) return DecodeResult::NotMine;
  if (f.dlc < 1) return DecodeResult::TooShort;
  const std::uint8_t s = f.data[0] & 0x7F;
  if (s != 0x00 && s != 0x04 && s != 0x05 && s != 0x7F) return DecodeResult::BadCommand;
  node = n;
  state = static_cast<NmtState>(s);
  return DecodeResult::Ok;
}

}  // namespace phri::drivers::canopen
