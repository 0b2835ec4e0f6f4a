// The arm controller of chapter 4: a velocity task in the Jacobian's range, joint-limit,
// singularity and obstacle avoidance in its nullspace, and the joint limits as a hard final stage.
//   ArmController ctl(model, params);      // preallocates everything
//   const ArmCommand& cmd = ctl.step(input, dt);
// No allocation in step() (tested); every command is finite or the arm holds.
#pragma once

#include "phri/arm_control/joint_limit_avoidance.hpp"
#include "phri/arm_control/nearest_feasible_point.hpp"
#include "phri/arm_control/params.hpp"
#include "phri/kinematics/kinematics.hpp"

#include <array>
#include <cstdint>
#include <limits>
#include <string>

namespace phri::arm {


struct Obstacle {
  Vec3 position_mm = Vec3::Zero();
  double radius_mm = 0;
};

// Obstacle points by column in single precision, padded to whole packets of the best kernel with
// far points that pull nothing, so the distance kernel runs on aligned packets.
// How long the drives keep a command before they brake when no newer one comes: the arm command's
// DDS deadline in periods (core/topics.cpp; phri-arm-control refuses to start if the two differ).
// The hard stage's braking bound counts this hold, so a lost command cannot carry a joint past its limit.
constexpr double kCommandHoldPeriods = 3.0;
constexpr int kObstacleAlignment = 16;  // floats: the widest packet
struct ObstacleColumns {
  static constexpr float kFarAway_mm = 1e7f;
  void assign(const std::array<Obstacle, kMaxObstacles>& obstacles, int count);
  alignas(64) std::array<float, kMaxObstacles> x_mm{}, y_mm{}, z_mm{}, radius_mm{};
  int count = 0;   // real points
  int padded = 0;  // count rounded up to whole packets
};

// One link part: the segment a + t (b - a), t in [0, 1]; a point when b == a.
struct LinkPart {
  Vec3 a = Vec3::Zero(), b = Vec3::Zero();
};

// Every obstacle's pull on each link part, summed (Eq 4.25, 4.32 with the errata's exact
// gradient): per obstacle, t = its closest point on the part, e = obstacle - closest point,
// d = |e|, gap = d - radius, c = K_r1 / ((1 + e^((gap - K_off) / K_r2)) max(K_off + gap, 1)^2 d);
// then on_a = sum c (1 - t) e and on_b = sum c t e, so grad xi = J_a^T on_a + J_b^T on_b. No pull
// out of range (modifier below 1e-17) or on the skeleton (d = 0). The controller's parts are the
// segments SE, EW, WH and the points E, W.
constexpr int kLinkParts = 5;
struct PartPull {
  Vec3 on_a = Vec3::Zero(), on_b = Vec3::Zero();
  double nearest_gap_mm = 0;  // smallest gap (inf without obstacles)
};
// The clearance stage's candidates: for each segment on (S-E, E-W, W-H), every column point's gap
// |closest - o| - r - link in single precision, and a bit per point whose gap is below the
// influence distance. Both kernels do the same float operations in the same order (no FMA): the
// same gaps, the same bits.
struct SegmentInputs {
  float ax[3], ay[3], az[3], bx[3], by[3], bz[3], inv_l2[3];
  float link_mm, influence_mm;
  bool on[3];
};
struct SegmentGaps {
  static constexpr int kWords = kMaxObstacles / 64;
  alignas(64) std::array<std::array<float, kMaxObstacles>, 3> gap_mm;
  std::array<std::array<std::uint64_t, kWords>, 3> within;
};
// Portable: Eigen's float packets (SSE2, NEON). Avx2: 8 lanes with FMA, where the CPU has them.
enum class ObstacleKernel : std::uint8_t { Portable, Avx2 };
ObstacleKernel bestObstacleKernel();  // what this CPU runs best, decided once
bool obstacleKernelAvailable(ObstacleKernel kernel);
int obstacleKernelLanes(ObstacleKernel kernel);
const char* toString(ObstacleKernel kernel);
void obstaclePulls(const std::array<LinkPart, kLinkParts>& parts, const ObstacleParams& params,
                   const ObstacleColumns& obstacles, std::array<PartPull, kLinkParts>& out,
                   ObstacleKernel kernel = bestObstacleKernel());
void segmentGaps(const SegmentInputs& in, const ObstacleColumns& obstacles, SegmentGaps& out,
                 ObstacleKernel kernel = bestObstacleKernel());

struct ArmInput {
  JointVector q;                 // measured joint positions, rad
  Mode mode = Mode::Hold;
  Twist hand_twist = Twist::Zero();
  std::uint8_t axis_mask = 0;    // kin::TaskAxis bits of the controlled components
  bool task_fresh = true;        // false: the task command timed out -> decelerate to rest
  Twist force_twist = Twist::Zero();       // added (admittance, chapter 5)
  Twist decoupling_twist = Twist::Zero();  // subtracted (platform motion, Eq 6.21)
  Vec3 target_mm = Vec3::Zero();
  JointVector joint_target;
  std::array<Obstacle, kMaxObstacles> obstacles{};
  int obstacle_count = 0;
};

enum class StepStatus : std::uint8_t { Ok, Infeasible, Held, BadInput };
const char* toString(StepStatus s);

// What the clearance stage did (ClearanceParams): nothing within range, the command already kept
// clearance, a nullspace correction kept it with the task whole, the task yielded (its components
// that reduced clearance were changed), or not even that sufficed within the joint limits and the
// arm moves away as fast as they allow.
enum class ClearanceOutcome : std::uint8_t { Inactive, Met, Nullspace, TaskYield, Unmet };
const char* toString(ClearanceOutcome c);

struct ArmCommand {
  JointVector qdot;               // rad/s, within every limit
  StepStatus status = StepStatus::Held;
  double scale = 1;               // direction-preserving scale applied to the task (1: met)
  // The share of the platform's motion it may keep (1: all): `scale` where the platform's motion is
  // what the arm could not cancel (the decoupling twist is faster than the hand's commanded velocity
  // and not along it: the platform drags the hand), 1 where the arm lags a hand that leads.
  double platform_scale = 1;
  double nullspace_scale = 1;     // fraction of the avoidance behaviours kept within the limits
  double manipulability = 0;
  double nearest_obstacle_mm = 0; // skeleton distance minus radius (inf without obstacles)
  double max_clip_rad_s = 0;      // largest change the hard stage made to the desired qdot
  bool clipped = false;           // the hard stage changed the command
  ClearanceOutcome clearance = ClearanceOutcome::Inactive;
  int clearance_rows = 0;         // segment-obstacle pairs constrained this step (and the reach row)
  bool reach_limited = false;     // the reach row was active (the arm near its stretch limit)
  // The person leads the hand beyond the arm's reach, over the floor (the task scaled at the reach
  // limit, the pull within 60 deg of horizontal): they out-walk the robot, and must be told.
  bool beyond_reach = false;
  int obstacle_rows = 0;          // of clearance_rows, those for obstacles
  double min_link_gap_mm = 0;     // smallest surface gap the clearance stage saw (inf: none in range)
};

// Whether a step followed its task: false when it yielded the task to an obstacle (not to the arm's
// reach alone: that is a person leading faster than the arm reaches) or rejected its input. A
// platform must not drive on from an arm that does not follow (phri-base-control, the mobile runner).
inline bool followedTask(const ArmCommand& c) {
  const bool obstacle_yield =
      c.obstacle_rows > 0 && (c.clearance == ClearanceOutcome::TaskYield || c.clearance == ClearanceOutcome::Unmet);
  return !obstacle_yield && c.status != StepStatus::BadInput;
}

// Behaviour bits for status reporting (same values as the IDL's BEHAVIOUR_*).
std::uint32_t activeBehaviours(const ControllerParams& p);

// Whether the drives' measured velocities are one of the last commands sent (recent[0..count)), each
// joint within one acceleration step (max_acceleration * dt). A measured sample is often a command
// or two behind when it crosses ours on the wire; matching none means the drives did something
// else (they braked on a late command), and the controller must count from what they do.
bool drivesFollowRecentCommands(const kin::ChainModel& model, const JointVector& measured_qdot,
                                const JointVector* recent, std::size_t count, double dt);

// Where drives braking on their own at their acceleration limits from measured_qdot are horizon_s
// later (at rest at the latest). Sent as the first command after such braking with horizon = the
// sample's age + one period, it is within one acceleration step of the drives whenever in that
// period it arrives, so that resuming never asks for more than the limit.
JointVector brakingContinuation(const kin::ChainModel& model, const JointVector& measured_qdot, double horizon_s);

class ArmController {
 public:
  ArmController(const kin::ChainModel& model, const ControllerParams& params);

