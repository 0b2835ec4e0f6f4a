#include "phri/drivers/ft_emulator.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace phri::drivers {

namespace {
// Gauss-Jordan with partial pivoting: the emulator's inverse of the calibration matrix.
std::array<std::array<double, 6>, 6> invert(std::array<std::array<double, 6>, 6> a) {
  std::array<std::array<double, 6>, 6> inv{};
  for (std::size_t i = 0; i < 6; ++i) inv[i][i] = 1;
  for (std::size_t c = 0; c < 6; ++c) {
    std::size_t p = c;
    for (std::size_t r = c + 1; r < 6; ++r)
      if (std::fabs(a[r][c]) > std::fabs(a[p][c])) p = r;
    if (std::fabs(a[p][c]) < 1e-12) throw std::invalid_argument("emulated F/T sensor: singular calibration matrix");
    std::swap(a[p], a[c]);
    std::swap(inv[p], inv[c]);
    const double d = a[c][c];
    for (std::size_t k = 0; k < 6; ++k) a[c][k] /= d, inv[c][k] /= d;
    for (std::size_t r = 0; r < 6; ++r) {
      if (r == c) continue;
      const double f = a[r][c];
      for (std::size_t k = 0; k < 6; ++k) a[r][k] -= f * a[c][k], inv[r][k] -= f * inv[c][k];
    }
  }
  return inv;
}
std::int16_t sat16(double v) { return static_cast<std::int16_t>(std::clamp(std::lround(v), -32768L, 32767L)); }
}  // namespace

FtEmulator::FtEmulator(int base, ati::Calibration cal, std::function<std::array<double, 6>(double)> wrench)
    : base_(base), cal_(cal), inverse_(invert(cal.matrix)), wrench_(std::move(wrench)) {}

void FtEmulator::handle(const CanFrame& f, double now_s, std::vector<CanFrame>& out) {
  if (silent_ || f.extended || f.rtr || (f.id >> 4) != static_cast<std::uint32_t>(base_) || f.id > 0x7FF) return;
  const auto op = static_cast<ati::Opcode>(f.id & 0xF);
  switch (op) {
    case ati::Opcode::ReadGaugesA: {
      if (f.dlc != 0 || hold_gauges_) return;  // dlc: an answer on the bus (our own), not a request
      const auto w = wrench_(now_s);
      std::array<double, 6> counts{};
      for (std::size_t i = 0; i < 6; ++i) counts[i] = w[i] * (i < 3 ? cal_.counts_per_force : cal_.counts_per_torque);
      std::array<std::int16_t, 6> g{};
      for (std::size_t i = 0; i < 6; ++i) {
        double v = offset_[i];
        for (std::size_t k = 0; k < 6; ++k) v += inverse_[i][k] * counts[k];
        g[i] = sat16(v);
      }
      out.push_back(ati::gaugesA(base_, status_, g[0], g[2], g[4]));
      out.push_back(ati::gaugesB(base_, g[1], g[3], g[5]));
      break;
    }
    case ati::Opcode::MatrixRowA: {
      if (f.dlc != 1 || f.data[0] > 5) return;
      const auto& row = cal_.matrix[f.data[0]];
      out.push_back(ati::twoFloats(base_, ati::Opcode::MatrixRowA, static_cast<float>(row[0]), static_cast<float>(row[1])));
      out.push_back(ati::twoFloats(base_, ati::Opcode::MatrixRowB, static_cast<float>(row[2]), static_cast<float>(row[3])));
      out.push_back(ati::twoFloats(base_, ati::Opcode::MatrixRowC, static_cast<float>(row[4]), static_cast<float>(row[5])));
      break;
    }
    case ati::Opcode::SerialNumber: {
      if (f.dlc != 0) return;
      out.push_back(ati::bytes(base_, op, serial_.data(), 8));
      break;
    }
    case ati::Opcode::SetActiveCalibration: {
      if (f.dlc != 1) return;
      if (f.data[0] == 0) active_ = 0;  // one calibration: index 0
      out.push_back(ati::bytes(base_, op, &active_, 1));
      break;
    }
    case ati::Opcode::CountsPerUnit:
      if (f.dlc != 0) return;
      out.push_back(ati::countsPerUnit(base_, static_cast<std::uint32_t>(cal_.counts_per_force),
                                       static_cast<std::uint32_t>(cal_.counts_per_torque)));
      break;
    case ati::Opcode::UnitCodes: {
      if (f.dlc != 0) return;
      const std::uint8_t u[2] = {ati::kNewton, ati::kNewtonMetre};
      out.push_back(ati::bytes(base_, op, u, 2));
      break;
    }
    case ati::Opcode::FirmwareVersion: {
      if (f.dlc != 0) return;
      const std::uint8_t v[4] = {1, 0, 0, 42};
      out.push_back(ati::bytes(base_, op, v, 4));
      break;
    }
    default:
      break;
  }
}

void serve(FtEmulator& emu, CanPort& port, const std::function<double()>& clock, const std::atomic<bool>& stop) {
  std::vector<CanFrame> out;
  while (!stop.load(std::memory_order_relaxed)) {
    CanFrame f;
    CanErrorFrame e;
    const CanResult r = port.receive(f, e, 1000);
    if (r == CanResult::Closed) return;
    if (r != CanResult::Ok) continue;
    out.clear();
    emu.handle(f, clock(), out);
    for (const auto& o : out) port.send(o);
  }
}

}  // namespace phri::drivers
