#include "phri/core/topics.hpp"

#include <cmath>
#include <stdexcept>

namespace phri::dds {
namespace {
using R = Reliability;
using D = Durability;

// The arm's 100 Hz chain has 3-period deadlines (30 ms): with 2 periods the slack beyond one period
// was 10 ms, and this project's 2-vCPU hosts stall every thread (steal time) for 5-11 ms several
// times in a 30 s run, so one such stall beside a late tick missed it (a fresh clone's CI run:
// 13 ms of lateness, no stall of 10 ms logged). 3 periods is also what the arm controller's
// joint-state gate tolerates before it stops commanding. cmd_vel (50 Hz) keeps 2 periods: 20 ms of slack.
const std::vector<TopicSpec> kTable = {
    {"joint_states", "sensor_msgs::msg::JointState", "phri-sim, arm driver",
     "phri-arm-control, phri-force-sensing, phri-base-control", 100, R::BestEffort, D::Volatile, 1, 3, 4,
     "control input: only the newest sample matters; a missed deadline stops the arm controller"},
    {"phri/arm/joint_velocity_command", "phri::msg::JointVelocityCommand", "phri-arm-control",
     "phri-sim, arm driver", 100, R::BestEffort, D::Volatile, 1, 3, 4,
     "actuator command: a missed deadline makes the drives brake at their acceleration limit"},
    {"phri/arm/hand_twist", "phri::msg::HandTwistCommand", "phri-supervisor, phri-sim (a scenario without a supervisor)", "phri-arm-control", 50,
     R::Reliable, D::Volatile, 1, 0, 0,
     "task command; staleness is judged by its own timeout_s, so no DDS deadline"},
    {"phri/arm/mode", "phri::msg::ArmModeRequest", "phri-supervisor, phri calibrate, phri-sim (a scenario without a supervisor)", "phri-arm-control",
     0, R::Reliable, D::TransientLocal, 1, 0, 0,
     "mode changes are rare and must not be missed; a late-joining controller gets the last one"},
    {"phri/arm/target", "phri::msg::TargetCommand", "phri-supervisor", "phri-arm-control", 30, R::Reliable,
     D::Volatile, 1, 0, 0,
     "moving target of target tracking; staleness is judged by its own timeout_s (stale: the arm comes to rest)"},
    {"phri/arm/status", "phri::msg::ArmStatus", "phri-arm-control", "phri-base-control, phri-supervisor, phri-sim (to start), monitors", 10,
     R::Reliable, D::Volatile, 1, 3, 0, "status for the supervisor's rules and for monitoring"},
    {"phri/perception/arm_obstacles", "phri::msg::ObstacleArray", "phri-perception, phri-sim",
     "phri-arm-control", 30, R::BestEffort, D::Volatile, 1, 5, 0,
     "newest obstacle set only; a missed deadline is reported (obstacles kept until their timeout)"},
    {"phri/perception/tracked_object", "phri::msg::TrackedObject", "phri-perception, phri-sim",
     "phri-supervisor (track_grasp_drop: it aims the arm's target)", 30, R::BestEffort, D::Volatile, 1, 5, 0,
     "target for track-and-grasp; newest only"},
    {"phri/perception/person", "phri::msg::TrackedObject", "phri-perception", "phri-supervisor", 30, R::BestEffort,
     D::Volatile, 1, 5, 0, "the person's track (a red T-shirt, Fig 6.17-G); newest only"},
    {"phri/perception/neck_command", "phri::msg::NeckJoints", "phri-perception", "phri-sim, neck driver", 30,
     R::BestEffort, D::Volatile, 1, 5, 0, "look_at: pan and tilt, speed-limited by the sender; newest only"},
    {"phri/perception/neck_state", "phri::msg::NeckJoints", "phri-sim, neck driver", "phri-perception", 30,
     R::BestEffort, D::Volatile, 1, 5, 0, "the neck's measured angles: where the cameras look, for every frame"},
    {"phri/perception/left/image_raw", "sensor_msgs::msg::Image", "phri-perception", "monitors (ROS 2 image viewers)", 0,
     R::Reliable, D::Volatile, 1, 0, 0,
     "the left camera's raw image at perception's monitor_images_hz (off by default); no controller reads it", true},
    {"phri/perception/left/camera_info", "sensor_msgs::msg::CameraInfo", "phri-perception", "monitors (ROS 2 image viewers)", 0,
     R::Reliable, D::Volatile, 1, 0, 0, "the left camera's calibration and rectification, with each left image", true},
    {"phri/perception/right/image_raw", "sensor_msgs::msg::Image", "phri-perception", "monitors (ROS 2 image viewers)", 0,
     R::Reliable, D::Volatile, 1, 0, 0, "the right camera's raw image, with the left one", true},
    {"phri/perception/right/camera_info", "sensor_msgs::msg::CameraInfo", "phri-perception", "monitors (ROS 2 image viewers)", 0,
     R::Reliable, D::Volatile, 1, 0, 0, "the right camera's calibration and rectification (P: -fx baseline in m)", true},
    {"phri/perception/status", "phri::msg::PerceptionStatus", "phri-perception", "phri-supervisor, monitors", 2,
     R::Reliable, D::Volatile, 1, 3, 0, "frames processed, skipped and why, latency: nothing lost silently"},
    {"phri/gripper/command", "phri::msg::GripperCommand", "phri-supervisor", "phri-sim, phri-bh8-driver", 0,
     R::Reliable, D::Volatile, 4, 0, 0,
     "events: open, close, stop, spread; volatile, so a restarted hand does not replay a grasp"},
    {"phri/gripper/state", "phri::msg::GripperState", "phri-sim, phri-bh8-driver", "phri-supervisor, recorders", 30,
     R::BestEffort, D::Volatile, 1, 5, 0, "fingers, strain, stall and grasp; newest only"},
    {"force/raw", "geometry_msgs::msg::WrenchStamped", "phri-sim, phri-ft-driver",
     "phri-force-sensing", 100, R::BestEffort, D::Volatile, 1, 2, 3,
     "sensor stream; a stale stream zeroes the admittance output"},
    {"force/compensated", "geometry_msgs::msg::WrenchStamped", "phri-force-sensing",
     "phri-supervisor, recorders", 100, R::BestEffort, D::Volatile, 1, 2, 0,
     "compensated wrench in the arm base frame, for the supervisor's rules"},
    {"phri/force/twist", "geometry_msgs::msg::TwistStamped", "phri-force-sensing", "phri-arm-control",
     100, R::BestEffort, D::Volatile, 1, 2, 0,
     "admittance output (mm/s, rad/s, arm base frame); missing it means zero force-derived motion"},
    {"phri/force/status", "phri::msg::ForceSensingStatus", "phri-force-sensing", "phri-supervisor", 10,
     R::Reliable, D::Volatile, 1, 3, 0, "calibration, saturation and counters"},
    {"phri/force/zero_bias", "phri::msg::ZeroBiasRequest", "phri-supervisor, phri CLI",
     "phri-force-sensing", 0, R::Reliable, D::Volatile, 4, 0, 0, "request; must not be lost"},
    {"cmd_vel", "geometry_msgs::msg::Twist", "phri-base-control", "phri-sim, phri-wheel-driver", 50,
     R::BestEffort, D::Volatile, 1, 2, 3,
     "platform velocity command (m/s, rad/s as in ROS); a missed deadline stops the platform"},
    {"odom_pose", "geometry_msgs::msg::PoseStamped", "phri-sim, phri-wheel-driver", "phri-base-control, phri-sim (sim.base_device: external)", 50,
     R::BestEffort, D::Volatile, 1, 2, 0, "odometry, stamped when measured; newest only"},
    {"scan", "sensor_msgs::msg::LaserScan", "phri-sim, phri-urg-driver", "phri-base-control", 10,
     R::BestEffort, D::Volatile, 1, 2, 0, "URG-04LX ranges; a stale scan stops the platform"},
    {"phri/base/decoupling_twist", "geometry_msgs::msg::TwistStamped", "phri-base-control",
     "phri-arm-control", 50, R::BestEffort, D::Volatile, 1, 2, 0,
     "hand twist caused by the platform (Eq 6.21), subtracted by the arm controller"},
    {"phri/base/ves_state", "phri::msg::VesState", "phri-base-control", "phri-supervisor, phri-force-sensing, phri-sim (to start)", 50,
     R::BestEffort, D::Volatile, 1, 3, 0, "VES state for the speech rules (Eq 6.27-6.28)"},
    {"phri/supervisor/speech", "phri::msg::SpeechRequest", "phri-supervisor", "phri-speech", 0,
     R::Reliable, D::Volatile, 8, 0, 0, "utterances are queued, never dropped"},
    {"phri/speech/utterance", "phri::msg::SpeechUtterance", "phri-speech", "phri-sim (the person hears it), recorders",
     0, R::Reliable, D::Volatile, 16, 0, 0, "every utterance with its time and the VES values that caused it"},
    {"phri/supervisor/task_request", "phri::msg::TaskRequest", "phri task, operators, phri-sim (grasp scenarios)", "phri-supervisor",
     0, R::Reliable, D::Volatile, 8, 0, 0, "requests are answered on task_status; a stale one must not start a task"},
    {"phri/supervisor/task_status", "phri::msg::TaskStatus", "phri-supervisor", "phri CLI, monitors", 1,
     R::Reliable, D::TransientLocal, 1, 0, 0, "late joiners see the current task state"},
    {"phri/safety/estop", "phri::msg::EmergencyStop", "phri estop, phri-supervisor, any component",
     "phri-arm-control, phri-base-control, phri-sim, phri-supervisor", 0, R::Reliable, D::TransientLocal, 4, 0, 0,
     "latched: late joiners get each writer's last event; the newest raise against the newest reset"},
    {"phri/health", "phri::msg::ComponentHealth", "every component", "monitors, phri-supervisor", 1,
     R::Reliable, D::TransientLocal, 1, 3, 3,
     "keyed by component; deadline and liveliness tell which component went silent"},
    {"sim/ground_truth", "phri::msg::GroundTruth", "phri-sim", "tests, recorders (never controllers)",
     100, R::BestEffort, D::Volatile, 1, 0, 0, "exact world state for tests and rendering"},
    {"sim/ft_truth", "geometry_msgs::msg::WrenchStamped", "phri-sim (sim.ft_device: external)", "phri-ft-emulator", 100,
     R::BestEffort, D::Volatile, 1, 0, 0, "the wrist sensor's reading an F/T emulator serves in place of the person's pull (never controllers)"},
    {"sim/hand_object", "phri::msg::HandObject", "phri-sim (sim.hand_device: external)", "phri-bh8-emulator", 30,
     R::BestEffort, D::Volatile, 1, 0, 0, "the object between the fingers a hand emulator closes on (never controllers)"},
    {"sim/laser_truth", "sensor_msgs::msg::LaserScan", "phri-sim (sim.laser_device: external)", "phri-urg-emulator", 10,
     R::BestEffort, D::Volatile, 1, 0, 0, "the ray cast a laser emulator serves in place of the room (never controllers)"},
    {"sim/faults", "phri::msg::SimFault", "phri-sim", "tests, recorders, monitors", 0, R::Reliable,
     D::Volatile, 0, 0, 0, "every fault is kept (KEEP_ALL): nothing is lost silently"},
};
}  // namespace

const std::vector<TopicSpec>& topicTable() { return kTable; }

const TopicSpec& topicSpec(std::string_view name) {
  for (const auto& t : kTable)
    if (t.name == name) return t;
  throw std::invalid_argument("unknown topic '" + std::string(name) + "'");
}

ResolvedQos resolveQos(const TopicSpec& spec, double rate_hz) {
  if (!std::isfinite(rate_hz) || rate_hz < 0)
    throw std::invalid_argument("topic '" + std::string(spec.name) +
                                "': rate must be a finite non-negative number");
  const double rate = rate_hz > 0 ? rate_hz : spec.rate_hz;
  ResolvedQos q;
  q.reliability = spec.reliability;
  q.durability = spec.durability;
  q.history_depth = spec.history_depth;
  q.large_samples = spec.large_samples;
  if (rate > 0) {
    q.deadline_s = spec.deadline_periods / rate;
    q.lease_s = spec.lease_periods / rate;
  }
  return q;
}

std::string wireName(std::string_view name) { return "rt/" + std::string(name); }

std::string wireTypeName(std::string_view idl_type) {
  const auto cut = idl_type.rfind("::");
  if (cut == std::string_view::npos) return std::string(idl_type) + "_";
  return std::string(idl_type.substr(0, cut)) + "::dds_::" + std::string(idl_type.substr(cut + 2)) + "_";
}

const char* toString(Reliability r) { return r == Reliability::Reliable ? "reliable" : "best_effort"; }
const char* toString(Durability d) { return d == Durability::Volatile ? "volatile" : "transient_local"; }

}  // namespace phri::dds
