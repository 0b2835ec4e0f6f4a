#include "phri/drivers/ft_driver.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace phri::drivers {

const char* toString(FtResult r) {
  switch (r) {
    case FtResult::Ok: return "ok";
    case FtResult::NoAnswer: return "no answer";
    case FtResult::SensorError: return "sensor error";
    case FtResult::Saturated: return "saturated";
    case FtResult::Stale: return "stale";
    case FtResult::BusOff: return "bus off";
  }
  return "?";
}

FtDriver::FtDriver(CanPort& port, FtDriverConfig cfg, std::function<double()> clock)
    : port_(port), cfg_(cfg), clock_(std::move(clock)) {
  if (cfg_.base < 0 || cfg_.base > 0x7F)
    throw std::invalid_argument("F/T driver: expected a base identifier 0..0x7F, got " + std::to_string(cfg_.base));
  if (cfg_.calibration_index < 0 || cfg_.calibration_index > 15)
    throw std::invalid_argument("F/T driver: expected a calibration index 0..15, got " + std::to_string(cfg_.calibration_index));
}

bool FtDriver::ask(const CanFrame& req, ati::Opcode first, int frames, ati::Reply* replies, std::string& why, double timeout_s) {
  if (port_.send(req) != CanResult::Ok) {
    why = "sending failed on " + port_.name();
    return false;
  }
  int got = 0;
  const double timeout = std::max(timeout_s, 0.001);
  const double until = clock_() + timeout;
  while (got < frames) {
    const double left = until - clock_();
    if (left <= 0) break;
    CanFrame in;
    CanErrorFrame e;
    const CanResult r = port_.receive(in, e, static_cast<int>(left * 1e6) + 1);
    if (r == CanResult::Timeout) break;
    if (r == CanResult::ErrorFrame) {
      if (e.bus_off) {
        why = "CAN bus off on " + port_.name();
        return false;
      }
      continue;
    }
    if (r != CanResult::Ok) continue;
    ati::Reply rep;
    if (ati::decode(in, cfg_.base, rep) != ati::DecodeResult::Ok) continue;
    // The answers come in order: first, first + 1, ...
    if (static_cast<int>(rep.op) != static_cast<int>(first) + got) continue;
    replies[got++] = rep;
  }
  if (got == frames) return true;
  char b[96];
  std::snprintf(b, sizeof b, "%d of %d answer frames within %.0f ms on ", got, frames, timeout * 1e3);
  why = b + port_.name();
  return false;
}

void FtDriver::start(const ati::Calibration* from_file) {
  ati::Reply r[3];
  std::string why;
  auto need = [&](bool ok, const char* what) {
    if (!ok) throw std::runtime_error("F/T driver (base 0x" + [&] { char b[8]; std::snprintf(b, sizeof b, "%02X", cfg_.base); return std::string(b); }() + "): " + what + ": " + why);
  };
  need(ask(ati::request(cfg_.base, ati::Opcode::SerialNumber), ati::Opcode::SerialNumber, 1, r, why, cfg_.setup_timeout_s), "serial number");
  serial_.assign(reinterpret_cast<const char*>(r[0].data.data()), 8);
  while (!serial_.empty() && (serial_.back() == ' ' || serial_.back() == '\0')) serial_.pop_back();
  need(ask(ati::request(cfg_.base, ati::Opcode::SetActiveCalibration, static_cast<std::uint8_t>(cfg_.calibration_index)),
           ati::Opcode::SetActiveCalibration, 1, r, why, cfg_.setup_timeout_s), "active calibration");
  if (r[0].data[0] != cfg_.calibration_index) {
    why = "expected calibration " + std::to_string(cfg_.calibration_index) + ", got " + std::to_string(r[0].data[0]);
    need(false, "active calibration");
  }
  need(ask(ati::request(cfg_.base, ati::Opcode::UnitCodes), ati::Opcode::UnitCodes, 1, r, why, cfg_.setup_timeout_s), "unit codes");
  if (r[0].data[0] != ati::kNewton || r[0].data[1] != ati::kNewtonMetre) {
    why = "expected N and N m (codes 2 and 3), got " + std::to_string(r[0].data[0]) + " and " + std::to_string(r[0].data[1]);
    need(false, "unit codes");
  }
  if (from_file) {
    cal_ = *from_file;
  } else {
    for (int row = 0; row < 6; ++row) {
      need(ask(ati::request(cfg_.base, ati::Opcode::MatrixRowA, static_cast<std::uint8_t>(row)), ati::Opcode::MatrixRowA, 3, r, why, cfg_.setup_timeout_s),
           "calibration matrix");
      for (int k = 0; k < 3; ++k) {
        cal_.matrix[static_cast<std::size_t>(row)][static_cast<std::size_t>(2 * k)] = ati::f32(r[k], 0);
        cal_.matrix[static_cast<std::size_t>(row)][static_cast<std::size_t>(2 * k + 1)] = ati::f32(r[k], 4);
      }
    }
    need(ask(ati::request(cfg_.base, ati::Opcode::CountsPerUnit), ati::Opcode::CountsPerUnit, 1, r, why, cfg_.setup_timeout_s), "counts per unit");
    cal_.counts_per_force = ati::u32(r[0], 0);
    cal_.counts_per_torque = ati::u32(r[0], 4);
  }
  for (const auto& row : cal_.matrix)
    for (double v : row)
      if (!std::isfinite(v)) {
        why = "a matrix entry is not finite";
        need(false, "calibration matrix");
      }
  if (!(cal_.counts_per_force > 0) || !(cal_.counts_per_torque > 0)) {
    why = "expected counts per unit > 0";
    need(false, "counts per unit");
  }
  last_good_s_ = clock_();
}

