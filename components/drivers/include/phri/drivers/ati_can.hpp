// The wrist F/T sensor on CAN: ATI's Net CAN OEM protocol, which the Schunk FTC family speaks (the
// public driver IPA wrote for the Schunk FTC-50 uses its opcodes; docs/drivers.md). A frame's
// identifier is (base << 4) | opcode; payloads are big-endian. Requests and their answers:
//   0x0 read gauges -> 0x0 [status u16][g0][g2][g4], 0x1 [g1][g3][g5] (int16 gauge counts)
//   0x2 read matrix row [row] -> 0x2, 0x3, 0x4 with two float32 each (the row's 6 entries)
//   0x5 serial number -> 8 ASCII bytes; 0x6 set active calibration [n] -> [n]
//   0x7 counts per unit -> [force u32][torque u32]; 0x8 unit codes -> [force][torque]
//   0xC reset; 0xF firmware version -> [major][minor][build u16]
// The decoders never throw.
#pragma once

#include "phri/drivers/can_port.hpp"

#include <array>
#include <cstdint>
#include <string>

namespace phri::drivers::ati {

enum class Opcode : std::uint8_t {
  ReadGaugesA = 0x0, ReadGaugesB = 0x1, MatrixRowA = 0x2, MatrixRowB = 0x3, MatrixRowC = 0x4, SerialNumber = 0x5,
  SetActiveCalibration = 0x6, CountsPerUnit = 0x7, UnitCodes = 0x8, AdcVoltages = 0x9, Reset = 0xC,
  SetBaseId = 0xD, SetBaudRate = 0xE, FirmwareVersion = 0xF
};
// Status word bits (any error sets bit 15).
namespace status {
constexpr std::uint16_t kWatchdogReset = 1 << 0, kDacAdcTooHigh = 1 << 1, kDacAdcTooLow = 1 << 2, kFakeGround = 1 << 3,
                        kSupplyHigh = 1 << 4, kSupplyLow = 1 << 5, kBadCalibration = 1 << 6, kEeprom = 1 << 7,
                        kConfiguration = 1 << 8, kTempHigh = 1 << 11, kTempLow = 1 << 12, kCanBusError = 1 << 14,
                        kAnyError = 1 << 15;
}
std::string describeStatus(std::uint16_t status);  // "bad active calibration, supply voltage too low"
// Unit codes (ATI): force 1 lbf, 2 N, 3 klbf, 4 kN, 5 kg, 6 g; torque 1 lbf-in, 2 lbf-ft, 3 N m, 4 N mm, 5 kg cm, 6 kN m.
constexpr std::uint8_t kNewton = 2, kNewtonMetre = 3;

// A calibration: gauge counts -> F/T counts by the matrix, then per unit (N, N m).
struct Calibration {
  std::array<std::array<double, 6>, 6> matrix{};
  double counts_per_force = 1, counts_per_torque = 1;
};

CanFrame request(int base, Opcode op);                     // no payload
CanFrame request(int base, Opcode op, std::uint8_t arg);   // one byte (matrix row, calibration index)

struct Reply {
  Opcode op = Opcode::ReadGaugesA;
  int base = 0;
  std::uint8_t dlc = 0;
  std::array<std::uint8_t, 8> data{};
};
enum class DecodeResult { Ok, NotMine, Extended, TooShort };
const char* toString(DecodeResult r);
// Any frame of this base: the opcode and payload (length checked against what the opcode carries).
DecodeResult decode(const CanFrame& f, int base, Reply& out);

// Readers of a decoded reply (big-endian).
std::uint16_t u16(const Reply& r, int at);
std::int16_t i16(const Reply& r, int at);
std::uint32_t u32(const Reply& r, int at);
float f32(const Reply& r, int at);

// Encoders of the sensor's replies (the emulator's side).
CanFrame gaugesA(int base, std::uint16_t status, std::int16_t g0, std::int16_t g2, std::int16_t g4);
CanFrame gaugesB(int base, std::int16_t g1, std::int16_t g3, std::int16_t g5);
CanFrame twoFloats(int base, Opcode op, float a, float b);
CanFrame countsPerUnit(int base, std::uint32_t force, std::uint32_t torque);
CanFrame bytes(int base, Opcode op, const std::uint8_t* data, std::uint8_t n);

}  // namespace phri::drivers::ati
