#include "kdl_chain.hpp"

#include <kdl/frames.hpp>

namespace phri::kin::testing {
KDL::Chain toKdl(const ChainModel& model) {
  KDL::Chain chain;
  const auto& dh = model.dh();
  auto pre = [&](std::size_t i) {
    return KDL::Frame(KDL::Rotation::RotX(dh[i].alpha_rad)) * KDL::Frame(KDL::Vector(dh[i].a_mm, 0, 0));
  };
  chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::None), pre(0)));
  for (std::size_t i = 0; i < dh.size(); ++i) {
    KDL::Frame tip = KDL::Frame(KDL::Rotation::RotZ(dh[i].theta_offset_rad)) *
                     KDL::Frame(KDL::Vector(0, 0, dh[i].d_mm));
    if (i + 1 < dh.size()) tip = tip * pre(i + 1);
    chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotZ), tip));
  }
  return chain;
}
}  // namespace phri::kin::testing
