#include "phri/drivers/serial_serve.hpp"
#include "phri/drivers/bh8_emulator.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>

namespace phri::drivers {

Bh8Emulator::Bh8Emulator(Bh8EmulatorConfig cfg) : cfg_(cfg) {
  pos_ = {1000, 1000, 1000, 500};  // where the hand was left at power-off
  target_ = pos_;
}

void Bh8Emulator::receive(std::string_view bytes, double now_s, std::string& out) {
  advance(now_s, out);
  for (char c : bytes) {
    if (c == '\r') {
      if (cfg_.echo) out += line_ + "\r\n";
      if (busy_) {
        line_.clear();
        continue;  // the hand takes no command while one runs
      }
      handle(line_, out);
      line_.clear();
    } else if (c != '\n' && line_.size() < 80) {
      line_ += c;
    }
  }
}

void Bh8Emulator::handle(const std::string& raw, std::string& out) {
  std::string line = raw;
  for (auto& ch : line) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  // The motor prefix.
  std::size_t i = 0;
  std::array<bool, 4> m{false, false, false, false};
  bool any = false;
  for (; i < line.size(); ++i) {
    const char c = line[i];
    if (c >= '1' && c <= '4') m[static_cast<std::size_t>(c - '1')] = any = true;
    else if (c == 'G' && i + 1 < line.size()) m[0] = m[1] = m[2] = any = true;
    else if (c == 'S' && i + 1 < line.size()) m[3] = any = true;
    else break;
  }
  if (!any) m = {true, true, true, true};
  const std::string cmd = line.substr(i);
  auto prompt = [&] { out += std::string(bh8::kPrompt); };
  if (line.empty()) return prompt();
  if (cmd == "HI") {
    initialized_ = true;
    target_ = {0, 0, 0, 0};
    busy_ = true;
    return;
  }
  if (cmd.rfind("FGET ", 0) == 0) {
    const std::string prop = cmd.substr(5);
    std::string vals;
    for (std::size_t k = 0; k < 4; ++k) {
      if (!m[k]) continue;
      long v = 0;
      if (prop == "P") v = std::lround(pos_[k]);
      else if (prop == "SG") {
        // The strain gauge reads the squeeze of a finger stopped on the object.
        const int obj = k < 3 ? cfg_.object_counts[k] : -1;
        v = (obj >= 0 && pos_[k] >= obj - 1) ? 140 : 0;
      } else {
        out += "ERR 4: unknown property " + prop + "\r\n";
        return prompt();
      }
      vals += (vals.empty() ? "" : " ") + std::to_string(v);
    }
    out += vals + "\r\n";
    return prompt();
  }
  if (cmd == "T") return prompt();
  if (!initialized_ && (cmd == "C" || cmd == "O" || cmd.rfind("M", 0) == 0)) {
    out += "ERR 16: hand not initialized (HI)\r\n";
    return prompt();
  }
  if (cmd == "C" || cmd == "O" || cmd.rfind("M", 0) == 0) {
    long counts = -1;
    if (cmd.rfind("M", 0) == 0) {
      char* end = nullptr;
      counts = std::strtol(cmd.c_str() + 1, &end, 10);
      if (end == cmd.c_str() + 1 || *end != '\0') {
        out += "ERR 2: bad parameter\r\n";
        return prompt();
      }
    }
    for (std::size_t k = 0; k < 4; ++k) {
      if (!m[k]) continue;
      const double max = k < 3 ? bh8::kFingerMaxCounts : bh8::kSpreadMaxCounts;
      target_[k] = cmd == "C" ? max : cmd == "O" ? 0 : std::clamp(static_cast<double>(counts), 0.0, max);
    }
    busy_ = true;
    return;
  }
  out += "ERR 1: unknown command " + raw + "\r\n";
  prompt();
}

void Bh8Emulator::advance(double now_s, std::string& out) {
  const double dt = std::max(0.0, now_s - now_);
  now_ = now_s;
  bool moving = false;
  for (std::size_t k = 0; k < 4; ++k) {
    double goal = target_[k];
    const int obj = k < 3 ? cfg_.object_counts[k] : -1;
    if (obj >= 0 && goal > obj && pos_[k] <= obj) goal = obj;  // the object stops the closing finger
    const double v = (k < 3 ? cfg_.finger_counts_s : cfg_.spread_counts_s) * dt;
    pos_[k] += std::clamp(goal - pos_[k], -v, v);
    if (pos_[k] != goal) moving = true;
  }
  if (busy_ && !moving) {
    busy_ = false;
    out += std::string(bh8::kPrompt);
  }
}

void serve(Bh8Emulator& emu, SerialPort& port, const std::function<double()>& clock, const std::atomic<bool>& stop) {
  serveSerial(emu, port, clock, stop, "BarrettHand BH8-262 (phri emulator)\r\n" + std::string(bh8::kPrompt));
}

}  // namespace phri::drivers
