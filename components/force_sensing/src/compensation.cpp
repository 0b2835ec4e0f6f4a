#include "phri/force_sensing/compensation.hpp"
#include "phri/core/atomic_file.hpp"

#include "phri/kinematics/kinematics.hpp"

#include <Eigen/SVD>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace phri::force {

const char* toString(ModelKind k) {
  switch (k) {
    case ModelKind::None: return "none";
    case ModelKind::Polynomial: return "polynomial";
    case ModelKind::MassCom: return "mass_com";
  }
  return "?";
}

ModelKind modelKindFromString(const std::string& s) {
  if (s == "none") return ModelKind::None;
  if (s == "polynomial") return ModelKind::Polynomial;
  if (s == "mass_com") return ModelKind::MassCom;
  throw std::invalid_argument("expected one of none, polynomial, mass_com, got '" + s + "'");
}

Wrench toBase(const Mat3& R, const Wrench& sensor) {
  Wrench w;
  w << R * sensor.head<3>(), R * sensor.tail<3>();
  return w;
}

Wrench toYawFree(const Wrench& base, double yaw) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  Wrench w;
  w << c * base[0] + s * base[1], -s * base[0] + c * base[1], base[2], c * base[3] + s * base[4],
      -s * base[3] + c * base[4], base[5];
  return w;
}

namespace {
Wrench fromYawFree(const Wrench& f, double yaw) { return toYawFree(f, -yaw); }

// Eq 5.1's basis alpha^i beta^k, on the normalised angles alpha / pi and beta / (pi / 2) (the same
// polynomial space, better conditioned).
template <class Out>
void basis(double alpha, double beta, int dr, int dp, Out&& out) {
  const double u = alpha / M_PI, v = beta / (0.5 * M_PI);
  double ui = 1;
  for (int i = 0; i <= dr; ++i, ui *= u) {
    double vk = 1;
    for (int k = 0; k <= dp; ++k, vk *= v) out[i * (dp + 1) + k] = ui * vk;
  }
}

Eigen::Matrix3d skew(const Vec3& v) {
  Eigen::Matrix3d S;
  S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return S;
}

void report(const std::vector<Sample>& samples, const Compensator& comp, FitReport& r) {
  r.samples = static_cast<int>(samples.size());
  std::array<double, 6> sum{};
  r.residual_max = {};
  for (const auto& s : samples) {
    const Wrench e = comp.compensate(s.reading, s.R);  // nothing touches: should be zero
    for (int j = 0; j < 6; ++j) {
      sum[static_cast<std::size_t>(j)] += e[j] * e[j];
      r.residual_max[static_cast<std::size_t>(j)] = std::max(r.residual_max[static_cast<std::size_t>(j)], std::abs(e[j]));
    }
  }
  for (std::size_t j = 0; j < 6; ++j) r.residual_rms[j] = std::sqrt(sum[j] / std::max<std::size_t>(1, samples.size()));
}
}  // namespace

std::vector<std::pair<double, double>> sampleGrid(int n_roll, int n_pitch) {
  if (n_roll < 2 || n_pitch < 2)
    throw std::invalid_argument("sample grid: expected at least 2 x 2, got " + std::to_string(n_roll) + " x " +
                                std::to_string(n_pitch));
  std::vector<std::pair<double, double>> g;
  for (int i = 0; i < n_roll; ++i)
    for (int k = 0; k < n_pitch; ++k)
      g.emplace_back(-M_PI + 2 * M_PI * i / (n_roll - 1), -0.5 * M_PI + M_PI * k / (n_pitch - 1));
  return g;
}

Calibration fitPolynomial(const std::vector<Sample>& samples, int degree_roll, int degree_pitch,
                          const std::string& end_effector) {
  if (degree_roll < 0 || degree_pitch < 0 || degree_roll > 8 || degree_pitch > 8)
    throw std::invalid_argument("polynomial degrees: expected 0..8, got " + std::to_string(degree_roll) + " and " +
                                std::to_string(degree_pitch));
  const int cols = (degree_roll + 1) * (degree_pitch + 1);
  const int n = static_cast<int>(samples.size());
  if (n < cols)
    throw std::invalid_argument("polynomial fit: expected at least " + std::to_string(cols) + " samples, got " +
                                std::to_string(n));
  Eigen::MatrixXd A(n, cols), B(n, 6);
  for (int s = 0; s < n; ++s) {
    const Vec3 rpy = kin::rpyFromRotation(samples[static_cast<std::size_t>(s)].R);
    basis(rpy[0], rpy[1], degree_roll, degree_pitch, A.row(s));
    B.row(s) = toYawFree(toBase(samples[static_cast<std::size_t>(s)].R, samples[static_cast<std::size_t>(s)].reading),
                         rpy[2])
                   .transpose();
  }
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const auto& sv = svd.singularValues();
  Calibration c;
  c.end_effector = end_effector;
  c.model = ModelKind::Polynomial;
  c.degree_roll = degree_roll;
  c.degree_pitch = degree_pitch;
  c.report.condition = sv[sv.size() - 1] > 0 ? sv[0] / sv[sv.size() - 1] : std::numeric_limits<double>::infinity();
  const Eigen::MatrixXd X = svd.solve(B);  // cols x 6
  c.coefficients.assign(6, std::vector<double>(static_cast<std::size_t>(cols)));
  for (int j = 0; j < 6; ++j)
    for (int i = 0; i < cols; ++i) c.coefficients[static_cast<std::size_t>(j)][static_cast<std::size_t>(i)] = X(i, j);
  report(samples, Compensator(c), c.report);
  return c;
}