  const ArmCommand& step(const ArmInput& input, double dt);
  // Restart from rest (the task restarts too); or, after a stale joint state of gap_s seconds,
  // resume from the measured joint velocities (the drives may still be moving) with the task going on.
  void reset();
  void resume(const JointVector& measured_qdot, double gap_s);
  // A live loop whose step came extra_s later (or earlier, if negative) than the dt it last passed:
  // the drives held the last command that much longer, so the task's reference pose moves on with
  // the last commanded twist over extra_s. Without it every skipped tick of a live loop would shift
  // the rest of the hand's path by one period's motion.
  void advanceReference(double extra_s);
  const kin::ChainModel& model() const { return model_; }
  const ControllerParams& params() const { return params_; }
  const kin::ChainData& data() const { return data_; }
  const JointVector& previousCommand() const { return prev_qdot_; }
  // The obstacle kernel (bestObstacleKernel() by default); an unavailable one falls back to portable.
  void setObstacleKernel(ObstacleKernel kernel) { kernel_ = obstacleKernelAvailable(kernel) ? kernel : ObstacleKernel::Portable; }
  ObstacleKernel obstacleKernel() const { return kernel_; }
  long clearanceSolverSteps() const { return qp_ws_.steps; }  // the clearance stage's dual steps so far

 private:
  void desiredTwist(const ArmInput& in, Twist& v, std::uint8_t& mask) const;
  void addScaledNullspace(const JointVector& gradient, double k_max, double k_rate, double sign);
  void flushNullspace();
  template <int N>
  void flushNullspace();
  void obstacleGradients(const ArmInput& in, double dt);
  struct LinkJacobians {  // a link part's end-point Jacobians, and whether the part avoids obstacles
    const kin::PointJacobian* ja;
    const kin::PointJacobian* jb;
    bool on;
  };
  template <int N>  // inlined into obstacleGradients' copies (AVX2 and FMA where the CPU has them)
  __attribute__((always_inline)) inline void projectObstaclePulls(const LinkJacobians (&parts)[kLinkParts], const std::array<PartPull, kLinkParts>& pulls,
                            double dt);
  void hardStage(const JointVector& q, double dt);
  struct ClearanceCandidate {
    double gap = std::numeric_limits<double>::infinity();
    int index = -1;  // in the input's obstacles
  };
  void nearestToSegment(const ArmInput& in, const Vec3& a, const Vec3& ab, double inv_l2,
                        std::array<ClearanceCandidate, 4>& near);
  void nearestFromGaps(int segment, std::array<ClearanceCandidate, 4>& near) const;
  void keepNearest(double gap, int index, std::array<ClearanceCandidate, 4>& near) const;
  void clearanceStage(const ArmInput& in, bool task_mode, double dt);
  int clearanceRows(const ArmInput& in, double dt);
  int reachRow(int row);
  NearestPointResult nullspaceCorrection(int rows, int box_from);  // qp_'s rows; the box's from box_from
  NearestPointResult nullspaceInterval(int rows, int box_from);  // nullspaceCorrection for a one-dimensional nullspace
  bool boxCannotMeetARow(int rows) const;  // of qp_'s first rows
  void clearanceRow(const kin::PointJacobian& Ja, const kin::PointJacobian& Jb, double t, const Vec3& n, int row);
  void limitReference(const Vec3& p, const kin::Mat3& R);
  void trackingCorrection(const Twist& v, std::uint8_t mask, Mode mode, double dt, Twist& v_out);

