// Orientation compensation of a wrist force/torque sensor (chapter 5): the error of each of the six
// components as a function of roll alpha and pitch beta, calibrated from readings taken with no
// external load, subtracted at run time in the arm base frame (Eq 5.1-5.5, errata). Beside it the
// usual alternative, a tool mass + centre-of-mass + offset model (as ROS control_toolbox's gravity
// compensation), fitted to the same samples.
#pragma once

#include "phri/core/config.hpp"
#include "phri/force_sensing/model_kind.hpp"
#include "phri/kinematics/model.hpp"

#include <string>
#include <vector>

namespace phri::force {

using Wrench = Eigen::Matrix<double, 6, 1>;  // N, N.m
using kin::Mat3;
using kin::Vec3;

const char* toString(ModelKind k);
ModelKind modelKindFromString(const std::string& s);  // throws std::invalid_argument

// One calibration sample: the sensor's rotation (sensor frame to arm base) and the mean reading
// (sensor frame) with nothing touching the end effector.
struct Sample {
  Mat3 R = Mat3::Identity();
  Wrench reading = Wrench::Zero();
};

struct FitReport {
  std::array<double, 6> residual_rms{}, residual_max{};  // per component, N and N.m
  double condition = 0;  // of the regression matrix (largest / smallest singular value)
  int samples = 0;
};

// The calibration: what a YAML file holds.
struct Calibration {
  std::string end_effector;
  ModelKind model = ModelKind::Polynomial;
  int degree_roll = 6, degree_pitch = 4;  // 4 x 4 is Eq 5.1's; roll spans a full turn (docs)
  // Polynomial: 6 rows (Fx Fy Fz Tx Ty Tz) of (degree_roll+1)(degree_pitch+1) coefficients,
  // column index i * (degree_pitch + 1) + k for alpha^i beta^k (Eq 5.1).
  std::vector<std::vector<double>> coefficients;
  // Mass + CoM: the weight in N, its lever arm (m), and the offsets in the sensor frame.
  double weight_n = 0;
  std::array<double, 3> com_m{};
  std::array<double, 6> offset{};
  FitReport report;
};

// Least-squares fits; throw std::invalid_argument when the samples cannot determine the model
// ("expected at least N samples, got M").
Calibration fitPolynomial(const std::vector<Sample>& samples, int degree_roll, int degree_pitch,
                          const std::string& end_effector);
Calibration fitMassCom(const std::vector<Sample>& samples, const std::string& end_effector);

// The standard sample orientations: an n_roll x n_pitch grid, alpha over [-pi, pi], beta over
// [-pi/2, pi/2]; the errata's 5 x 5 grid is the minimum for degree 4.
std::vector<std::pair<double, double>> sampleGrid(int n_roll, int n_pitch);

// YAML round trip (strict): write, and load with file:line: key errors.
void writeCalibration(const Calibration& c, const std::string& file);  // atomically (temp + rename)
Calibration loadCalibration(const std::string& file);

// Run time: raw sensor-frame reading + the sensor's rotation -> compensated wrench in the arm base
// frame. No allocation.
class Compensator {
 public:
  explicit Compensator(Calibration c);
  // The orientation error the model predicts, in the arm base frame.
  Wrench predictedError(const Mat3& R) const;
  Wrench compensate(const Wrench& raw, const Mat3& R) const;
  // Re-zeroing: with nothing touching, the mean of `raw` readings at R becomes the new zero
  // (a sensor-frame bias on top of the calibration, for drift).
  void rezero(const Wrench& mean_raw, const Mat3& R);
  const Wrench& bias() const { return bias_; }
  const Calibration& calibration() const { return c_; }

 private:
  Calibration c_;
  Wrench bias_ = Wrench::Zero();
};

// The wrench in the yaw-free frame F (Eq 5.5 inverted): blockdiag(Rz(-gamma)) of the base-frame one.
Wrench toYawFree(const Wrench& base, double yaw);
Wrench toBase(const Mat3& R, const Wrench& sensor);

}  // namespace phri::force
