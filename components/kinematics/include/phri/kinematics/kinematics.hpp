// Loop math over (ChainModel, ChainData): free functions, no allocation (tested).
#pragma once

#include "phri/kinematics/model.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include <cstdint>

namespace phri::kin {

// Bits of a task mask: which rows of [vx vy vz wx wy wz] are controlled.
enum TaskAxis : std::uint8_t {
  kVx = 0x01, kVy = 0x02, kVz = 0x04, kWx = 0x08, kWy = 0x10, kWz = 0x20,
  kLinear = 0x07, kAngular = 0x38, kAll6 = 0x3F,
};
int taskRows(std::uint8_t mask);

// Frames 0..N from q (size N). Must precede the Jacobian functions.
void forwardKinematics(const ChainModel& model, ChainData& data, const JointVector& q);
// data.J at the hand point, after forwardKinematics.
void computeJacobian(const ChainModel& model, ChainData& data);
// data.J_elbow and data.J_wrist (exact point Jacobians), after forwardKinematics.
void computeKeyPointJacobians(const ChainModel& model, ChainData& data);
// Position Jacobian of a point (base frame, mm) rigidly attached to frame `frame`.
void pointJacobian(const ChainModel& model, const ChainData& data, int frame, const Vec3& point,
                   PointJacobian& out);
// Rows of J selected by `mask`, in order.
void selectRows(const Jacobian& J, std::uint8_t mask, TaskJacobian& out);

// The largest shoulder-wrist distance, |SE| + |EW| (the link lengths; constant in every
// configuration). Allocates a workspace: call at set-up.
double fullStretchMm(const ChainModel& model);

inline const Vec3& shoulder(const ChainModel& m, const ChainData& d) { return d.p[static_cast<std::size_t>(m.keyFrames().shoulder)]; }
inline const Vec3& elbow(const ChainModel& m, const ChainData& d) { return d.p[static_cast<std::size_t>(m.keyFrames().elbow)]; }
inline const Vec3& wrist(const ChainModel& m, const ChainData& d) { return d.p[static_cast<std::size_t>(m.keyFrames().wrist)]; }
inline const Vec3& hand(const ChainModel& m, const ChainData& d) { return d.p[static_cast<std::size_t>(m.keyFrames().hand)]; }
inline const Mat3& handRotation(const ChainModel& m, const ChainData& d) { return d.R[static_cast<std::size_t>(m.keyFrames().hand)]; }

// Preallocated workspace for task Jacobians of up to 6 rows and kMaxJoints columns.
struct PinvWorkspace {
  explicit PinvWorkspace(int nq);
  using TaskSquare = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6>;
  TaskJacobian WJ;
  TaskSquare A;
  double L[6][6] = {};  // Cholesky factor (fast path)
  double L_inv[6] = {};  // 1 / its diagonal
  TaskJacobian X;
  Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1> v;  // warm start of the inverse iteration
  Eigen::SelfAdjointEigenSolver<TaskSquare> eig;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> eig6;
  Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1> ev;
  TaskSquare V;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxJoints, 6> WJtV;
  // One redundant joint (m = n - 1) on the fast path: the nullspace projector is n n^T for this
  // unit vector (nullity_one); its users may take the product with n instead of the matrix.
  bool nullity_one = false;
  JointVector null_vector;
};

struct PinvResult {
  double sigma_min = 0;
  double sigma_max = 0;
  double damping = 0;   // lambda; 0 away from singularities (exact Moore-Penrose)
  int rank = 0;         // singular values above 1e-12 * sigma_max
  double mu = 0;        // sqrt(det((W J)(W J)^T)) (W's units); 0 at a singularity
};

// J+ (Eq 3.52) robustly, for the rows of `mask` (as selectRows orders them): exact Moore-Penrose
// while sigma_min(W J) >= threshold, damped least squares below it with
// lambda^2 = (1 - (sigma_min/threshold)^2) * max_damping^2; and the nullspace projector
// N = I - J+ J (Eq 3.54) from the same decomposition. Away from singularities (decided exactly by a
// Cholesky of (W J)(W J)^T - threshold^2 I) the Cholesky of (W J)(W J)^T gives J+; near them an
// eigen-decomposition gives the damped one. Singular values reported are of W J: sigma_min accurate
// to ~1e-8 * sigma_max (use an SVD for sigma_min near 0); sigma_max an estimate on the fast path.
PinvResult pseudoInverse(const TaskJacobian& J, std::uint8_t mask, const PinvSettings& settings,
                         PinvWorkspace& ws, PseudoInverse& J_pinv, JointMatrix& nullspace);

// Gradient of log(mu) of the task rows, from the last pseudoInverse() on `ws` (same mask): reuses
// its factorisation, O(N). log(mu) does not depend on the length scale, and near a singularity the
// damped inverse keeps it bounded. Used by singularity avoidance.
void logManipulabilityGradient(const ChainModel& model, const ChainData& data, const PinvWorkspace& ws,
                               std::uint8_t mask, const PinvSettings& settings, JointVector& grad);

// mu = sqrt(det(J J^T)) (Eq 4.9) of the rows in `mask`, after forwardKinematics + computeJacobian.
double manipulability(const ChainData& data, std::uint8_t mask);
// Exact gradient: d mu / d q_i = mu * tr(J+ dJ/dq_i), with dJ/dq_i in closed form.
// Returns mu; grad is zero where J J^T is singular.
double manipulabilityGradient(const ChainModel& model, const ChainData& data, std::uint8_t mask,
                              JointVector& grad);

// Closed-form IK of the S-R-S arm with the arm-plane angle psi (sections 3.2.2-3.2.6, errata).
enum class IkStatus { Ok, NotSrsChain, Unreachable, WristOnVerticalThroughShoulder, ArmStretched, BadInput };
const char* toString(IkStatus s);

// Signs of theta2, theta4, theta6 (the thesis's branch is all -1).
struct IkBranch {
  int theta2 = -1, theta4 = -1, theta6 = -1;
};
IkBranch branchOf(const JointVector& q);

// The rotation vector (angle * axis, angle in [0, pi]) of a rotation matrix.
Vec3 rotationLog(const Mat3& R);
// R = Rz(yaw) Ry(pitch) Rx(roll) (Eq 3.4's fixed angles).
Mat3 rotationFromRpy(double roll, double pitch, double yaw);
Vec3 rpyFromRotation(const Mat3& R);  // (roll, pitch, yaw)

IkStatus inverseKinematics(const ChainModel& model, const Vec3& hand_mm, const Mat3& hand_rotation, double psi,
                           const IkBranch& branch, JointVector& q);
// psi of the configuration in `data` (after forwardKinematics).
IkStatus armAngle(const ChainModel& model, const ChainData& data, double& psi);

// Wraps an angle to (-pi, pi].
double wrapAngle(double a);

}  // namespace phri::kin
