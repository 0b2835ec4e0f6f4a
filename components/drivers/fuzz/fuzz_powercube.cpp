// libFuzzer target: every byte sequence as a CAN frame through the PowerCube decoders (reply and
// request), the error-frame decoder, and the emulator's state machine. Built by
// scripts/fuzz.sh with clang (-fsanitize=fuzzer,address,undefined); a crash or a broken invariant
// aborts, and the input that caused it becomes a file in tests (components/drivers/fuzz/regressions).
#include "phri/drivers/powercube_emulator.hpp"
#include "phri/drivers/powercube_protocol.hpp"

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace pc = phri::drivers::powercube;
using phri::drivers::CanFrame;

namespace {
void check(bool ok) {
  if (!ok) std::abort();
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // Frames of 12 bytes each: 4 of identifier and flags, 1 of length, 7.. of data (short tails padded).
  static pc::PowerCubeEmulator emu([] {
    std::vector<pc::EmulatedModule> m;
    for (int a = 1; a <= 7; ++a) {
      pc::EmulatedModule x;
      x.address = a;
      x.homing_time_s = 0.001;
      m.push_back(x);
    }
    return m;
  }());
  static double t = 0;
  std::vector<CanFrame> out;
  for (std::size_t at = 0; at < size; at += 13) {
    std::uint8_t b[13] = {};
    std::memcpy(b, data + at, std::min<std::size_t>(13, size - at));
    struct can_frame raw {};
    std::memcpy(&raw.can_id, b, 4);
    raw.can_dlc = b[4];
    std::memcpy(raw.data, b + 5, 8);

    if (raw.can_id & CAN_ERR_FLAG) {
      const auto e = phri::drivers::decodeErrorFrame(raw);
      check(!phri::drivers::describe(e).empty());
      continue;
    }
    CanFrame f;
    if (!phri::drivers::fromRaw(raw, f)) continue;  // dlc > 8: refused by the port
    check(f.dlc <= 8);
    (void)phri::drivers::describe(f);

    pc::Reply r;
    if (pc::decodeReply(f, r) == pc::DecodeResult::Ok) {
      check(r.address >= 1 && r.address <= pc::kMaxAddress);
      if (r.kind == pc::Reply::Kind::MotionAck) check(std::isfinite(r.position_rad));
      if (r.kind == pc::Reply::Kind::Param && pc::valueType(r.param) == pc::ValueType::Float) {
        check(std::isfinite(r.value_f));
        // Re-encoding the decoded value gives the same bytes (the decoder read what was there).
        const CanFrame again = pc::paramReplyFloat(r.address, r.param, r.value_f);
        check(std::memcmp(again.data.data(), f.data.data(), 6) == 0);
      }
    }
    pc::Request q;
    if (pc::decodeRequest(f, q) == pc::DecodeResult::Ok) {
      check(q.to_all || (q.address >= 1 && q.address <= pc::kMaxAddress));
      if (q.command == pc::Command::SetMotion) check(std::isfinite(q.value_f));
    }
    // The emulator takes anything and answers only with well-formed replies.
    t += 0.0005;
    out.clear();
    emu.handle(f, t, out);
    for (const auto& reply : out) {
      pc::Reply back;
      check(pc::decodeReply(reply, back) == pc::DecodeResult::Ok || reply.data[0] == static_cast<std::uint8_t>(pc::Command::SetExtended));
    }
    for (int a = 1; a <= 7; ++a) {
      const auto& s = emu.state(a);
      check(std::isfinite(s.position_rad) && std::isfinite(s.velocity_rad_s));
    }
  }
  return 0;
}
