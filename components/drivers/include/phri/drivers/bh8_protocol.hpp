// The BarrettHand BH8-262 supervisory serial protocol, as docs/drivers.md cites it: when ready
// the hand prints the prompt "=> "; a command is one line ending in a carriage return (0x0D); the
// hand executes it, prints any error or result, then a new prompt. A motor prefix selects motors:
// 1, 2, 3 the fingers, 4 the spread, G the three fingers, S the spread, none all four.
// Commands used: HI (initialise), C (close), O (open), M <counts> (move), T (terminate: motors
// idle), FGET <property> (P position, SG strain gauge). The parser never throws.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace phri::drivers::bh8 {

constexpr std::string_view kPrompt = "=> ";
// Encoder counts at the ends of travel (BH8-262): fingers 0 open .. 17800 closed (the inner link
// turns 140 deg), spread 0 .. 3150 (180 deg).
constexpr int kFingerMaxCounts = 17800;
constexpr int kSpreadMaxCounts = 3150;
constexpr double kFingerRadPerCount = 140.0 * 3.14159265358979323846 / 180.0 / kFingerMaxCounts;
constexpr double kSpreadRadPerCount = 3.14159265358979323846 / kSpreadMaxCounts;

std::string initialize();                       // "HI\r"
std::string close(std::string_view motors);     // e.g. "GC\r"
std::string open(std::string_view motors);      // "GO\r"
std::string terminate(std::string_view motors); // "GT\r"
std::string move(std::string_view motors, int counts);  // "SM 1575\r"
std::string get(std::string_view motors, std::string_view property);  // "1234FGET P\r"

// One answer: the text between the command and the next prompt.
struct Answer {
  std::vector<std::string> lines;  // without the echo of the command, without empty lines
  bool error = false;              // a line starting with "ERR"
  std::string error_text;          // that line
};

enum class ParseResult { Ok, Incomplete, TooLong };
// Splits the stream at the prompt. Bounded: beyond max_bytes without a prompt the buffer is cut.
class AnswerSplitter {
 public:
  explicit AnswerSplitter(std::size_t max_bytes = 4096) : max_(max_bytes) {}
  void push(std::string_view bytes);
  // The next answer; `echo` is the command it answers (its echo is dropped when the hand echoes).
  ParseResult next(std::string_view echo, Answer& out);
  std::size_t overflows() const { return overflows_; }
  void clear() { buf_.clear(); }

 private:
  std::string buf_;
  std::size_t max_;
  std::size_t overflows_ = 0;
};

// "7300 7300 7300 1575" into integers; false unless exactly n integers.
bool parseIntegers(const std::string& line, std::size_t n, std::vector<long>& out);

}  // namespace phri::drivers::bh8
