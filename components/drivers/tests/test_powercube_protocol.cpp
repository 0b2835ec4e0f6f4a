// Byte-exact frames of the PowerCube protocol. The expected bytes are written out by hand from the
// sources docs/drivers.md cites (identifiers 0x0A0/0x0C0/0x0E0/0x100 + address, command and
// parameter ids, little-endian IEEE-754 data from byte 2), never produced by the encoder under test.
#include "phri/drivers/powercube_protocol.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

namespace pc = phri::drivers::powercube;
using phri::drivers::CanFrame;

namespace {

CanFrame raw(std::uint32_t id, std::vector<std::uint8_t> bytes) {
  CanFrame f;
  f.id = id;
  f.dlc = static_cast<std::uint8_t>(bytes.size());
  for (std::size_t i = 0; i < bytes.size(); ++i) f.data[i] = bytes[i];
  return f;
}

void expectFrame(const CanFrame& got, std::uint32_t id, std::vector<std::uint8_t> bytes) {
  EXPECT_EQ(got.id, id);
  EXPECT_FALSE(got.extended);
  EXPECT_FALSE(got.rtr);
  ASSERT_EQ(got.dlc, bytes.size()) << phri::drivers::describe(got);
  for (std::size_t i = 0; i < bytes.size(); ++i) EXPECT_EQ(got.data[i], bytes[i]) << "byte " << i << ": " << phri::drivers::describe(got);
}

}  // namespace

TEST(PowerCubeProtocol, HostCommandsAreByteExact) {
  // Commands without data: one byte on 0x0E0 + address, or on 0x100 for every module.
  expectFrame(pc::reset(7), 0x0E7, {0x00});
  expectFrame(pc::home(3), 0x0E3, {0x01});
  expectFrame(pc::halt(1), 0x0E1, {0x02});
  expectFrame(pc::haltAll(), 0x100, {0x02});
  expectFrame(pc::resetAll(), 0x100, {0x00});
  expectFrame(pc::watchdogRefreshAll(), 0x100, {0x07});
  // GetExtended: two bytes on 0x0C0 + address (the state word request of a module state poll).
  expectFrame(pc::getParam(2, pc::Param::CubeState), 0x0C2, {0x0A, 0x27});
  expectFrame(pc::getParam(1, pc::Param::ActPos), 0x0C1, {0x0A, 0x3C});
  expectFrame(pc::getParam(5, pc::Param::ActVel), 0x0C5, {0x0A, 0x41});
  expectFrame(pc::getParam(6, pc::Param::DefAddress), 0x0C6, {0x0A, 0x20});
  // SetExtended with a float: 1.0f = 0x3F800000, little-endian 00 00 80 3F.
  expectFrame(pc::setParamFloat(2, pc::Param::MaxVel, 1.0f), 0x0E2, {0x08, 0x48, 0x00, 0x00, 0x80, 0x3F});
  // -2.5f = 0xC0200000.
  expectFrame(pc::setParamFloat(4, pc::Param::MinPos, -2.5f), 0x0E4, {0x08, 0x45, 0x00, 0x00, 0x20, 0xC0});
  expectFrame(pc::setParamUInt32(3, pc::Param::Config, 0x01000000u), 0x0E3, {0x08, 0x39, 0x00, 0x00, 0x00, 0x01});
  // Velocity mode with extended acknowledge (motion id 0x11): 0.5f = 0x3F000000.
  expectFrame(pc::velocityAck(4, 0.5f), 0x0E4, {0x0B, 0x11, 0x00, 0x00, 0x00, 0x3F});
  expectFrame(pc::velocityAck(7, -0.25f), 0x0E7, {0x0B, 0x11, 0x00, 0x00, 0x80, 0xBE});
}

TEST(PowerCubeProtocol, ModuleRepliesDecodeFromTheirBytes) {
  pc::Reply r;
  // Motion acknowledge: position 1.0f, short state "motion" (0x10), digital I/O 0.
  ASSERT_EQ(pc::decodeReply(raw(0x0A4, {0x0B, 0x11, 0x00, 0x00, 0x80, 0x3F, 0x10, 0x00}), r), pc::DecodeResult::Ok);
  EXPECT_EQ(r.kind, pc::Reply::Kind::MotionAck);
  EXPECT_EQ(r.address, 4);
  EXPECT_EQ(r.position_rad, 1.0f);
  EXPECT_EQ(r.short_state, 0x10);
  // State word 0x00000003 (error, home ok).
  ASSERT_EQ(pc::decodeReply(raw(0x0A2, {0x0A, 0x27, 0x03, 0x00, 0x00, 0x00}), r), pc::DecodeResult::Ok);
  EXPECT_EQ(r.kind, pc::Reply::Kind::Param);
  EXPECT_EQ(r.param, pc::Param::CubeState);
  EXPECT_EQ(r.value_u, 3u);
  // Actual velocity -0.5f = 0xBF000000.
  ASSERT_EQ(pc::decodeReply(raw(0x0A7, {0x0A, 0x41, 0x00, 0x00, 0x00, 0xBF}), r), pc::DecodeResult::Ok);
  EXPECT_EQ(r.value_f, -0.5f);
  // The module's address (a UInt8 parameter).
  ASSERT_EQ(pc::decodeReply(raw(0x0A6, {0x0A, 0x20, 0x06}), r), pc::DecodeResult::Ok);
  EXPECT_EQ(r.value_u, 6u);
  // Plain acknowledges: command, 0x64.
  ASSERT_EQ(pc::decodeReply(raw(0x0A3, {0x01, 0x64}), r), pc::DecodeResult::Ok);
  EXPECT_EQ(r.kind, pc::Reply::Kind::Ack);
  EXPECT_EQ(r.command, pc::Command::Home);
  ASSERT_EQ(pc::decodeReply(raw(0x0A3, {0x08, 0x48, 0x64}), r), pc::DecodeResult::Ok);
  EXPECT_EQ(r.param, pc::Param::MaxVel);
}

