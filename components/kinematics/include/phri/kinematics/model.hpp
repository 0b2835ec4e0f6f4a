// Immutable serial-chain model (modified Denavit-Hartenberg, Craig's convention) built once
// from YAML, and the preallocated workspace the per-cycle functions use. Lengths in mm,
// angles in rad, as in the thesis (Table 3.1, Table 2.2).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace phri::kin {

constexpr int kMaxJoints = 12;
constexpr double kDeg = M_PI / 180.0;  // one degree in rad

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using JointVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxJoints, 1>;
using Jacobian = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxJoints>;
using PointJacobian = Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxJoints>;
// A task Jacobian: any subset of the six rows (section 3.3.3).
using TaskJacobian = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, kMaxJoints>;
using TaskVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1>;
using JointMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxJoints, kMaxJoints>;
using PseudoInverse = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxJoints, 6>;

struct DhParameters {
  double alpha_rad = 0;         // alpha_{i-1}
  double a_mm = 0;              // a_{i-1}
  double d_mm = 0;              // d_i
  double theta_offset_rad = 0;  // theta_i = q_i + offset
};

struct JointLimits {
  double min_rad = 0;
  double max_rad = 0;
  double max_velocity_rad_s = 0;
  double max_acceleration_rad_s2 = 0;
};

// Frame indices of the key points (frame 0 is the arm base, frame N the last joint's frame).
struct KeyFrames {
  int shoulder = 1;
  int elbow = 3;
  int wrist = 5;
  int hand = 7;
};

// A singular configuration family: the listed joints at the listed values, the others free
// (Table 3.5 for the LWA).
struct SingularityCondition {
  std::string name;
  std::vector<std::pair<int, double>> joints;  // (0-based joint index, value in rad)
};

// Robust pseudo-inverse settings. The SVD runs on W J, W scaling the linear rows by
// 1 / length_scale_mm so that mm rows and rad rows are comparable; for a full-rank J,
// (W J)+ W = J+ exactly, so the scale only shapes the damping near singularities.
struct PinvSettings {
  double length_scale_mm = 1000.0;
  double sigma_threshold = 0.05;  // damping starts when sigma_min(W J) falls below this
  double max_damping = 0.05;      // lambda at sigma_min = 0
  // Estimate sigma_min on the fast path too (one inverse iteration); off, it reports the threshold,
  // a proven lower bound. Not a robot parameter: a controller that never reads it turns it off.
  bool report_sigma_min = true;
};

// The S-R-S lengths for the closed-form IK (section 3.2), present when the chain has the
// structure of Table 3.1.
struct SrsLengths {
  double d1_mm = 0, d3_mm = 0, d5_mm = 0, d7_mm = 0;
};

class ChainModel {
 public:
  // Throws config::Error naming file, line and key on any problem.
  static ChainModel fromYamlFile(const std::string& file);
  static ChainModel fromYamlString(const std::string& text, const std::string& name = "<string>");

  int nq() const { return static_cast<int>(dh_.size()); }
  const std::string& name() const { return name_; }
  const std::vector<std::string>& jointNames() const { return joint_names_; }
  const std::vector<DhParameters>& dh() const { return dh_; }
  const std::vector<JointLimits>& limits() const { return limits_; }
  const KeyFrames& keyFrames() const { return key_; }
  const std::vector<SingularityCondition>& singularities() const { return singularities_; }
  const PinvSettings& pinv() const { return pinv_; }
  const std::optional<SrsLengths>& srs() const { return srs_; }

  // Precomputed per-joint constants for the forward kinematics.
  struct JointConstants {
    double ca = 1, sa = 0;  // cos, sin of alpha
    Vec3 pre_offset = Vec3::Zero();  // a along the previous x
    Vec3 z_offset = Vec3::Zero();    // RotX(alpha) * (0, 0, d)
    double theta_offset = 0;
  };
  const std::vector<JointConstants>& constants() const { return constants_; }

 private:
  friend struct ChainModelBuilder;
  std::string name_;
  std::vector<std::string> joint_names_;
  std::vector<DhParameters> dh_;
  std::vector<JointLimits> limits_;
  KeyFrames key_;
  std::vector<SingularityCondition> singularities_;
  PinvSettings pinv_;
  std::optional<SrsLengths> srs_;
  std::vector<JointConstants> constants_;
};

// Workspace for one model: every per-cycle function writes here, nothing allocates.
struct ChainData {
  explicit ChainData(const ChainModel& model);

  int nq = 0;
  std::array<Mat3, kMaxJoints + 1> R;  // orientation of frame i in the base frame
  std::array<Vec3, kMaxJoints + 1> p;  // origin of frame i in the base frame (mm)
  Jacobian J;                          // 6 x N at the hand point (Eq 3.50)
  PointJacobian J_elbow, J_wrist;      // 3 x N position Jacobians of E and W
};

}  // namespace phri::kin
