#include "phri/kinematics/model.hpp"

#include "phri/core/config.hpp"

#include <cmath>

namespace phri::kin {
namespace {

struct JointYaml {
  std::string name;
  std::array<double, 4> dh{};          // alpha_{i-1} deg, a_{i-1} mm, d_i mm, theta offset deg
  std::array<double, 2> position_deg{};
  double max_velocity_deg_s = 0;
  double max_acceleration_deg_s2 = 0;
  void read(config::Reader& r) {
    r.required("name", name);
    r.required("dh", dh);
    r.required("position_deg", position_deg);
    r.required("max_velocity_deg_s", max_velocity_deg_s);
    r.required("max_acceleration_deg_s2", max_acceleration_deg_s2);
  }
  config::Issues validate() const {
    config::Issues is;
    config::requireThat(is, !name.empty(), "name", "must not be empty");
    // An arm a robot file can describe: links up to 10 m, angles within a turn, limits within two.
    // Beyond that a value is a typo, and the kinematics and plots lose their precision.
    config::requireThat(is, std::abs(dh[0]) <= 360 && std::abs(dh[3]) <= 360 && std::abs(dh[1]) <= 1e4 &&
                                std::abs(dh[2]) <= 1e4,
                        "dh", "expected angles in [-360, 360] deg and lengths in [-10000, 10000] mm, got [" +
                                  config::formatNumber(dh[0]) + ", " + config::formatNumber(dh[1]) + ", " +
                                  config::formatNumber(dh[2]) + ", " + config::formatNumber(dh[3]) + "]");
    config::requireThat(is, std::abs(position_deg[0]) <= 720 && std::abs(position_deg[1]) <= 720, "position_deg",
                        "expected values in [-720, 720], got [" + config::formatNumber(position_deg[0]) + ", " +
                            config::formatNumber(position_deg[1]) + "]");
    config::requireThat(is, position_deg[0] < position_deg[1], "position_deg",
                        "expected min < max, got min " + config::formatNumber(position_deg[0]) + " >= max " +
                            config::formatNumber(position_deg[1]));
    config::requireThat(is, max_velocity_deg_s > 0 && max_velocity_deg_s <= 3600, "max_velocity_deg_s",
                        "expected a value in (0, 3600], got " + config::formatNumber(max_velocity_deg_s));
    config::requireThat(is, max_acceleration_deg_s2 > 0 && max_acceleration_deg_s2 <= 1e5, "max_acceleration_deg_s2",
                        "expected a value in (0, 100000], got " + config::formatNumber(max_acceleration_deg_s2));
    return is;
  }
};

struct KeyFramesYaml {
  int shoulder = 1, elbow = 3, wrist = 5, hand = 7;
  void read(config::Reader& r) {
    r.required("shoulder", shoulder);
    r.required("elbow", elbow);
    r.required("wrist", wrist);
    r.required("hand", hand);
  }
};

struct SingularJointYaml {
  int joint = 0;   // 1-based, as in the thesis
  double deg = 0;
  void read(config::Reader& r) {
    r.required("joint", joint);
    r.required("deg", deg);
  }
};

struct SingularityYaml {
  std::string name;
  std::vector<SingularJointYaml> joints;
  void read(config::Reader& r) {
    r.required("name", name);
    r.required("joints", joints);
  }
};

struct PinvYaml {
  double length_scale_mm = 1000.0;
  double sigma_threshold = 0.05;
  double max_damping = 0.05;
  void read(config::Reader& r) {
    r.optional("length_scale_mm", length_scale_mm);
    r.optional("sigma_threshold", sigma_threshold);
    r.optional("max_damping", max_damping);
  }
  config::Issues validate() const {
    config::Issues is;
    config::requireThat(is, length_scale_mm > 0, "length_scale_mm", "expected > 0, got " + config::formatNumber(length_scale_mm));
    config::requireThat(is, sigma_threshold > 0, "sigma_threshold", "expected > 0, got " + config::formatNumber(sigma_threshold));
    config::requireThat(is, max_damping >= 0, "max_damping", "expected >= 0, got " + config::formatNumber(max_damping));
    return is;
  }
};

struct RobotYaml {
  std::string name;
  std::vector<JointYaml> joints;
  KeyFramesYaml key_frames;
  std::vector<SingularityYaml> singularities;
  PinvYaml pseudo_inverse;
  void read(config::Reader& r) {
    r.required("name", name);
    r.required("joints", joints);
    r.required("key_frames", key_frames);
    r.optional("singularities", singularities);
    r.optional("pseudo_inverse", pseudo_inverse);
  }
  config::Issues validate() const {
    config::Issues is;
    const int n = static_cast<int>(joints.size());
    config::requireThat(is, n >= 1 && n <= kMaxJoints, "joints",
                        "expected 1 to " + std::to_string(kMaxJoints) + " joints, got " + std::to_string(n));
    const std::pair<const char*, int> keys[] = {{"shoulder", key_frames.shoulder}, {"elbow", key_frames.elbow},
                                                {"wrist", key_frames.wrist}, {"hand", key_frames.hand}};
    int previous = -1;
    for (const auto& [key, frame] : keys) {
      config::requireThat(is, frame >= 0 && frame <= n, std::string("key_frames.") + key,
                          "expected a frame index in [0, " + std::to_string(n) + "], got " + std::to_string(frame));
      config::requireThat(is, frame >= previous, std::string("key_frames.") + key,
                          "key frames must be ordered shoulder <= elbow <= wrist <= hand");
      previous = frame;
    }
    for (std::size_t s = 0; s < singularities.size(); ++s)
      for (std::size_t j = 0; j < singularities[s].joints.size(); ++j) {
        const int joint = singularities[s].joints[j].joint;
        config::requireThat(is, joint >= 1 && joint <= n,
                            "singularities[" + std::to_string(s) + "].joints[" + std::to_string(j) + "].joint",
                            "expected a joint number in [1, " + std::to_string(n) + "], got " + std::to_string(joint));
      }
    return is;
  }
};

bool near(double a, double b) { return std::abs(a - b) < 1e-9; }
}  // namespace

struct ChainModelBuilder {
  static ChainModel build(const RobotYaml& y) {
    ChainModel m;
    m.name_ = y.name;
    for (const auto& j : y.joints) {
      m.joint_names_.push_back(j.name);
      DhParameters dh{j.dh[0] * kDeg, j.dh[1], j.dh[2], j.dh[3] * kDeg};
      m.dh_.push_back(dh);
      m.limits_.push_back({j.position_deg[0] * kDeg, j.position_deg[1] * kDeg, j.max_velocity_deg_s * kDeg,
                           j.max_acceleration_deg_s2 * kDeg});
      ChainModel::JointConstants c;
      c.ca = std::cos(dh.alpha_rad);
      c.sa = std::sin(dh.alpha_rad);
      c.pre_offset = Vec3(dh.a_mm, 0, 0);
      c.z_offset = Vec3(0, -c.sa * dh.d_mm, c.ca * dh.d_mm);
      c.theta_offset = dh.theta_offset_rad;
      m.constants_.push_back(c);
    }
    m.key_ = {y.key_frames.shoulder, y.key_frames.elbow, y.key_frames.wrist, y.key_frames.hand};
    for (const auto& s : y.singularities) {
      SingularityCondition c{s.name, {}};
      for (const auto& j : s.joints) c.joints.emplace_back(j.joint - 1, j.deg * kDeg);
      m.singularities_.push_back(c);
    }
    m.pinv_ = {y.pseudo_inverse.length_scale_mm, y.pseudo_inverse.sigma_threshold, y.pseudo_inverse.max_damping};
    // The closed-form IK needs Table 3.1's structure: 7 joints, alternating +-90 deg twists,
    // no link offsets a, no theta offsets, d only at joints 1, 3, 5, 7, key frames 1/3/5/7.
    static const double alphas[7] = {90, 90, -90, 90, -90, 90, -90};
    bool srs = m.nq() == 7 && m.key_.shoulder == 1 && m.key_.elbow == 3 && m.key_.wrist == 5 && m.key_.hand == 7;
    for (int i = 0; srs && i < 7; ++i) {
      const auto& dh = m.dh_[static_cast<std::size_t>(i)];
      srs = near(dh.alpha_rad, alphas[i] * kDeg) && near(dh.a_mm, 0) && near(dh.theta_offset_rad, 0) &&
            (i % 2 == 0 ? dh.d_mm > 0 : near(dh.d_mm, 0));
    }
    if (srs) m.srs_ = SrsLengths{m.dh_[0].d_mm, m.dh_[2].d_mm, m.dh_[4].d_mm, m.dh_[6].d_mm};
    return m;
  }
};

ChainModel ChainModel::fromYamlFile(const std::string& file) {
  return ChainModelBuilder::build(config::loadFile<RobotYaml>(file));
}

ChainModel ChainModel::fromYamlString(const std::string& text, const std::string& name) {
  return ChainModelBuilder::build(config::loadString<RobotYaml>(text, name));
}

ChainData::ChainData(const ChainModel& model)
    : nq(model.nq()), J(6, model.nq()), J_elbow(3, model.nq()), J_wrist(3, model.nq()) {
  for (auto& r : R) r.setIdentity();
  for (auto& v : p) v.setZero();
  J.setZero();
  J_elbow.setZero();
  J_wrist.setZero();
}

}  // namespace phri::kin
