#include "phri/drivers/urg_driver.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace phri::drivers {

const char* toString(UrgPoll p) {
  switch (p) {
    case UrgPoll::Scan: return "scan";
    case UrgPoll::Nothing: return "nothing yet";
    case UrgPoll::Dropped: return "dropped";
    case UrgPoll::Stale: return "stale";
    case UrgPoll::DeviceError: return "device error";
    case UrgPoll::Closed: return "closed";
  }
  return "?";
}

UrgDriver::UrgDriver(SerialPort& port, UrgDriverConfig config, std::function<double()> clock)
    : port_(port), cfg_(config), clock_(std::move(clock)) {
  if (cfg_.first_step < 0 || cfg_.last_step < cfg_.first_step || cfg_.last_step > 9999)
    throw std::invalid_argument("URG driver: expected 0 <= first_step <= last_step <= 9999, got " +
                                std::to_string(cfg_.first_step) + " and " + std::to_string(cfg_.last_step));
}

bool UrgDriver::command(const std::string& cmd, scip::Response& r, std::string& why) {
  if (port_.write(cmd) != SerialResult::Ok) {
    why = "serial port " + port_.name() + " closed";
    return false;
  }
  const std::string echo = cmd.substr(0, cmd.size() - 1);
  const double until = clock_() + cfg_.reply_timeout_s;
  char buf[4096];
  for (;;) {
    std::string block;
    while (split_.next(block)) {
      scip::Response resp;
      int line = -1;
      const auto pr = scip::parseResponse(block, resp, &line);
      if (pr != scip::ParseResult::Ok) continue;  // noise before the answer (an old scan): skip
      if (resp.echo != echo) continue;
      r = resp;
      return true;
    }
    const double left = until - clock_();
    if (left <= 0) break;
    std::size_t n = 0;
    const SerialResult s = port_.read(buf, sizeof buf, n, static_cast<int>(left * 1e6) + 1);
    if (s == SerialResult::Closed) {
      why = "serial port " + port_.name() + " closed";
      return false;
    }
    if (n) split_.push(std::string_view(buf, n));
  }
  why = "no answer within " + std::to_string(static_cast<int>(cfg_.reply_timeout_s * 1e3)) + " ms";
  return false;
}

void UrgDriver::start() {
  scip::Response r;
  std::string why;
  auto fail = [&](const std::string& step) { throw std::runtime_error("URG driver on " + port_.name() + ": " + step + ": " + why); };
  // Leave SCIP 1.1 if the sensor starts there; in SCIP 2.0 the sensor says "0E" (not a command): both fine.
  if (!command(scip::scip20(), r, why)) fail("SCIP2.0");
  port_.write(scip::laserOff());  // a sensor still streaming from an earlier run stops first
  if (!command(scip::versionRequest(), r, why)) fail("VV");
  std::vector<std::pair<std::string, std::string>> kv;
  if (r.status != "00" || !scip::decodeKeyValues(r, kv)) {
    why = "status " + r.status;
    fail("VV");
  }
  for (const auto& [k, v] : kv)
    if (k == "PROD") model_ = v;
  if (!command(scip::parameterRequest(), r, why)) fail("PP");
  if (r.status != "00" || !scip::decodeKeyValues(r, kv)) {
    why = "status " + r.status;
    fail("PP");
  }
  auto need = [&](const char* key, int expected) {
    for (const auto& [k, v] : kv)
      if (k == key) {
        if (std::atoi(v.c_str()) != expected) {
          why = std::string(key) + ": expected " + std::to_string(expected) + ", got " + v;
          fail("PP");
        }
        return;
      }
    why = std::string(key) + ": missing";
    fail("PP");
  };
  need("ARES", cfg_.steps_per_turn);
  need("AFRT", cfg_.front_step);
  for (const auto& [k, v] : kv) {
    if (k == "AMIN" && std::atoi(v.c_str()) > cfg_.first_step) {
      why = "AMIN: the sensor starts at step " + v + ", after the first step asked, " + std::to_string(cfg_.first_step);
      fail("PP");
    }
    if (k == "AMAX" && std::atoi(v.c_str()) < cfg_.last_step) {
      why = "AMAX: the sensor ends at step " + v + ", before the last step asked, " + std::to_string(cfg_.last_step);
      fail("PP");
    }
  }
  if (!command(scip::laserOn(), r, why)) fail("BM");
  if (r.status != "00" && r.status != "02") {
    why = "status " + r.status;
    fail("BM");
  }
  if (!command(scip::continuousScans(cfg_.first_step, cfg_.last_step, 1, 0, 0), r, why)) fail("MD");
  if (r.status != "00") {
    why = "status " + r.status;
    fail("MD");
  }
  last_good_s_ = clock_();
}

