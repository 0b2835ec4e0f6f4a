#include "phri/drivers/scip_protocol.hpp"

#include <cstdio>

namespace phri::drivers::scip {

char checksum(std::string_view line) {
  unsigned sum = 0;
  for (char c : line) sum += static_cast<unsigned char>(c);
  return static_cast<char>((sum & 0x3F) + 0x30);
}

std::string encode(std::uint32_t value, int chars) {
  std::string s(static_cast<std::size_t>(chars), '0');
  for (int i = 0; i < chars; ++i) s[static_cast<std::size_t>(i)] = static_cast<char>(((value >> (6 * (chars - 1 - i))) & 0x3F) + 0x30);
  return s;
}

bool decode(std::string_view s, int chars, std::uint32_t& out) {
  if (static_cast<int>(s.size()) < chars) return false;
  std::uint32_t v = 0;
  for (int i = 0; i < chars; ++i) {
    const int c = static_cast<unsigned char>(s[static_cast<std::size_t>(i)]) - 0x30;
    if (c < 0 || c > 0x3F) return false;
    v = (v << 6) | static_cast<std::uint32_t>(c);
  }
  out = v;
  return true;
}

std::string scip20() { return "SCIP2.0\n"; }
std::string versionRequest() { return "VV\n"; }
std::string parameterRequest() { return "PP\n"; }
std::string statusRequest() { return "II\n"; }
std::string laserOn() { return "BM\n"; }
std::string laserOff() { return "QT\n"; }
std::string reset() { return "RS\n"; }

std::string singleScan(int start, int end, int cluster) {
  char b[32];
  std::snprintf(b, sizeof b, "GD%04d%04d%02d\n", start, end, cluster);
  return b;
}

std::string continuousScans(int start, int end, int cluster, int interval, int count) {
  char b[32];
  std::snprintf(b, sizeof b, "MD%04d%04d%02d%01d%02d\n", start, end, cluster, interval, count);
  return b;
}

const char* toString(ParseResult r) {
  switch (r) {
    case ParseResult::Ok: return "ok";
    case ParseResult::Incomplete: return "incomplete";
    case ParseResult::NoStatus: return "no status line";
    case ParseResult::BadStatus: return "malformed status line";
    case ParseResult::StatusChecksum: return "status checksum mismatch";
    case ParseResult::LineTooLong: return "data line longer than 64 characters";
    case ParseResult::DataChecksum: return "data checksum mismatch";
    case ParseResult::BadCharacter: return "character outside the encoding";
    case ParseResult::BadLength: return "scan data of the wrong length";
    case ParseResult::BadTimestamp: return "malformed timestamp";
  }
  return "?";
}

ParseResult parseResponse(std::string_view block, Response& out, int* line) {
  // Lines end in LF; a CR before it (some adapters) is dropped.
  std::vector<std::string_view> lines;
  std::size_t at = 0;
  bool ended = false;
  while (at < block.size()) {
    const std::size_t lf = block.find('\n', at);
    if (lf == std::string_view::npos) break;
    std::string_view l = block.substr(at, lf - at);
    if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
    at = lf + 1;
    if (l.empty()) {
      ended = true;
      break;
    }
    lines.push_back(l);
  }
  if (!ended) return ParseResult::Incomplete;
  if (lines.size() < 2) return ParseResult::NoStatus;
  Response r;
  r.echo = std::string(lines[0]);
  const std::string_view st = lines[1];
  // SCIP 2.0 status: two characters and their checksum; a one-character status without checksum
  // is tolerated (the answer to SCIP2.0 from a sensor already in SCIP 2.0 on some firmware).
  if (st.size() == 3) {
    if (checksum(st.substr(0, 2)) != st[2]) return ParseResult::StatusChecksum;
  } else if (st.size() != 2) {
    return ParseResult::BadStatus;
  }
  r.status = std::string(st.substr(0, 2));
  for (std::size_t i = 2; i < lines.size(); ++i) {
    const std::string_view d = lines[i];
    if (d.size() > 65) {
      if (line) *line = static_cast<int>(i - 2);
      return ParseResult::LineTooLong;
    }
    // A key-value line's checksum ("KEY:value;c") covers "KEY:value" in SCIP 2.0 (urg_sim writes
    // it so); some firmware includes the ';'. Either passes.
    const bool kv_answer = r.echo.rfind("VV", 0) == 0 || r.echo.rfind("PP", 0) == 0 || r.echo.rfind("II", 0) == 0;
    const bool kv_ok = kv_answer && d.size() >= 3 && d[d.size() - 2] == ';' && checksum(d.substr(0, d.size() - 2)) == d.back();
    if (d.size() < 2 || (checksum(d.substr(0, d.size() - 1)) != d.back() && !kv_ok)) {
      if (line) *line = static_cast<int>(i - 2);
      return ParseResult::DataChecksum;
    }
    r.data.emplace_back(d.substr(0, d.size() - 1));
  }
  out = std::move(r);
  return ParseResult::Ok;
}

void BlockSplitter::push(std::string_view bytes) {
  buf_.append(bytes.data(), bytes.size());
  if (buf_.size() > max_ && buf_.find("\n\n") == std::string::npos) {
    buf_.clear();
    ++overflows_;
  }
}

bool BlockSplitter::next(std::string& block) {
  // An empty line: LF LF, or LF CR LF.
  std::size_t end = std::string::npos, len = 0;
  const std::size_t a = buf_.find("\n\n"), b = buf_.find("\n\r\n");
  if (a != std::string::npos && (b == std::string::npos || a < b)) end = a, len = 2;
  else if (b != std::string::npos) end = b, len = 3;
  if (end == std::string::npos) return false;
  // A stray LF before an echo (the empty line of a block that was cut) makes an empty block: skip it.
  block.assign(buf_, 0, end + len);
  buf_.erase(0, end + len);
  return true;
}

ParseResult decodeScan(const Response& r, int chars, std::size_t expected, Scan& out) {
  if (r.data.empty()) return ParseResult::BadLength;
  const std::string& ts = r.data[0];
  if (ts.size() != 4 || !decode(ts, 4, out.timestamp_ms)) return ParseResult::BadTimestamp;
  std::string all;
  for (std::size_t i = 1; i < r.data.size(); ++i) all += r.data[i];
  if (all.size() % static_cast<std::size_t>(chars) != 0) return ParseResult::BadLength;
  const std::size_t n = all.size() / static_cast<std::size_t>(chars);
  if (expected && n != expected) return ParseResult::BadLength;
  out.ranges_mm.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    if (!decode(std::string_view(all).substr(i * static_cast<std::size_t>(chars)), chars, out.ranges_mm[i]))
      return ParseResult::BadCharacter;
  return ParseResult::Ok;
}

bool decodeKeyValues(const Response& r, std::vector<std::pair<std::string, std::string>>& out, int* bad_line) {
  out.clear();
  for (std::size_t i = 0; i < r.data.size(); ++i) {
    // parseResponse removed the last character as a checksum: here it was the line's own, and
    // the one before it must be ';' (the data-line checksum is that of "KEY:value").
    const std::string& l = r.data[i];
    const std::size_t colon = l.find(':');
    if (colon == std::string::npos || colon == 0 || l.size() < colon + 2 || l.back() != ';') {
      if (bad_line) *bad_line = static_cast<int>(i);
      return false;
    }
    out.emplace_back(l.substr(0, colon), l.substr(colon + 1, l.size() - colon - 2));
  }
  return true;
}

std::string formatResponse(const std::string& echo, const std::string& status, const std::vector<std::string>& data,
                           bool key_values) {
  std::string s = echo + "\n" + status + checksum(status) + "\n";
  for (const auto& d : data) {
    // "KEY:value;" lines: the checksum of "KEY:value" (without the ';').
    const bool kv = key_values && !d.empty() && d.back() == ';';
    s += d + checksum(kv ? std::string_view(d).substr(0, d.size() - 1) : std::string_view(d)) + "\n";
  }
  return s + "\n";
}

std::vector<std::string> scanLines(std::uint32_t timestamp_ms, const std::vector<std::uint32_t>& values, int chars) {
  std::vector<std::string> lines{encode(timestamp_ms & 0xFFFFFF, 4)};
  std::string all;
  all.reserve(values.size() * static_cast<std::size_t>(chars));
  for (auto v : values) all += encode(v, chars);
  for (std::size_t i = 0; i < all.size(); i += 64) lines.push_back(all.substr(i, 64));
  return lines;
}

bool isNoReturn(std::uint32_t code) { return code <= 2; }

}  // namespace phri::drivers::scip
