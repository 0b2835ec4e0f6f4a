// libFuzzer target: any byte stream as the BarrettHand's answers (prompt splitter, integer lists)
// and as host commands into the BH8 emulator.
#include "phri/drivers/bh8_emulator.hpp"
#include "phri/drivers/bh8_protocol.hpp"

#include <cstdlib>

namespace bh8 = phri::drivers::bh8;

namespace {
void check(bool ok) {
  if (!ok) std::abort();
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  bh8::AnswerSplitter split(1024);
  split.push(bytes);
  bh8::Answer a;
  int answers = 0;
  while (split.next("1234FGET P\r", a) == bh8::ParseResult::Ok && ++answers < 1000) {
    for (const auto& l : a.lines) {
      check(!l.empty());
      std::vector<long> v;
      if (bh8::parseIntegers(l, 4, v)) check(v.size() == 4);
    }
    if (a.error) check(a.error_text.rfind("ERR", 0) == 0);
  }
  static phri::drivers::Bh8Emulator emu({});
  static double t = 0;
  std::string out;
  emu.receive(bytes, t += 0.05, out);
  emu.advance(t += 0.05, out);
  for (double c : emu.counts()) check(c >= 0 && c <= bh8::kFingerMaxCounts);
  return 0;
}