Calibration fitMassCom(const std::vector<Sample>& samples, const std::string& end_effector) {
  const int n = static_cast<int>(samples.size());
  if (n < 4) throw std::invalid_argument("mass + CoM fit: expected at least 4 samples, got " + std::to_string(n));
  // Forces: f = W R^T (0, 0, -1) + b_f. Torques: t = (W c) x (R^T (0, 0, -1)) + b_t.
  Eigen::MatrixXd Af(3 * n, 4), At(3 * n, 6);
  Eigen::VectorXd bf(3 * n), bt(3 * n);
  for (int s = 0; s < n; ++s) {
    const auto& smp = samples[static_cast<std::size_t>(s)];
    const Vec3 down = smp.R.transpose() * Vec3(0, 0, -1);
    Af.block<3, 1>(3 * s, 0) = down;
    Af.block<3, 3>(3 * s, 1).setIdentity();
    bf.segment<3>(3 * s) = smp.reading.head<3>();
    At.block<3, 3>(3 * s, 0) = -skew(down);
    At.block<3, 3>(3 * s, 3).setIdentity();
    bt.segment<3>(3 * s) = smp.reading.tail<3>();
  }
  Eigen::JacobiSVD<Eigen::MatrixXd> sf(Af, Eigen::ComputeThinU | Eigen::ComputeThinV),
      st(At, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd xf = sf.solve(bf), xt = st.solve(bt);
  Calibration c;
  c.end_effector = end_effector;
  c.model = ModelKind::MassCom;
  c.weight_n = xf[0];
  const Vec3 wc = xt.head<3>();
  const Vec3 com = std::abs(c.weight_n) > 1e-9 ? Vec3(wc / c.weight_n) : Vec3::Zero();
  c.com_m = {com.x(), com.y(), com.z()};
  c.offset = {xf[1], xf[2], xf[3], xt[3], xt[4], xt[5]};
  const auto cond = [](const Eigen::JacobiSVD<Eigen::MatrixXd>& s) {
    const auto& v = s.singularValues();
    return v[v.size() - 1] > 0 ? v[0] / v[v.size() - 1] : std::numeric_limits<double>::infinity();
  };
  c.report.condition = std::max(cond(sf), cond(st));
  report(samples, Compensator(c), c.report);
  return c;
}

Compensator::Compensator(Calibration c) : c_(std::move(c)) {
  if (c_.model == ModelKind::Polynomial) {
    const std::size_t cols = static_cast<std::size_t>((c_.degree_roll + 1) * (c_.degree_pitch + 1));
    if (c_.coefficients.size() != 6)
      throw std::invalid_argument("calibration: expected 6 coefficient rows, got " + std::to_string(c_.coefficients.size()));
    for (std::size_t j = 0; j < 6; ++j)
      if (c_.coefficients[j].size() != cols)
        throw std::invalid_argument("calibration: coefficients[" + std::to_string(j) + "]: expected " +
                                    std::to_string(cols) + " values, got " + std::to_string(c_.coefficients[j].size()));
  }
}

Wrench Compensator::predictedError(const Mat3& R) const {
  switch (c_.model) {
    case ModelKind::None: return Wrench::Zero();
    case ModelKind::Polynomial: {
      const Vec3 rpy = kin::rpyFromRotation(R);
      double phi[81];
      basis(rpy[0], rpy[1], c_.degree_roll, c_.degree_pitch, phi);
      const int cols = (c_.degree_roll + 1) * (c_.degree_pitch + 1);
      Wrench f;
      for (std::size_t j = 0; j < 6; ++j) {
        double v = 0;
        for (int i = 0; i < cols; ++i) v += c_.coefficients[j][static_cast<std::size_t>(i)] * phi[i];
        f[static_cast<Eigen::Index>(j)] = v;
      }
      return fromYawFree(f, rpy[2]);  // Eq 5.5 (errata: blockdiag(Rz, Rz))
    }
    case ModelKind::MassCom: {
      const Vec3 g = c_.weight_n * (R.transpose() * Vec3(0, 0, -1));
      Wrench s;
      s.head<3>() = g + Vec3(c_.offset[0], c_.offset[1], c_.offset[2]);
      s.tail<3>() = Vec3(c_.com_m[0], c_.com_m[1], c_.com_m[2]).cross(g) + Vec3(c_.offset[3], c_.offset[4], c_.offset[5]);
      return toBase(R, s);
    }
  }
  return Wrench::Zero();
}

Wrench Compensator::compensate(const Wrench& raw, const Mat3& R) const {
  return toBase(R, raw - bias_) - predictedError(R);
}

void Compensator::rezero(const Wrench& mean_raw, const Mat3& R) {
  const Wrench residual = compensate(mean_raw, R);
  Wrench s;
  s << R.transpose() * residual.head<3>(), R.transpose() * residual.tail<3>();
  bias_ += s;
}

// --- YAML -------------------------------------------------------------------------------------
namespace {
struct CalibrationFile {
  std::string end_effector, model;
  int degree_roll = 4, degree_pitch = 4;
  std::vector<std::vector<double>> coefficients;
  double weight_n = 0;
  std::array<double, 3> com_m{};
  std::array<double, 6> offset{};
  std::array<double, 6> residual_rms{}, residual_max{};
  double condition = 0;
  int samples = 0;
  void read(config::Reader& r) {
    r.required("end_effector", end_effector);
    r.required("model", model);
    if (model == "polynomial") {
      r.required("degree_roll", degree_roll);
      r.required("degree_pitch", degree_pitch);
      r.required("coefficients", coefficients);
    } else if (model == "mass_com") {
      r.required("weight_n", weight_n);
      r.required("com_m", com_m);
      r.required("offset", offset);
    } else if (model != "none") {
      r.fail("model", "expected one of none, polynomial, mass_com, got '" + model + "'");
    }
    r.required("residual_rms", residual_rms);
    r.required("residual_max", residual_max);
    r.required("condition", condition);
    r.required("samples", samples);
  }
  config::Issues validate() const {
    config::Issues is;
    if (model == "polynomial") {
      config::requireThat(is, degree_roll >= 0 && degree_roll <= 8, "degree_roll",
                          "expected 0..8, got " + std::to_string(degree_roll));
      config::requireThat(is, degree_pitch >= 0 && degree_pitch <= 8, "degree_pitch",
                          "expected 0..8, got " + std::to_string(degree_pitch));
      const std::size_t cols = static_cast<std::size_t>((degree_roll + 1) * (degree_pitch + 1));
      config::requireThat(is, coefficients.size() == 6, "coefficients",
                          "expected 6 rows (Fx Fy Fz Tx Ty Tz), got " + std::to_string(coefficients.size()));
      for (std::size_t j = 0; j < coefficients.size(); ++j)
        config::requireThat(is, coefficients[j].size() == cols, "coefficients",
                            "row " + std::to_string(j) + ": expected " + std::to_string(cols) + " values, got " +
                                std::to_string(coefficients[j].size()));
    }
    return is;
  }
};

template <class C>
YAML::Node seq(const C& c) {
  YAML::Node n(YAML::NodeType::Sequence);
  for (const auto& v : c) n.push_back(v);
  n.SetStyle(YAML::EmitterStyle::Flow);
  return n;
}
}  // namespace

void writeCalibration(const Calibration& c, const std::string& file) {
  YAML::Node n;
  n["end_effector"] = c.end_effector;
  n["model"] = toString(c.model);
  if (c.model == ModelKind::Polynomial) {
    n["degree_roll"] = c.degree_roll;
    n["degree_pitch"] = c.degree_pitch;
    YAML::Node rows(YAML::NodeType::Sequence);
    for (const auto& r : c.coefficients) rows.push_back(seq(r));
    n["coefficients"] = rows;
  } else if (c.model == ModelKind::MassCom) {
    n["weight_n"] = c.weight_n;
    n["com_m"] = seq(c.com_m);
    n["offset"] = seq(c.offset);
  }
  n["residual_rms"] = seq(c.report.residual_rms);
  n["residual_max"] = seq(c.report.residual_max);
  n["condition"] = c.report.condition;
  n["samples"] = c.report.samples;
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << YAML::Comment("phri force calibration (polynomial: coefficients of (alpha/pi)^i (beta/(pi/2))^k, "
                       "column i*(degree_pitch+1)+k; rows Fx Fy Fz Tx Ty Tz)")
      << YAML::Newline << n;
  writeFileAtomically(file, std::string(out.c_str()) + "\n");
}

Calibration loadCalibration(const std::string& file) {
  const auto f = config::loadFile<CalibrationFile>(file);
  Calibration c;
  c.end_effector = f.end_effector;
  c.model = modelKindFromString(f.model);
  c.degree_roll = f.degree_roll;
  c.degree_pitch = f.degree_pitch;
  c.coefficients = f.coefficients;
  c.weight_n = f.weight_n;
  c.com_m = f.com_m;
  c.offset = f.offset;
  c.report.residual_rms = f.residual_rms;
  c.report.residual_max = f.residual_max;
  c.report.condition = f.condition;
  c.report.samples = f.samples;
  return c;
}

}  // namespace phri::force