TEST(PowerCubeProtocol, RefusesWhatIsNotAWellFormedReplyAndSaysWhy) {
  pc::Reply r;
  EXPECT_EQ(pc::decodeReply(raw(0x0E4, {0x0B, 0x11, 0, 0, 0, 0}), r), pc::DecodeResult::NotAReply);  // a command
  EXPECT_EQ(pc::decodeReply(raw(0x0A0, {0x0A, 0x27, 0, 0, 0, 0}), r), pc::DecodeResult::NotAReply);  // address 0
  EXPECT_EQ(pc::decodeReply(raw(0x0C0, {0x0A, 0x27, 0, 0, 0, 0}), r), pc::DecodeResult::NotAReply);  // address 32
  EXPECT_EQ(pc::decodeReply(raw(0x0BF, {0x0A, 0x27, 0, 0, 0, 0}), r), pc::DecodeResult::Ok);         // address 31
  EXPECT_EQ(pc::decodeReply(raw(0x0A4, {0x0B, 0x11, 0, 0, 0x80, 0x3F, 0x10}), r), pc::DecodeResult::TooShort);
  EXPECT_EQ(pc::decodeReply(raw(0x0A2, {0x0A, 0x27, 0x03}), r), pc::DecodeResult::TooShort);
  EXPECT_EQ(pc::decodeReply(raw(0x0A2, {0x0A}), r), pc::DecodeResult::TooShort);
  EXPECT_EQ(pc::decodeReply(raw(0x0A2, {0x0A, 0x99, 0, 0, 0, 0}), r), pc::DecodeResult::UnknownParam);
  EXPECT_EQ(pc::decodeReply(raw(0x0A2, {0x33, 0x64}), r), pc::DecodeResult::UnknownCommand);
  EXPECT_EQ(pc::decodeReply(raw(0x0A2, {0x0B, 0x55, 0, 0, 0, 0, 0, 0}), r), pc::DecodeResult::UnknownMotion);
  EXPECT_EQ(pc::decodeReply(raw(0x0A2, {0x0A, 0x41, 0x00, 0x00, 0xC0, 0x7F}), r), pc::DecodeResult::NotFinite);  // NaN
  EXPECT_EQ(pc::decodeReply(raw(0x0A2, {0x0A, 0x41, 0x00, 0x00, 0x80, 0x7F}), r), pc::DecodeResult::NotFinite);  // +inf
  EXPECT_EQ(pc::decodeReply(raw(0x0A2, {0x01, 0x65}), r), pc::DecodeResult::BadAck);
  CanFrame ext = raw(0x0A2, {0x01, 0x64});
  ext.extended = true;
  EXPECT_EQ(pc::decodeReply(ext, r), pc::DecodeResult::Extended);
  CanFrame rtr = raw(0x0A2, {});
  rtr.rtr = true;
  EXPECT_EQ(pc::decodeReply(rtr, r), pc::DecodeResult::Remote);
  EXPECT_STREQ(pc::toString(pc::DecodeResult::NotFinite), "value not finite");
}

TEST(PowerCubeProtocol, EveryFloatRoundTripsThroughTheWireBitForBit) {
  std::mt19937 rng(1234);
  std::uniform_int_distribution<std::uint32_t> bits;
  int finite = 0;
  for (int k = 0; k < 20000; ++k) {
    const std::uint32_t u = bits(rng);
    float v;
    std::memcpy(&v, &u, 4);
    pc::Request q;
    const auto res = pc::decodeRequest(pc::velocityAck(5, v), q);
    if (!std::isfinite(v)) {
      EXPECT_EQ(res, pc::DecodeResult::NotFinite);
      continue;
    }
    ++finite;
    ASSERT_EQ(res, pc::DecodeResult::Ok);
    EXPECT_EQ(q.address, 5);
    EXPECT_EQ(q.motion, pc::Motion::FVelAck);
    EXPECT_EQ(q.value_u, u);
    pc::Reply r;
    ASSERT_EQ(pc::decodeReply(pc::motionAckReply(5, pc::Motion::FVelAck, v, 0x10, 0), r), pc::DecodeResult::Ok);
    std::uint32_t back;
    std::memcpy(&back, &r.position_rad, 4);
    EXPECT_EQ(back, u);
  }
  EXPECT_GT(finite, 19000);
}

TEST(PowerCubeProtocol, StateWordsAreNamedAndShortStatesFollowThem) {
  EXPECT_EQ(pc::describeState(pc::state::kHomeOk), "");
  EXPECT_EQ(pc::describeState(pc::state::kError | pc::state::kTowError | pc::state::kHomeOk), "error, tow error");
  EXPECT_EQ(pc::describeState(pc::state::kHalted | pc::state::kBeyondSoft), "halted, beyond soft limit");
  EXPECT_EQ(pc::shortStateOf(pc::state::kHomeOk), 0);
  EXPECT_EQ(pc::shortStateOf(0), pc::short_state::kNotOk);  // not homed
  EXPECT_EQ(pc::shortStateOf(pc::state::kHomeOk | pc::state::kHalted), pc::short_state::kNotOk);
  EXPECT_EQ(pc::shortStateOf(pc::state::kHomeOk | pc::state::kMotion), pc::short_state::kMotion);
}
