#include "phri/drivers/bh8_protocol.hpp"

#include <cerrno>
#include <cstdlib>

namespace phri::drivers::bh8 {

std::string initialize() { return "HI\r"; }
std::string close(std::string_view m) { return std::string(m) + "C\r"; }
std::string open(std::string_view m) { return std::string(m) + "O\r"; }
std::string terminate(std::string_view m) { return std::string(m) + "T\r"; }
std::string move(std::string_view m, int counts) { return std::string(m) + "M " + std::to_string(counts) + "\r"; }
std::string get(std::string_view m, std::string_view p) { return std::string(m) + "FGET " + std::string(p) + "\r"; }

void AnswerSplitter::push(std::string_view bytes) {
  buf_.append(bytes.data(), bytes.size());
  if (buf_.size() > max_ && buf_.find(kPrompt) == std::string::npos) {
    buf_.clear();
    ++overflows_;
  }
}

ParseResult AnswerSplitter::next(std::string_view echo, Answer& out) {
  const std::size_t p = buf_.find(kPrompt);
  if (p == std::string::npos) return buf_.size() > max_ ? ParseResult::TooLong : ParseResult::Incomplete;
  const std::string text = buf_.substr(0, p);
  buf_.erase(0, p + kPrompt.size());
  Answer a;
  std::string cmd(echo);
  while (!cmd.empty() && (cmd.back() == '\r' || cmd.back() == '\n')) cmd.pop_back();
  std::size_t at = 0;
  bool first = true;
  while (at <= text.size()) {
    std::size_t end = text.find_first_of("\r\n", at);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(at, end - at);
    at = end + 1;
    // Trailing spaces of the hand's formatting.
    while (!line.empty() && line.back() == ' ') line.pop_back();
    if (line.empty()) continue;
    if (first && !cmd.empty() && line == cmd) {  // the hand's echo of the command
      first = false;
      continue;
    }
    first = false;
    if (line.rfind("ERR", 0) == 0 && !a.error) {
      a.error = true;
      a.error_text = line;
    }
    a.lines.push_back(line);
  }
  out = std::move(a);
  return ParseResult::Ok;
}

bool parseIntegers(const std::string& line, std::size_t n, std::vector<long>& out) {
  out.clear();
  const char* s = line.c_str();
  char* end = nullptr;
  for (;;) {
    while (*s == ' ') ++s;
    if (*s == '\0') break;
    errno = 0;
    const long v = std::strtol(s, &end, 10);
    if (end == s || errno == ERANGE || (*end != ' ' && *end != '\0')) return false;
    out.push_back(v);
    if (out.size() > n) return false;
    s = end;
  }
  return out.size() == n;
}

}  // namespace phri::drivers::bh8
