#include "phri/drivers/serial_serve.hpp"
#include "phri/drivers/urg_emulator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace phri::drivers {

UrgEmulator::UrgEmulator(UrgEmulatorConfig cfg, std::function<std::vector<std::uint32_t>(double)> ranges_mm)
    : cfg_(cfg), ranges_(std::move(ranges_mm)) {}

void UrgEmulator::receive(std::string_view bytes, double now_s, std::string& out) {
  if (t0_ < 0) t0_ = now_s;
  for (char c : bytes) {
    if (c == '\n' || c == '\r') {
      if (!line_.empty()) handle(line_, now_s, out);
      line_.clear();
    } else if (line_.size() < 64) {
      line_ += c;
    }
  }
}

void UrgEmulator::handle(const std::string& cmd, double now_s, std::string& out) {
  auto answer = [&](const std::string& status, const std::vector<std::string>& data = {}, bool kv = false) {
    out += scip::formatResponse(cmd, status, data, kv);
  };
  const std::string op = cmd.substr(0, 2);
  if (cmd == "SCIP2.0") {
    answer(scip2_ ? "0E" : "00");
    scip2_ = true;
  } else if (op == "VV") {
    answer("00", {"VEND:Hokuyo Automatic Co.,Ltd.;", "PROD:SOKUIKI Sensor URG-04LX (phri emulator);",
                  "FIRM:3.4.03(17/Dec./2007);", "PROT:SCIP 2.0;", "SERI:H0000000;"}, true);
  } else if (op == "PP") {
    answer("00", {"MODL:URG-04LX(Hokuyo Automatic Co.,Ltd.);", "DMIN:" + std::to_string(cfg_.dmin) + ";",
                  "DMAX:" + std::to_string(cfg_.dmax) + ";", "ARES:" + std::to_string(cfg_.ares) + ";",
                  "AMIN:" + std::to_string(cfg_.amin) + ";", "AMAX:" + std::to_string(cfg_.amax) + ";",
                  "AFRT:" + std::to_string(cfg_.afrt) + ";", "SCAN:600;"}, true);
  } else if (op == "II") {
    answer("00", {std::string("LASR:") + (laser_ ? "ON" : "OFF") + ";", "SCSP:600;", "STAT:sensor is working normally;"}, true);
  } else if (op == "BM") {
    answer(laser_ ? "02" : "00");
    laser_ = true;
  } else if (op == "QT") {
    laser_ = streaming_ = false;
    answer("00");
  } else if (op == "RS") {
    laser_ = streaming_ = false;
    answer("00");
  } else if (op == "MD" || op == "GD") {
    const bool md = op == "MD";
    if (cmd.size() != (md ? 15u : 12u)) return answer(cmd.size() < (md ? 15u : 12u) ? "0C" : "0D");
    const int start = std::atoi(cmd.substr(2, 4).c_str()), end = std::atoi(cmd.substr(6, 4).c_str());
    const int cluster = std::max(1, std::atoi(cmd.substr(10, 2).c_str()));
    if (start > end) return answer("05");
    if (start < cfg_.amin || end > cfg_.amax) return answer("04");
    if (!laser_ && !md) return answer("10");
    md_start_ = start, md_end_ = end, md_cluster_ = cluster;
    if (md) {
      laser_ = true;
      streaming_ = true;
      md_left_ = std::atoi(cmd.substr(13, 2).c_str());
      md_echo_ = cmd.substr(0, 13);
      next_scan_s_ = now_s + cfg_.scan_period_s;
      answer("00");
    } else {
      std::vector<std::uint32_t> v = ranges_(now_s - t0_), picked;
      for (int s = start; s <= end; s += cluster) picked.push_back(v[static_cast<std::size_t>(s - cfg_.amin)]);
      answer("00", scip::scanLines(static_cast<std::uint32_t>((now_s - t0_) * 1e3), picked, 3));
    }
  } else {
    answer("0E");
  }
}

void UrgEmulator::advance(double now_s, std::string& out) {
  if (t0_ < 0) t0_ = now_s;
  while (streaming_ && now_s >= next_scan_s_) {
    const std::vector<std::uint32_t> v = ranges_(next_scan_s_ - t0_);
    std::vector<std::uint32_t> picked;
    for (int s = md_start_; s <= md_end_; s += md_cluster_) {
      const auto i = static_cast<std::size_t>(s - cfg_.amin);
      picked.push_back(i < v.size() ? v[i] : 0u);
    }
    std::vector<std::string> lines = scip::scanLines(static_cast<std::uint32_t>((next_scan_s_ - t0_) * 1e3), picked, 3);
    char left[12];
    std::snprintf(left, sizeof left, "%02d", md_left_ == 0 ? 0 : std::max(0, md_left_ - 1));
    std::string block = scip::formatResponse(md_echo_ + left, "99", lines);
    if (garble_ > 0) {
      --garble_;
      // The third data line's first character: a bit flipped on the wire.
      std::size_t at = 0;
      for (int k = 0; k < 4 && at != std::string::npos; ++k) at = block.find('\n', at + 1);
      if (at != std::string::npos && at + 1 < block.size()) block[at + 1] = static_cast<char>(block[at + 1] ^ 0x01);
    }
    out += block;
    ++scans_sent_;
    next_scan_s_ += cfg_.scan_period_s;
    if (md_left_ > 0 && --md_left_ == 0) streaming_ = false;
  }
}

void serve(UrgEmulator& emu, SerialPort& port, const std::function<double()>& clock, const std::atomic<bool>& stop) {
  serveSerial(emu, port, clock, stop);
}

void rangesAtSteps(double angle_min_rad, double increment_rad, const float* ranges_m, std::size_t count,
                   const UrgEmulatorConfig& cfg, std::vector<std::uint32_t>& out) {
  out.assign(static_cast<std::size_t>(cfg.amax - cfg.amin + 1), 0u);
  if (count == 0 || !(increment_rad > 0) || !std::isfinite(angle_min_rad)) return;
  for (int s = cfg.amin; s <= cfg.amax; ++s) {
    const double a = (s - cfg.afrt) * 2 * M_PI / cfg.ares;
    const double k = std::round((a - angle_min_rad) / increment_rad);
    if (!(k >= 0) || k >= static_cast<double>(count)) continue;
    const float m = ranges_m[static_cast<std::size_t>(k)];
    std::uint32_t mm = 1;  // no return
    if (std::isnan(m)) mm = 0;
    else if (std::isfinite(m)) mm = static_cast<std::uint32_t>(std::clamp(std::round(static_cast<double>(m) * 1e3), 20.0, static_cast<double>(cfg.dmax)));
    out[static_cast<std::size_t>(s - cfg.amin)] = mm;
  }
}

}  // namespace phri::drivers
