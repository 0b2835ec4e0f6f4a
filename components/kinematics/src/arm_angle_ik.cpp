// Closed-form inverse kinematics of the 7-DOF S-R-S arm by its arm angle psi (the elbow's angle on
// the circle it can sweep with the hand fixed), with the three branch signs.
#include "phri/kinematics/kinematics.hpp"

#include <cmath>
#include <limits>

namespace phri::kin {

const char* toString(IkStatus s) {
  switch (s) {
    case IkStatus::Ok: return "ok";
    case IkStatus::NotSrsChain: return "closed-form IK needs the S-R-S 7-DOF structure of Table 3.1";
    case IkStatus::Unreachable: return "pose unreachable: shoulder-wrist distance outside [|D3-D5|, D3+D5]";
    case IkStatus::WristOnVerticalThroughShoulder:
      return "wrist on the vertical through the shoulder: the arm angle psi is undefined";
    case IkStatus::ArmStretched: return "arm stretched (theta4 = 0): the elbow circle degenerates to a point";
    case IkStatus::BadInput: return "non-finite pose or psi";
  }
  return "unknown";
}

IkBranch branchOf(const JointVector& q) {
  return {q[1] > 0 ? 1 : -1, q[3] > 0 ? 1 : -1, q[5] > 0 ? 1 : -1};
}

namespace {
constexpr double kDegenerate = 1e-9;
// sqrt(D3^2 - L_SC^2) carries ~1e-5 mm of rounding at full stretch.
constexpr double kStretched = 1e-6;

struct ElbowCircle {
  Vec3 S, W, C, u, v;
  double radius = 0, cos_theta4 = 0;
};

IkStatus elbowCircle(const SrsLengths& L, const Vec3& S, const Vec3& W, ElbowCircle& c) {
  c.S = S;
  c.W = W;
  const Vec3 sw = W - S;
  const double lsw = sw.norm();
  const double d3 = L.d3_mm, d5 = L.d5_mm;
  const double tol = 1e-9 * (d3 + d5);
  if (lsw > d3 + d5 + tol || lsw < std::abs(d3 - d5) - tol || lsw < tol) return IkStatus::Unreachable;
  c.cos_theta4 = std::clamp((lsw * lsw - d3 * d3 - d5 * d5) / (2 * d3 * d5), -1.0, 1.0);  // Eq 3.22
  const double lsc = (d3 * d3 + lsw * lsw - d5 * d5) / (2 * lsw);                       // Eq 3.24
  c.C = S + sw * (lsc / lsw);                                                            // Eq 3.25 (errata)
  c.radius = std::sqrt(std::max(0.0, d3 * d3 - lsc * lsc));                              // Eq 3.26
  const Vec3 u = sw.cross(Vec3::UnitZ());                                                // Eq 3.27
  if (u.norm() < kDegenerate * lsw) return IkStatus::WristOnVerticalThroughShoulder;
  c.u = u.normalized();
  c.v = c.u.cross(sw).normalized();                                                      // Eq 3.28 (errata)
  return IkStatus::Ok;
}
}  // namespace

IkStatus inverseKinematics(const ChainModel& model, const Vec3& hand_mm, const Mat3& R7, double psi,
                           const IkBranch& branch, JointVector& q) {
  if (!model.srs()) return IkStatus::NotSrsChain;
  if (!hand_mm.allFinite() || !R7.allFinite() || !std::isfinite(psi)) return IkStatus::BadInput;
  const SrsLengths& L = *model.srs();
  const Vec3 S(0, -L.d1_mm, 0);
  const Vec3 W = hand_mm - L.d7_mm * R7.col(2);  // Eq 3.20
  ElbowCircle c;
  if (auto st = elbowCircle(L, S, W, c); st != IkStatus::Ok) return st;
  if (c.radius < kStretched * L.d3_mm) return IkStatus::ArmStretched;
  const double theta4 = branch.theta4 * std::acos(c.cos_theta4);
  const Vec3 E = c.C + c.radius * (c.u * std::cos(psi) - c.v * std::sin(psi));  // Eq 3.29
  // Frame 4 (Eq 3.30-3.32); the axis of joint 4 flips with the sign of theta4.
  Vec3 z4 = (W - E).cross(E - S).normalized();
  if (branch.theta4 > 0) z4 = -z4;
  const Vec3 y4 = (W - E).normalized();
  const Vec3 x4 = y4.cross(z4);
  Mat3 R04;
  R04.col(0) = x4;
  R04.col(1) = y4;
  R04.col(2) = z4;
  // 3R4 = RotX(90 deg) RotZ(theta4).
  const double c4 = std::cos(theta4), s4 = std::sin(theta4);
  Mat3 R34;
  R34 << c4, -s4, 0, 0, 0, -1, s4, c4, 0;
  const Mat3 R03 = R04 * R34.transpose();  // Eq 3.33
  q.resize(7);
  // Eq 3.35-3.39, with either sign of theta2.
  {
    const double r23 = R03(1, 2);
    const double s2 = branch.theta2 * std::sqrt(std::max(0.0, 1 - r23 * r23));
    q[1] = std::atan2(s2, -r23);
    if (std::abs(s2) > kDegenerate) {
      q[0] = std::atan2(-R03(2, 2) / s2, -R03(0, 2) / s2);
      q[2] = std::atan2(R03(1, 1) / s2, -R03(1, 0) / s2);
    } else {
      const double c2 = -r23 >= 0 ? 1.0 : -1.0;
      q[0] = 0;
      q[2] = std::atan2(R03(2, 0), c2 * R03(0, 0));
    }
  }
  q[3] = theta4;
  // Eq 3.40-3.46, with either sign of theta6.
  {
    const Mat3 R47 = R04.transpose() * R7;
    const double r23 = R47(1, 2);
    const double s6 = branch.theta6 * std::sqrt(std::max(0.0, 1 - r23 * r23));
    q[5] = std::atan2(s6, r23);
    if (std::abs(s6) > kDegenerate) {
      q[4] = std::atan2(R47(2, 2) / s6, -R47(0, 2) / s6);
      q[6] = std::atan2(-R47(1, 1) / s6, R47(1, 0) / s6);
    } else {
      const double c6 = r23 >= 0 ? 1.0 : -1.0;
      q[4] = 0;
      q[6] = std::atan2(-R47(2, 0), c6 * R47(0, 0));
    }
  }
  for (int i = 0; i < 7; ++i) q[i] = wrapAngle(q[i]);
  return q.allFinite() ? IkStatus::Ok : IkStatus::BadInput;
}

IkStatus armAngle(const ChainModel& model, const ChainData& d, double& psi) {
  if (!model.srs()) return IkStatus::NotSrsChain;
  const SrsLengths& L = *model.srs();
  ElbowCircle c;
  if (auto st = elbowCircle(L, shoulder(model, d), wrist(model, d), c); st != IkStatus::Ok) return st;
  if (c.radius < kStretched * L.d3_mm) return IkStatus::ArmStretched;
  const Vec3 e = elbow(model, d) - c.C;
  psi = std::atan2(-e.dot(c.v), e.dot(c.u));
  return IkStatus::Ok;
}

}  // namespace phri::kin
