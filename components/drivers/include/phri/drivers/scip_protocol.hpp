// SCIP 2.0, the Hokuyo URG-04LX's serial protocol, as docs/drivers.md cites it. A command is ASCII
// ending in LF; the sensor answers with the echo of the command, a status line (two characters and
// a checksum), data lines (at most 64 characters and a checksum), and an empty line. The checksum
// of a line is the sum of its bytes, lower 6 bits, plus 0x30. Values are packed 6 bits per
// character, each character value + 0x30: two characters (12 bits), three (18 bits, ranges in mm),
// four (24 bits, the timestamp in ms). Parsers never throw: a block is a Response or a reason.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace phri::drivers::scip {

char checksum(std::string_view line);
// `chars` characters for value (lower 6*chars bits).
std::string encode(std::uint32_t value, int chars);
// False when a character is outside 0x30..0x6F or the view is shorter than chars.
bool decode(std::string_view s, int chars, std::uint32_t& out);

// Commands (with their LF).
std::string scip20();                                                  // "SCIP2.0\n": leave SCIP 1.1
std::string versionRequest();                                          // "VV\n"
std::string parameterRequest();                                        // "PP\n"
std::string statusRequest();                                           // "II\n"
std::string laserOn();                                                 // "BM\n"
std::string laserOff();                                                // "QT\n"
std::string reset();                                                   // "RS\n"
// One scan of three-character ranges: GD + start(4) + end(4) + cluster(2).
std::string singleScan(int start_step, int end_step, int cluster);
// Continuous scans: MD + start(4) + end(4) + cluster(2) + interval(1) + count(2; 0 = until QT).
std::string continuousScans(int start_step, int end_step, int cluster, int interval, int count);

// One answer, split and checked.
struct Response {
  std::string echo;                     // the command as echoed (without LF)
  std::string status;                   // two characters: "00" ok, "99" a scan of MD/MS, else an error code
  std::vector<std::string> data;        // the data lines without their checksum
};

enum class ParseResult {
  Ok,
  Incomplete,      // no empty line yet (feed more bytes)
  NoStatus,        // the block ends before a status line
  BadStatus,       // a status line that is not two characters and a checksum
  StatusChecksum,  // the status line's checksum does not match
  LineTooLong,     // a data line beyond 64 characters and its checksum
  DataChecksum,    // a data line's checksum does not match (see line)
  BadCharacter,    // a character outside the encodings' range in a scan
  BadLength,       // scan data not a whole number of values, or not the expected count
  BadTimestamp,
};
const char* toString(ParseResult r);

// Parses one block (the bytes up to and including its empty line: "...\n\n"). `line` is set to
// the 0-based data line of a DataChecksum or LineTooLong. In the answer to VV, PP or II a line
// "KEY:value;c" passes with c the checksum of "KEY:value" (SCIP 2.0) or of "KEY:value;" (some firmware).
ParseResult parseResponse(std::string_view block, Response& out, int* line = nullptr);

// Splits a byte stream into blocks: push bytes, take complete blocks. Bounded: a stream that never
// ends a block within max_bytes is cut and counted (noise on the line, a wrong baud rate).
class BlockSplitter {
 public:
  explicit BlockSplitter(std::size_t max_bytes = 8192) : max_(max_bytes) {}
  void push(std::string_view bytes);
  bool next(std::string& block);   // one complete block ("...\n\n"), in arrival order
  std::size_t overflows() const { return overflows_; }
  void clear() { buf_.clear(); }

 private:
  std::string buf_;
  std::size_t max_;
  std::size_t overflows_ = 0;
};

// A scan's content: the sensor's timestamp and the ranges (mm; values below 20 are error codes).
struct Scan {
  std::uint32_t timestamp_ms = 0;
  std::vector<std::uint32_t> ranges_mm;
};
// The data lines of a GD/MD answer (chars 3) or GS/MS (chars 2). expected: the number of values
// the command asked for (0: any).
ParseResult decodeScan(const Response& r, int chars, std::size_t expected, Scan& out);
// The data lines of a VV/PP/II answer: "KEY:value;c" with c the checksum of "KEY:value".
// False on the first line that is not of that form (its index in bad_line).
bool decodeKeyValues(const Response& r, std::vector<std::pair<std::string, std::string>>& out, int* bad_line = nullptr);
// The answer as the sensor writes it (for the emulator): each line with its checksum; key_values:
// the lines are "KEY:value;" (VV, PP, II), checksummed without the ';'.
std::string formatResponse(const std::string& echo, const std::string& status, const std::vector<std::string>& data,
                           bool key_values = false);
// Scan data split into 64-character lines.
std::vector<std::string> scanLines(std::uint32_t timestamp_ms, const std::vector<std::uint32_t>& values, int chars);

// The URG-04LX's error codes (a range below 20 mm) in REP 117 terms: codes 0..2 (no object within
// range, weak reflection) are "no return" (+inf); the others are erroneous (NaN).
bool isNoReturn(std::uint32_t code);

}  // namespace phri::drivers::scip
