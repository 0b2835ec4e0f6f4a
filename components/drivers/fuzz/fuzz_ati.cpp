// libFuzzer target: any byte sequence as CAN frames through the ATI Net CAN decoder and readers,
// and into the emulated F/T sensor.
#include "phri/drivers/ati_can.hpp"
#include "phri/drivers/ft_emulator.hpp"

#include <cmath>
#include <cstdlib>
#include <cstring>

using phri::drivers::CanFrame;
namespace ati = phri::drivers::ati;

namespace {
void check(bool ok) {
  if (!ok) std::abort();
}
ati::Calibration cal() {
  ati::Calibration c;
  for (std::size_t i = 0; i < 6; ++i) c.matrix[i][i] = 10;
  c.counts_per_force = c.counts_per_torque = 1000;
  return c;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static phri::drivers::FtEmulator emu(0x20, cal(), [](double t) { return std::array<double, 6>{t, -t, 1, 0, 0, 0}; });
  static double t = 0;
  std::vector<CanFrame> out;
  for (std::size_t at = 0; at < size; at += 11) {
    std::uint8_t b[11] = {};
    std::memcpy(b, data + at, std::min<std::size_t>(11, size - at));
    CanFrame f;
    f.id = static_cast<std::uint32_t>(b[0] | (b[1] << 8)) & 0x7FF;
    f.extended = b[2] & 0x80;
    f.dlc = b[2] % 9;
    std::memcpy(f.data.data(), b + 3, 8);
    ati::Reply r;
    if (ati::decode(f, 0x20, r) == ati::DecodeResult::Ok) {
      check((f.id >> 4) == 0x20);
      (void)ati::u16(r, 0);
      (void)ati::i16(r, 6);
      (void)ati::u32(r, 4);
      (void)ati::f32(r, 4);
      (void)ati::describeStatus(ati::u16(r, 0));
    }
    out.clear();
    emu.handle(f, t += 0.001, out);
    for (const auto& o : out) {
      ati::Reply back;
      check(ati::decode(o, 0x20, back) == ati::DecodeResult::Ok);
    }
  }
  return 0;
}