FtResult FtDriver::read(WrenchOut& out, double now_s) {
  ati::Reply r[2];
  std::string why;
  const bool ok = ask(ati::request(cfg_.base, ati::Opcode::ReadGaugesA), ati::Opcode::ReadGaugesA, 2, r, why, cfg_.reply_timeout_s);
  if (!ok) {
    message_ = why;
    if (why.rfind("CAN bus off", 0) == 0) return FtResult::BusOff;
    return now_s - last_good_s_ > cfg_.stale_s ? FtResult::Stale : FtResult::NoAnswer;
  }
  out.status = ati::u16(r[0], 0);
  out.gauges = {ati::i16(r[0], 2), ati::i16(r[1], 0), ati::i16(r[0], 4), ati::i16(r[1], 2), ati::i16(r[0], 6), ati::i16(r[1], 4)};
  out.stamp_ns = 0;
  if (out.status & ati::status::kAnyError) {
    char b[32];
    std::snprintf(b, sizeof b, "sensor status 0x%04X: ", out.status);
    message_ = b + ati::describeStatus(out.status);
    return now_s - last_good_s_ > cfg_.stale_s ? FtResult::Stale : FtResult::SensorError;
  }
  for (int i = 0; i < 6; ++i)
    if (std::abs(out.gauges[static_cast<std::size_t>(i)]) >= cfg_.saturation_counts) {
      message_ = "gauge " + std::to_string(i) + " saturated (" + std::to_string(out.gauges[static_cast<std::size_t>(i)]) + " counts)";
      return FtResult::Saturated;
    }
  for (std::size_t i = 0; i < 6; ++i) {
    double v = 0;
    for (std::size_t k = 0; k < 6; ++k) v += cal_.matrix[i][k] * (out.gauges[k] - bias_[k]);
    out.wrench[i] = v / (i < 3 ? cal_.counts_per_force : cal_.counts_per_torque);
  }
  last_good_s_ = now_s;
  return FtResult::Ok;
}

bool FtDriver::tare(int samples, std::string& why) {
  std::array<double, 6> sum{};
  int n = 0;
  const std::array<double, 6> old = bias_;
  bias_ = {};
  for (int k = 0; k < samples * 3 && n < samples; ++k) {
    WrenchOut w;
    if (read(w, clock_()) != FtResult::Ok) continue;
    for (std::size_t i = 0; i < 6; ++i) sum[i] += w.gauges[i];
    ++n;
  }
  if (n < samples) {
    bias_ = old;
    why = "tare: " + std::to_string(n) + " of " + std::to_string(samples) + " readings (" + message_ + ")";
    return false;
  }
  for (std::size_t i = 0; i < 6; ++i) bias_[i] = sum[i] / n;
  return true;
}

}  // namespace phri::drivers
