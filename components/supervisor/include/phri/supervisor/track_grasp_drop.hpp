// The track-grasp-drop task (section 4.5, Fig 4.9) as a state machine over what the supervisor
// hears: the tracked object, the hand (phri/arm/status) and the gripper's state. Each step says the
// arm's target (target tracking) and, once per change, the gripper's command. Pure: the supervisor
// process puts it on the topics. Arm base frame, mm, s.
//
// open     the hand opens while the arm approaches the object (aiming lead_s ahead of it: the arm's
//          proportional tracking lags a moving target by v / gain);
// approach the hand within tolerance_mm of the handle for confirm_s, open: close;
// close    the fingers stall on the handle (the grasp): lift; they close on nothing or time out:
//          open and approach again (attempts in all);
// lift     to the grasp point + lift_mm up; carry to above the goal; lower the handle (its offset to
//          the hand as tracked at the grasp) to the goal;
// release  open; the fingers open: retreat lift_mm up; done.
// Fails when the object is lost (unseen lost_timeout_s before the grasp), dropped while carried,
// the hand's state is missing, or the task takes longer than timeout_s.
#pragma once

#include <array>
#include <optional>
#include <string>

namespace phri::supervisor {

using Point3 = std::array<double, 3>;
double distance(const Point3& a, const Point3& b);
std::string formatMm(double v);  // "12.3 mm", for the tasks' details
// Why a grasping task fails or does not start (the same words from every task and the process).
inline constexpr const char* kHandStateMissing = "the arm's status is missing (phri/arm/status): where the hand is is unknown";
inline constexpr const char* kGripperStateMissing = "the gripper's state is missing (phri/gripper/state)";

struct TrackGraspDropParams {
  double tolerance_mm = 20;
  double confirm_s = 0.2;
  double lead_s = 0.5;
  double close_timeout_s = 2.5;
  int attempts = 3;
  double lift_mm = 100;
  Point3 goal_mm{};
  double goal_tolerance_mm = 15;   // lift, carry, retreat: the next step from this close
  double place_tolerance_mm = 5;   // lower: the hand opens this close to where the handle is at the goal
  double lost_timeout_s = 1.0;
  double timeout_s = 90;
  double velocity_filter_s = 0.3;  // the object's velocity estimate (for the lead): low-pass time constant
};

enum class GraspStep { Open, Approach, Close, Lift, Carry, Lower, Release, Retreat, Done, Failed };
const char* toString(GraspStep s);

enum class GripperOrder { None, Open, Close, Stop };

struct GraspInput {
  double t_s = 0;
  bool hand_valid = false;  // the arm's status is fresh
  Point3 hand_mm{};
  bool object_seen = false;  // a fresh track this step
  Point3 handle_mm{};
  bool gripper_valid = false;  // its state is fresh
  bool grasped = false;
  bool fingers_open = false;   // every finger near 0
  bool fingers_moving = false;
};

struct GraspOutput {
  std::optional<Point3> target_mm;  // none: the arm holds (no target to send)
  GripperOrder gripper = GripperOrder::None;  // a new command this step
  GraspStep step = GraspStep::Open;
  bool step_changed = false;
  std::string detail;         // why it failed, or what happened
  double grasp_error_mm = -1;  // hand to handle when the fingers closed on it
};

class TrackGraspDrop {
 public:
  explicit TrackGraspDrop(const TrackGraspDropParams& p) : p_(p) {}
  // The first output: open the hand (no target yet).
  const GraspOutput& start(double t_s);
  const GraspOutput& step(const GraspInput& in);
  GraspStep current() const { return out_.step; }
  int attempt() const { return attempt_; }

 private:
  void go(GraspStep s, double t, std::string detail = "");
  void fail(double t, std::string why);
  bool reached(const GraspInput& in, const Point3& target) const;

  TrackGraspDropParams p_;
  GraspOutput out_;
  double started_s_ = 0, step_since_s_ = 0, within_since_s_ = -1, last_seen_s_ = -1e9;
  int attempt_ = 0;
  bool have_object_ = false;
  Point3 handle_{}, velocity_{}, grasp_point_{}, drop_{};  // drop_: the hand's goal that puts the handle at goal_mm
  double handle_t_ = 0;
};

}  // namespace phri::supervisor
