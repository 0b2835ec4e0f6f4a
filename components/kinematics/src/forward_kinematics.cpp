// Forward kinematics of the DH chain, the hand Jacobian and the key points' Jacobians (chapter 3,
// Eq 3.1-3.20), and task-row selection.
#include "phri/kinematics/kinematics.hpp"
#include "phri/kinematics/multiversion.hpp"
#include "phri/kinematics/sin_cos.hpp"

#include <cmath>

namespace phri::kin {

int taskRows(std::uint8_t mask) {
  int n = 0;
  for (int i = 0; i < 6; ++i) n += (mask >> i) & 1;
  return n;
}

double wrapAngle(double a) {
  a = std::remainder(a, 2.0 * M_PI);
  return a <= -M_PI ? a + 2.0 * M_PI : a;
}

PHRI_MULTIVERSION void forwardKinematics(const ChainModel& model, ChainData& d, const JointVector& q) {
  const auto& cs = model.constants();
  const int n = model.nq();
  double th[kMaxJoints], sin_th[kMaxJoints], cos_th[kMaxJoints];
  for (int i = 0; i < n; ++i) th[i] = q[i] + cs[static_cast<std::size_t>(i)].theta_offset;
  sinCos(th, sin_th, cos_th, n);  // all joints at once, before the chain of products
  for (int i = 0; i < n; ++i) {
    const auto& c = cs[static_cast<std::size_t>(i)];
    const double ct = cos_th[i], st = sin_th[i];
    const Mat3& Rp = d.R[static_cast<std::size_t>(i)];
    // RotX(alpha) * RotZ(theta), written out.
    Mat3 A;
    A << ct, -st, 0, c.ca * st, c.ca * ct, -c.sa, c.sa * st, c.sa * ct, c.ca;
    d.R[static_cast<std::size_t>(i) + 1].noalias() = Rp * A;
    d.p[static_cast<std::size_t>(i) + 1].noalias() = d.p[static_cast<std::size_t>(i)] + Rp * (c.pre_offset + c.z_offset);
  }
}

PHRI_MULTIVERSION void computeJacobian(const ChainModel& model, ChainData& d) {
  const int hand_frame = model.keyFrames().hand;
  const Vec3& ph = d.p[static_cast<std::size_t>(hand_frame)];
  for (int j = 0; j < model.nq(); ++j) {
    if (j + 1 > hand_frame) {
      d.J.col(j).setZero();
      continue;
    }
    const auto k = static_cast<std::size_t>(j) + 1;
    const Vec3 z = d.R[k].col(2);
    d.J.col(j).head<3>() = z.cross(ph - d.p[k]);
    d.J.col(j).tail<3>() = z;
  }
}

void pointJacobian(const ChainModel& model, const ChainData& d, int frame, const Vec3& point, PointJacobian& out) {
  for (int j = 0; j < model.nq(); ++j) {
    // Joint j+1 rotates frame j+1 and everything after it.
    if (j + 1 > frame) {
      out.col(j).setZero();
      continue;
    }
    const auto k = static_cast<std::size_t>(j) + 1;
    out.col(j) = d.R[k].col(2).cross(point - d.p[k]);
  }
}

PHRI_MULTIVERSION void computeKeyPointJacobians(const ChainModel& model, ChainData& d) {
  const auto& kf = model.keyFrames();
  pointJacobian(model, d, kf.elbow, d.p[static_cast<std::size_t>(kf.elbow)], d.J_elbow);
  pointJacobian(model, d, kf.wrist, d.p[static_cast<std::size_t>(kf.wrist)], d.J_wrist);
}

void selectRows(const Jacobian& J, std::uint8_t mask, TaskJacobian& out) {
  out.resize(taskRows(mask), J.cols());
  int r = 0;
  for (int i = 0; i < 6; ++i)
    if (mask & (1u << i)) out.row(r++) = J.row(i);
}

double fullStretchMm(const ChainModel& model) {
  ChainData d(model);
  forwardKinematics(model, d, JointVector::Zero(model.nq()));
  return (elbow(model, d) - shoulder(model, d)).norm() + (wrist(model, d) - elbow(model, d)).norm();
}

}  // namespace phri::kin