  const kin::ChainModel& model_;
  ControllerParams params_;
  kin::PinvSettings pinv_;
  double track_trace_min_ = 3;  // trace(ref R^T) below it: the reference is too far turned
  double track_sin_max_ = 0, track_cos_max_ = 1;  // of tracking_max_error_rad
  double length_scale_mm_ = 1;  // W's: mu in mm units is mu_W times it per linear task row
  int n_;
  kin::ChainData data_;
  kin::PinvWorkspace ws_;
  kin::TaskJacobian J_task_;
  kin::PseudoInverse J_pinv_;
  kin::JointMatrix N_;
  kin::PointJacobian J_hand_lin_, J_shoulder_;
  bool shoulder_jacobian_ = false;  // J_shoulder_ is this step's (computed once, by whoever needs it first)
  const kin::PointJacobian& shoulderJacobian();
  JointVector qdot_, qdot_null_, prev_qdot_, grad_, tmp_;
  // The pose the commanded twist integrates to (reset on a mode or mask change, or a stale task).
  Vec3 ref_position_ = Vec3::Zero();
  kin::Mat3 ref_rotation_ = kin::Mat3::Identity();
  bool ref_valid_ = false;
  Twist last_v_ = Twist::Zero();
  Mode ref_mode_ = Mode::Hold;
  std::uint8_t ref_mask_ = 0;
  std::array<JointVector, 5> obstacle_grad_, obstacle_grad_filtered_;
  JointArray jl_center_, jl_inv_range_, jl_d_;  // Eq 4.5's normalisation
  JointArray limit_max_, limit_min_, limit_acc_, limit_inv_acc_;
  ObstacleColumns columns_;
  ObstacleKernel kernel_ = bestObstacleKernel();
  static constexpr int kQueue = 7;                 // joint limits, singularity, five link parts
  kin::JointMatrix G_, NG_;                        // queued behaviour gradients, projected at once
  Eigen::Array<double, 1, kQueue> gain_, inv_rate_;  // sign k_max and 1 / k_rate per queued behaviour
  int behaviours_ = 0;
  int first_obstacle_ = -1;  // the queue's first obstacle column (-1: none queued)
  // The clearance stage: the box the hard stage allows, the rows, the solver's workspace.
  JointArray box_lo_, box_hi_;
  alignas(64) Eigen::Array<float, kMaxObstacles, 1> seg_gap_;  // the unpacked path's gaps, one segment at a time
  SegmentGaps segment_gaps_;  // the packed path's, all segments at once
  std::array<double, 3> segment_gap_{};  // the soft stage's nearest skeleton gap per segment, this step
  bool segment_gap_valid_ = false;
  NearestPointProblem qp_, qp_null_;
  double reach_max_mm_ = 0;  // ReachParams: max_fraction of the full stretch
  NearestPointWorkspace qp_ws_;
  JointVector qp_x_, qp_x0_;
  kin::PointJacobian J_part_;
  struct TrackedPoint {  // a constrained obstacle point, alpha-beta filtered (ClearanceParams::filter_time_s)
    Vec3 position_mm = Vec3::Zero();
    Vec3 velocity_mm_s = Vec3::Zero();
    bool valid = false;
  };
  // Per segment, this step's and the last step's (double-buffered: only the valid flags are reset).
  std::array<std::array<std::array<TrackedPoint, 4>, 3>, 2> tracked_{};
  int tracked_current_ = 0;  // tracked_[tracked_current_]: the last step's points
  void forgetTracked() {
    for (auto& seg : tracked_[static_cast<std::size_t>(tracked_current_)])
      for (auto& tp : seg) tp.valid = false;
  }
  struct RowCandidate {  // an obstacle point a row is built for: the segment's closest point to it
    Vec3 e, n, velocity_mm_s;
    double t, d, radius_mm;
    int segment;
  };
  std::array<RowCandidate, 12> row_candidates_;  // 3 segments x up to 4 points
  JointVector last_q_;
  bool has_q_ = false;
  ArmCommand cmd_;
};

// Sanity of an incoming input: finite, right sizes, obstacle radii >= 0, twist within absurd bounds.
// Returns nullptr when good, else the name of the offending field.
const char* checkInput(const ArmInput& in, int nq, const TaskParams& task);

}  // namespace phri::arm
