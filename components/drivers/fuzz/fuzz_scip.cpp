// libFuzzer target: any byte stream through the SCIP 2.0 splitter, response parser, scan and
// key-value decoders (the URG driver's side), and into the URG emulator's command reader.
#include "phri/drivers/scip_protocol.hpp"
#include "phri/drivers/urg_emulator.hpp"

#include <cmath>
#include <cstdlib>

namespace scip = phri::drivers::scip;

namespace {
void check(bool ok) {
  if (!ok) std::abort();
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  scip::BlockSplitter split(4096);
  // Cut the input where its first byte says, so block boundaries land anywhere.
  const std::size_t cut = size ? data[0] % (size + 1) : 0;
  split.push(bytes.substr(0, cut));
  split.push(bytes.substr(cut));
  std::string block;
  while (split.next(block)) {
    check(block.size() >= 2);
    scip::Response r;
    int line = -1;
    const auto pr = scip::parseResponse(block, r, &line);
    if (pr != scip::ParseResult::Ok) continue;
    check(r.status.size() == 2);
    for (const auto& d : r.data) check(d.size() <= 64);
    for (int chars : {2, 3}) {
      scip::Scan s;
      if (scip::decodeScan(r, chars, 0, s) == scip::ParseResult::Ok) {
        for (auto v : s.ranges_mm) check(v < (1u << (6 * chars)));
        check(s.timestamp_ms < (1u << 24));
      }
    }
    std::vector<std::pair<std::string, std::string>> kv;
    (void)scip::decodeKeyValues(r, kv);
  }
  static phri::drivers::UrgEmulator emu({}, [](double) { return std::vector<std::uint32_t>(682, 1000); });
  static double t = 0;
  std::string out;
  emu.receive(bytes, t += 0.01, out);
  emu.advance(t, out);
  // Whatever it was sent, the emulator answers in well-formed blocks.
  scip::BlockSplitter back(1 << 20);
  back.push(out);
  while (back.next(block)) {
    scip::Response r;
    check(scip::parseResponse(block, r) == scip::ParseResult::Ok);
  }
  return 0;
}
