// libFuzzer target: any byte sequence as CAN frames through the CANopen decoders (SDO replies and
// requests, PDOs, EMCY, heartbeat) and into the CiA 402 drive emulator.
#include "phri/drivers/canopen.hpp"
#include "phri/drivers/ds402_emulator.hpp"

#include <cmath>
#include <cstdlib>
#include <cstring>

namespace co = phri::drivers::canopen;
using phri::drivers::CanFrame;

namespace {
void check(bool ok) {
  if (!ok) std::abort();
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static co::Ds402Emulator emu({1, 2});
  static double t = 0;
  std::vector<CanFrame> out;
  for (std::size_t at = 0; at < size; at += 11) {
    std::uint8_t b[11] = {};
    std::memcpy(b, data + at, std::min<std::size_t>(11, size - at));
    CanFrame f;
    f.id = static_cast<std::uint32_t>(b[0] | (b[1] << 8)) & 0x7FF;
    f.dlc = b[2] % 9;
    std::memcpy(f.data.data(), b + 3, 8);
    co::SdoReply r;
    if (co::decodeSdoReply(f, r) == co::DecodeResult::Ok) check(r.node >= 1 && r.node <= 127 && r.bytes >= 0 && r.bytes <= 4);
    co::SdoRequest q;
    if (co::decodeSdoRequest(f, q) == co::DecodeResult::Ok) check(!q.write || (q.bytes >= 1 && q.bytes <= 4));
    co::Tpdo tp;
    if (co::decodeTpdo(f, tp) == co::DecodeResult::Ok) check(tp.which == 1 || tp.which == 2);
    co::Rpdo rp;
    (void)co::decodeRpdo(f, rp);
    co::Emergency e;
    (void)co::decodeEmergency(f, e);
    int node = 0;
    co::NmtState st;
    (void)co::decodeHeartbeat(f, node, st);
    (void)co::driveState(static_cast<std::uint16_t>(f.data[0] | (f.data[1] << 8)));
    out.clear();
    emu.handle(f, t += 0.001, out);
    for (const auto& o : out) check(o.dlc <= 8 && o.id <= 0x7FF);
    for (int n : {1, 2}) check(std::isfinite(emu.drive(n).velocity) && std::isfinite(emu.drive(n).position));
  }
  return 0;
}