void UrgDriver::stop() { port_.write(scip::laserOff()); }

UrgPoll UrgDriver::take(const std::string& block, LaserScanOut& out) {
  scip::Response r;
  int line = -1;
  const auto pr = scip::parseResponse(block, r, &line);
  if (pr != scip::ParseResult::Ok) {
    ++counters_.dropped;
    message_ = "scan dropped: " + std::string(scip::toString(pr)) + (line >= 0 ? " in data line " + std::to_string(line + 1) : "");
    return UrgPoll::Dropped;
  }
  if (r.echo.rfind("MD", 0) != 0) return UrgPoll::Nothing;  // the QT answer, an echo of our own set-up
  if (r.status == "00") return UrgPoll::Nothing;            // MD's acknowledge
  if (r.status != "99") {
    message_ = "the sensor answered MD with status " + r.status;
    return UrgPoll::DeviceError;
  }
  scip::Scan scan;
  const auto expected = static_cast<std::size_t>(cfg_.last_step - cfg_.first_step + 1);
  const auto dr = scip::decodeScan(r, 3, expected, scan);
  if (dr != scip::ParseResult::Ok) {
    ++counters_.dropped;
    message_ = "scan dropped: " + std::string(scip::toString(dr));
    return UrgPoll::Dropped;
  }
  const double step = 2 * M_PI / cfg_.steps_per_turn;
  out.angle_min_rad = (cfg_.first_step - cfg_.front_step) * step;
  out.angle_increment_rad = step;
  out.range_min_m = cfg_.range_min_mm * 1e-3;
  out.range_max_m = cfg_.range_max_mm * 1e-3;
  out.scan_time_s = cfg_.scan_period_s;
  out.timestamp_ms = scan.timestamp_ms;
  out.received_s = clock_();
  out.ranges_m.resize(scan.ranges_mm.size());
  for (std::size_t i = 0; i < scan.ranges_mm.size(); ++i) {
    const std::uint32_t v = scan.ranges_mm[i];
    if (v < 20) out.ranges_m[i] = scip::isNoReturn(v) ? std::numeric_limits<float>::infinity() : std::numeric_limits<float>::quiet_NaN();
    else if (v > cfg_.range_max_mm) out.ranges_m[i] = std::numeric_limits<float>::infinity();
    else out.ranges_m[i] = static_cast<float>(v * 1e-3);
  }
  ++counters_.scans;
  last_good_s_ = out.received_s;
  return UrgPoll::Scan;
}

UrgPoll UrgDriver::poll(double timeout_s, LaserScanOut& out) {
  const double until = clock_() + timeout_s;
  char buf[4096];
  UrgPoll result = UrgPoll::Nothing;
  bool looked = false;
  for (;;) {
    std::string block;
    while (split_.next(block)) {
      const UrgPoll p = take(block, out);
      if (p == UrgPoll::Scan || p == UrgPoll::DeviceError) return p;
      if (p == UrgPoll::Dropped) result = p;
    }
    counters_.overflows = split_.overflows();
    if (clock_() - last_good_s_ > cfg_.scan_deadline_s) {
      ++counters_.stale_polls;
      if (result != UrgPoll::Dropped) message_ = "no good scan for " + std::to_string(static_cast<int>((clock_() - last_good_s_) * 1e3)) + " ms";
      return UrgPoll::Stale;
    }
    if (result == UrgPoll::Dropped) return result;
    const double left = until - clock_();
    if (left <= 0 && looked) return UrgPoll::Nothing;
    looked = true;  // a zero timeout still takes what the line holds
    std::size_t n = 0;
    const SerialResult s = port_.read(buf, sizeof buf, n, left > 0 ? static_cast<int>(left * 1e6) + 1 : 0);
    if (s == SerialResult::Closed) {
      message_ = "serial port " + port_.name() + " closed";
      return UrgPoll::Closed;
    }
    if (n) split_.push(std::string_view(buf, n));
  }
}

}  // namespace phri::drivers
