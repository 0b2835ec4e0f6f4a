// CANopen (CiA 301) and the drive profile CiA 402 as far as the wheel drives need them, as
// docs/drivers.md cites them: NMT (0x000), SYNC (0x080), EMCY (0x080 + node), the heartbeat
// (0x700 + node), expedited SDO (0x600 + node requests, 0x580 + node responses), PDOs (RPDO1
// 0x200 + node, TPDO1 0x180 + node, TPDO2 0x280 + node). Encoders write CanFrames; decoders never
// throw.
#pragma once

#include "phri/drivers/can_port.hpp"

#include <cstdint>
#include <optional>

namespace phri::drivers::canopen {

constexpr std::uint32_t kNmt = 0x000, kSync = 0x080, kEmcy = 0x080, kTpdo1 = 0x180, kRpdo1 = 0x200,
                        kTpdo2 = 0x280, kSdoTx = 0x580, kSdoRx = 0x600, kHeartbeat = 0x700;

enum class NmtCommand : std::uint8_t { Start = 0x01, Stop = 0x02, PreOperational = 0x80, ResetNode = 0x81, ResetCommunication = 0x82 };
enum class NmtState : std::uint8_t { BootUp = 0x00, Stopped = 0x04, Operational = 0x05, PreOperational = 0x7F };

CanFrame nmt(NmtCommand c, int node);  // node 0: every node
CanFrame sync();
CanFrame heartbeat(int node, NmtState s);

// Expedited SDO.
CanFrame sdoWrite(int node, std::uint16_t index, std::uint8_t sub, std::uint32_t value, int bytes);  // bytes 1, 2 or 4
CanFrame sdoRead(int node, std::uint16_t index, std::uint8_t sub);

struct SdoReply {
  int node = 0;
  std::uint16_t index = 0;
  std::uint8_t sub = 0;
  bool abort = false;
  bool write_ack = false;     // 0x60: a download confirmed
  std::uint32_t value = 0;    // upload data, or the abort code
  int bytes = 0;              // of an upload: 1, 2, 4 (0: size not indicated)
};
struct SdoRequest {
  int node = 0;
  std::uint16_t index = 0;
  std::uint8_t sub = 0;
  bool write = false;
  std::uint32_t value = 0;
  int bytes = 0;
};

enum class DecodeResult { Ok, NotMine, TooShort, BadCommand, Segmented };
const char* toString(DecodeResult r);
DecodeResult decodeSdoReply(const CanFrame& f, SdoReply& out);
DecodeResult decodeSdoRequest(const CanFrame& f, SdoRequest& out);
CanFrame sdoWriteAck(int node, std::uint16_t index, std::uint8_t sub);
CanFrame sdoReadReply(int node, std::uint16_t index, std::uint8_t sub, std::uint32_t value, int bytes);
CanFrame sdoAbort(int node, std::uint16_t index, std::uint8_t sub, std::uint32_t code);

// CiA 402 objects and words.
namespace obj {
constexpr std::uint16_t kControlword = 0x6040, kStatusword = 0x6041, kModesOfOperation = 0x6060,
                        kPositionActual = 0x6064, kVelocityActual = 0x606C, kTargetVelocity = 0x60FF,
                        kProfileAcceleration = 0x6083, kProfileDeceleration = 0x6084, kQuickStopDeceleration = 0x6085,
                        kErrorCode = 0x603F, kHeartbeatTime = 0x1017, kRpdo1Comm = 0x1400, kRpdo1Map = 0x1600,
                        kTpdo1Comm = 0x1800, kTpdo2Comm = 0x1801, kTpdo1Map = 0x1A00, kTpdo2Map = 0x1A01;
}
constexpr std::int8_t kProfileVelocityMode = 3;
namespace cw {
constexpr std::uint16_t kShutdown = 0x0006, kSwitchOn = 0x0007, kEnableOperation = 0x000F, kDisableVoltage = 0x0000,
                        kQuickStop = 0x0002, kFaultReset = 0x0080;
}
enum class DriveState { NotReadyToSwitchOn, SwitchOnDisabled, ReadyToSwitchOn, SwitchedOn, OperationEnabled, QuickStopActive,
                        FaultReactionActive, Fault };
// The state a statusword says (CiA 402's table of bits 0-3, 5, 6).
DriveState driveState(std::uint16_t statusword);
const char* toString(DriveState s);

// PDOs with phri's mapping: RPDO1 = controlword (u16) + target velocity (i32); TPDO1 = statusword
// (u16) + velocity actual (i32); TPDO2 = position actual (i32). Counts and counts/s.
CanFrame rpdo1(int node, std::uint16_t controlword, std::int32_t target_velocity);
CanFrame tpdo1(int node, std::uint16_t statusword, std::int32_t velocity_actual);
CanFrame tpdo2(int node, std::int32_t position_actual);
struct Tpdo {
  int node = 0;
  int which = 0;  // 1 or 2
  std::uint16_t statusword = 0;
  std::int32_t velocity = 0, position = 0;
};
DecodeResult decodeTpdo(const CanFrame& f, Tpdo& out);
struct Rpdo {
  int node = 0;
  std::uint16_t controlword = 0;
  std::int32_t target_velocity = 0;
};
DecodeResult decodeRpdo(const CanFrame& f, Rpdo& out);

struct Emergency {
  int node = 0;
  std::uint16_t error_code = 0;
  std::uint8_t error_register = 0;
};
CanFrame emergency(int node, std::uint16_t error_code, std::uint8_t error_register);
DecodeResult decodeEmergency(const CanFrame& f, Emergency& out);
DecodeResult decodeHeartbeat(const CanFrame& f, int& node, NmtState& state);

}  // namespace phri::drivers::canopen
