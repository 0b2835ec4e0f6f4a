#include "phri/drivers/ati_can.hpp"

#include <cstring>

namespace phri::drivers::ati {

namespace {
std::uint32_t idOf(int base, Opcode op) { return (static_cast<std::uint32_t>(base) << 4) | static_cast<std::uint32_t>(op); }
void be16(CanFrame& f, int at, std::uint16_t v) {
  f.data[at] = static_cast<std::uint8_t>(v >> 8);
  f.data[at + 1] = static_cast<std::uint8_t>(v);
}
void be32(CanFrame& f, int at, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) f.data[at + i] = static_cast<std::uint8_t>(v >> (24 - 8 * i));
}
// The payload each answer carries (bytes).
int replyLength(Opcode op) {
  switch (op) {
    case Opcode::ReadGaugesA: return 8;
    case Opcode::ReadGaugesB: return 6;
    case Opcode::MatrixRowA: case Opcode::MatrixRowB: case Opcode::MatrixRowC: return 8;
    case Opcode::SerialNumber: return 8;
    case Opcode::SetActiveCalibration: return 1;
    case Opcode::CountsPerUnit: return 8;
    case Opcode::UnitCodes: return 2;
    case Opcode::AdcVoltages: return 0;
    case Opcode::Reset: return 0;
    case Opcode::SetBaseId: return 1;
    case Opcode::SetBaudRate: return 1;
    case Opcode::FirmwareVersion: return 4;
  }
  return 0;
}
}  // namespace

std::string describeStatus(std::uint16_t s) {
  static const std::pair<std::uint16_t, const char*> kNames[] = {
      {status::kWatchdogReset, "watchdog reset"}, {status::kDacAdcTooHigh, "DAC/ADC check too high"},
      {status::kDacAdcTooLow, "DAC/ADC check too low"}, {status::kFakeGround, "artificial ground out of range"},
      {status::kSupplyHigh, "supply voltage too high"}, {status::kSupplyLow, "supply voltage too low"},
      {status::kBadCalibration, "bad active calibration"}, {status::kEeprom, "EEPROM failure"},
      {status::kConfiguration, "invalid configuration"}, {status::kTempHigh, "temperature too high"},
      {status::kTempLow, "temperature too low"}, {status::kCanBusError, "CAN bus error"}};
  std::string out;
  for (const auto& [bit, name] : kNames)
    if (s & bit) out += (out.empty() ? "" : ", ") + std::string(name);
  if (out.empty() && (s & status::kAnyError)) out = "error";
  return out;
}

CanFrame request(int base, Opcode op) {
  CanFrame f;
  f.id = idOf(base, op);
  f.dlc = 0;
  return f;
}

CanFrame request(int base, Opcode op, std::uint8_t arg) {
  CanFrame f = request(base, op);
  f.dlc = 1;
  f.data[0] = arg;
  return f;
}

const char* toString(DecodeResult r) {
  switch (r) {
    case DecodeResult::Ok: return "ok";
    case DecodeResult::NotMine: return "not this sensor's identifier";
    case DecodeResult::Extended: return "29-bit identifier";
    case DecodeResult::TooShort: return "shorter than its opcode's payload";
  }
  return "?";
}

DecodeResult decode(const CanFrame& f, int base, Reply& out) {
  if (f.extended) return DecodeResult::Extended;
  if (f.rtr || (f.id >> 4) != static_cast<std::uint32_t>(base) || f.id > 0x7FF) return DecodeResult::NotMine;
  Reply r;
  r.op = static_cast<Opcode>(f.id & 0xF);
  r.base = base;
  const int need = replyLength(r.op);
  if ((f.id & 0xF) == 0xA || (f.id & 0xF) == 0xB) return DecodeResult::NotMine;  // unassigned opcodes
  if (f.dlc < need) return DecodeResult::TooShort;
  r.dlc = f.dlc;
  r.data = f.data;
  out = r;
  return DecodeResult::Ok;
}

std::uint16_t u16(const Reply& r, int at) { return static_cast<std::uint16_t>((r.data[at] << 8) | r.data[at + 1]); }
std::int16_t i16(const Reply& r, int at) { return static_cast<std::int16_t>(u16(r, at)); }
std::uint32_t u32(const Reply& r, int at) {
  return (static_cast<std::uint32_t>(r.data[at]) << 24) | (static_cast<std::uint32_t>(r.data[at + 1]) << 16) |
         (static_cast<std::uint32_t>(r.data[at + 2]) << 8) | r.data[at + 3];
}
float f32(const Reply& r, int at) {
  const std::uint32_t u = u32(r, at);
  float x;
  std::memcpy(&x, &u, 4);
  return x;
}

CanFrame gaugesA(int base, std::uint16_t st, std::int16_t g0, std::int16_t g2, std::int16_t g4) {
  CanFrame f;
  f.id = idOf(base, Opcode::ReadGaugesA);
  f.dlc = 8;
  be16(f, 0, st);
  be16(f, 2, static_cast<std::uint16_t>(g0));
  be16(f, 4, static_cast<std::uint16_t>(g2));
  be16(f, 6, static_cast<std::uint16_t>(g4));
  return f;
}
CanFrame gaugesB(int base, std::int16_t g1, std::int16_t g3, std::int16_t g5) {
  CanFrame f;
  f.id = idOf(base, Opcode::ReadGaugesB);
  f.dlc = 6;
  be16(f, 0, static_cast<std::uint16_t>(g1));
  be16(f, 2, static_cast<std::uint16_t>(g3));
  be16(f, 4, static_cast<std::uint16_t>(g5));
  return f;
}
CanFrame twoFloats(int base, Opcode op, float a, float b) {
  CanFrame f;
  f.id = idOf(base, op);
  f.dlc = 8;
  std::uint32_t ua, ub;
  std::memcpy(&ua, &a, 4);
  std::memcpy(&ub, &b, 4);
  be32(f, 0, ua);
  be32(f, 4, ub);
  return f;
}
CanFrame countsPerUnit(int base, std::uint32_t force, std::uint32_t torque) {
  CanFrame f;
  f.id = idOf(base, Opcode::CountsPerUnit);
  f.dlc = 8;
  be32(f, 0, force);
  be32(f, 4, torque);
  return f;
}
CanFrame bytes(int base, Opcode op, const std::uint8_t* data, std::uint8_t n) {
  CanFrame f;
  f.id = idOf(base, op);
  f.dlc = n > 8 ? 8 : n;
  std::memcpy(f.data.data(), data, f.dlc);
  return f;
}

}  // namespace phri::drivers::ati
