// The AMTEC/Schunk PowerCube module protocol on CAN (the modules of the Light Weight Arm), as
// docs/drivers.md cites it: a module with bus address M (1..31) takes commands on 0x0E0 + M
// ("put") and 0x0C0 + M ("get"), answers on 0x0A0 + M; 0x100 addresses every module. Byte 0 is
// the command, byte 1 the parameter or motion id, bytes 2.. the little-endian IEEE-754 float or
// integer. Encoders write a CanFrame; the decoder never throws and says why a frame is refused.
#pragma once

#include "phri/drivers/can_port.hpp"

#include <cstdint>
#include <optional>
#include <string>

namespace phri::drivers::powercube {

// CAN identifiers.
constexpr std::uint32_t kIdAck = 0x0A0;  // module -> host, + address
constexpr std::uint32_t kIdGet = 0x0C0;  // host -> module (parameter requests), + address
constexpr std::uint32_t kIdPut = 0x0E0;  // host -> module (commands), + address
constexpr std::uint32_t kIdAll = 0x100;  // host -> every module
constexpr int kMaxAddress = 31;

// Command bytes (byte 0).
enum class Command : std::uint8_t {
  Reset = 0x00, Home = 0x01, Halt = 0x02, WatchdogRefresh = 0x07, SetExtended = 0x08,
  RecalcPid = 0x09, GetExtended = 0x0A, SetMotion = 0x0B, SetIStep = 0x0D
};

// Motion ids (byte 1 of SetMotion).
enum class Motion : std::uint8_t {
  FRampMode = 0x04, FStepMode = 0x06, FVelMode = 0x07, FCurMode = 0x08,
  FRampAck = 0x0E, FStepAck = 0x10, FVelAck = 0x11, FCurAck = 0x12
};

// Parameter ids (byte 1 of Get/SetExtended) that phri uses.
enum class Param : std::uint8_t {
  DefCubeSerial = 0x1A, DefAddress = 0x20, CubeState = 0x27, Config = 0x39, ActPos = 0x3C,
  ActVel = 0x41, MinPos = 0x45, MaxPos = 0x46, MaxVel = 0x48, MaxAcc = 0x4A, Cur = 0x4D,
  TargetVel = 0x4F, TargetAcc = 0x50
};

// The value's type on the wire for a parameter; nullopt for one phri does not know.
enum class ValueType { Float, UInt32, Int32, UInt8 };
std::optional<ValueType> valueType(Param p);
std::optional<Param> toParam(std::uint8_t byte);

// The module state word (parameter CubeState).
namespace state {
constexpr std::uint32_t kError = 0x00000001, kHomeOk = 0x00000002, kHalted = 0x00000004,
                        kPowerFault = 0x00000008, kTowError = 0x00000010, kCommError = 0x00000020,
                        kBrakeActive = 0x00000200, kCurLimit = 0x00000400, kMotion = 0x00000800,
                        kPowVoltErr = 0x00040000, kPowFetTemp = 0x00080000, kPowWdgTemp = 0x00100000,
                        kPowShortCurr = 0x00200000, kPowHallErr = 0x00400000,
                        kPowIntegralErr = 0x00800000, kCpuOverload = 0x01000000,
                        kBeyondHard = 0x02000000, kBeyondSoft = 0x04000000, kPowSetupErr = 0x08000000;
// The bits that stop the module: any of them means it no longer follows commands.
constexpr std::uint32_t kStopping = kError | kHalted | kPowerFault | kTowError | kCommError |
                                    kCpuOverload | kBeyondHard | kBeyondSoft | kPowSetupErr;
}  // namespace state
// The short state byte of a motion acknowledge.
namespace short_state {
constexpr std::uint8_t kNotOk = 0x01;  // error, not homed, or halted
constexpr std::uint8_t kSwr = 0x02, kSw1 = 0x04, kSw2 = 0x08, kMotion = 0x10, kRampEnd = 0x20;
}  // namespace short_state
// Config word bit: the module's own watchdog (halts when the bus is silent).
constexpr std::uint32_t kConfigWatchdogEnable = 0x01000000;
// The acknowledge byte of a command without data.
constexpr std::uint8_t kAckOk = 0x64;

// "error, tow error, beyond soft limit" from a state word; "" when none of kStopping is set.
std::string describeState(std::uint32_t state_word);

// Host -> module frames.
CanFrame reset(int address);
CanFrame home(int address);
CanFrame halt(int address);
CanFrame haltAll();
CanFrame resetAll();
CanFrame watchdogRefreshAll();
CanFrame getParam(int address, Param p);
CanFrame setParamFloat(int address, Param p, float value);
CanFrame setParamUInt32(int address, Param p, std::uint32_t value);
// Velocity mode with the extended acknowledge (position, short state, digital I/O): rad/s.
CanFrame velocityAck(int address, float velocity_rad_s);

// A module's reply (on 0x0A0 + address).
struct Reply {
  enum class Kind { Ack, Param, MotionAck };
  Kind kind = Kind::Ack;
  int address = 0;
  Command command = Command::Reset;
  // Param: the parameter and its value (as float or integer by its type)
  Param param = Param::CubeState;
  float value_f = 0;
  std::uint32_t value_u = 0;
  // MotionAck: the module's position (rad), short state and digital I/O
  Motion motion = Motion::FVelAck;
  float position_rad = 0;
  std::uint8_t short_state = 0;
  std::uint8_t dio = 0;
};

enum class DecodeResult {
  Ok,
  NotAReply,        // an identifier outside 0x0A1..0x0BF (another node's traffic)
  Extended,         // a 29-bit identifier: the PowerCube protocol uses 11-bit ones
  Remote,           // a remote frame
  TooShort,         // fewer bytes than the command needs
  UnknownCommand,
  UnknownParam,
  UnknownMotion,
  NotFinite,        // a float that is NaN or infinite
  BadAck,           // a command acknowledge whose byte 1 is not 0x64
};
const char* toString(DecodeResult r);

// Decodes a module's reply. Never throws; any byte sequence is either a Reply or a reason.
DecodeResult decodeReply(const CanFrame& f, Reply& out);

// A host command as a module reads it (the emulator's side), with the same refusal reasons.
struct Request {
  bool to_all = false;
  int address = 0;
  Command command = Command::Reset;
  Param param = Param::CubeState;
  std::uint8_t raw_param = 0;
  float value_f = 0;
  std::uint32_t value_u = 0;
  Motion motion = Motion::FVelMode;
  bool get = false;  // arrived on 0x0C0 + address
};
DecodeResult decodeRequest(const CanFrame& f, Request& out);

// Module -> host frames (the emulator's replies).
CanFrame ackReply(int address, Command c);
CanFrame paramReplyFloat(int address, Param p, float value);
CanFrame paramReplyUInt32(int address, Param p, std::uint32_t value);
CanFrame motionAckReply(int address, Motion m, float position_rad, std::uint8_t short_state, std::uint8_t dio);
// The short state byte a module sends for its state word.
std::uint8_t shortStateOf(std::uint32_t state_word);

}  // namespace phri::drivers::powercube
