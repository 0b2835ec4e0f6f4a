#include "phri/drivers/bh8_driver.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace phri::drivers {

const char* toString(HandResult r) {
  switch (r) {
    case HandResult::Ok: return "ok";
    case HandResult::Error: return "error";
    case HandResult::Timeout: return "timeout";
    case HandResult::Closed: return "closed";
  }
  return "?";
}

Bh8Driver::Bh8Driver(SerialPort& port, Bh8DriverConfig config, std::function<double()> clock)
    : port_(port), cfg_(config), clock_(std::move(clock)) {}

HandResult Bh8Driver::run(const std::string& cmd, double timeout_s, bh8::Answer* answer) {
  if (port_.write(cmd) != SerialResult::Ok) {
    message_ = "serial port " + port_.name() + " closed";
    return HandResult::Closed;
  }
  const double until = clock_() + timeout_s;
  char buf[1024];
  for (;;) {
    bh8::Answer a;
    if (split_.next(cmd, a) == bh8::ParseResult::Ok) {
      if (answer) *answer = a;
      if (a.error) {
        std::string c = cmd;
        c.pop_back();
        message_ = "hand answered " + c + " with '" + a.error_text + "'";
        return HandResult::Error;
      }
      return HandResult::Ok;
    }
    const double left = until - clock_();
    if (left <= 0) break;
    std::size_t n = 0;
    const SerialResult s = port_.read(buf, sizeof buf, n, static_cast<int>(left * 1e6) + 1);
    if (s == SerialResult::Closed) {
      message_ = "serial port " + port_.name() + " closed";
      return HandResult::Closed;
    }
    if (n) split_.push(std::string_view(buf, n));
  }
  std::string c = cmd;
  c.pop_back();
  message_ = "no prompt within " + std::to_string(static_cast<int>(timeout_s * 1e3)) + " ms after " + c;
  return HandResult::Timeout;
}

void Bh8Driver::start() {
  // An empty line gives a prompt whatever the hand printed before (its power-up banner).
  if (run("\r", cfg_.prompt_timeout_s) != HandResult::Ok) throw std::runtime_error("BH8 driver on " + port_.name() + ": " + message_);
  // The banner's prompt may have answered the empty line: take what else comes, then start clean.
  char buf[256];
  const double until = clock_() + 0.1;
  for (double left = 0.1; left > 0; left = until - clock_()) {
    std::size_t n = 0;
    if (port_.read(buf, sizeof buf, n, static_cast<int>(left * 1e6) + 1) == SerialResult::Closed) break;
  }
  split_.clear();
  if (run(bh8::initialize(), cfg_.motion_timeout_s) != HandResult::Ok)
    throw std::runtime_error("BH8 driver on " + port_.name() + ": initialising: " + message_);
}

HandResult Bh8Driver::open() {
  closed_last_ = false;
  return run(bh8::open("G"), cfg_.motion_timeout_s);
}

HandResult Bh8Driver::close() {
  closed_last_ = true;
  return run(bh8::close("G"), cfg_.motion_timeout_s);
}

HandResult Bh8Driver::spread(double rad) {
  if (!std::isfinite(rad) || rad < 0 || rad > M_PI) {
    message_ = "spread: expected 0..pi rad, got " + std::to_string(rad);
    return HandResult::Error;
  }
  return run(bh8::move("S", static_cast<int>(std::lround(rad / bh8::kSpreadRadPerCount))), cfg_.motion_timeout_s);
}

HandResult Bh8Driver::stop() { return run(bh8::terminate(""), cfg_.prompt_timeout_s); }

HandResult Bh8Driver::read(HandState& out) {
  bh8::Answer a;
  HandResult r = run(bh8::get("1234", "P"), cfg_.prompt_timeout_s, &a);
  if (r != HandResult::Ok) return r;
  std::vector<long> p, sg;
  if (a.lines.size() != 1 || !bh8::parseIntegers(a.lines[0], 4, p)) {
    message_ = "FGET P: expected one line of 4 integers, got '" + (a.lines.empty() ? std::string() : a.lines[0]) + "'";
    return HandResult::Error;
  }
  r = run(bh8::get("123", "SG"), cfg_.prompt_timeout_s, &a);
  if (r != HandResult::Ok) return r;
  if (a.lines.size() != 1 || !bh8::parseIntegers(a.lines[0], 3, sg)) {
    message_ = "FGET SG: expected one line of 3 integers, got '" + (a.lines.empty() ? std::string() : a.lines[0]) + "'";
    return HandResult::Error;
  }
  bool all = true;
  for (std::size_t i = 0; i < 3; ++i) {
    out.finger_rad[i] = static_cast<double>(p[i]) * bh8::kFingerRadPerCount;
    out.strain[i] = std::clamp(static_cast<double>(sg[i]) / cfg_.strain_range, 0.0, 1.0);
    out.stalled[i] = closed_last_ && p[i] < bh8::kFingerMaxCounts - cfg_.stall_margin_counts;
    all = all && out.stalled[i];
  }
  out.spread_rad = static_cast<double>(p[3]) * bh8::kSpreadRadPerCount;
  out.grasped = all;
  return HandResult::Ok;
}

}  // namespace phri::drivers
