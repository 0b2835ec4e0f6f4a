// phri-sim's BH8 and the object it grasps (scenario `grasp:`), for the arm and the platform stages.
#pragma once

#include "arm_player.hpp"

#include "phri/core/estop_watch.hpp"
#include "phri/core/msg_time.hpp"
#include "phri/sim/world.hpp"
#include "phri/sim/bh8.hpp"

#include <phri_msgs/gripperPubSubTypes.h>
#include <phri_msgs/perceptionPubSubTypes.h>
#include <phri_msgs/simPubSubTypes.h>

#include <mutex>
#include <optional>
#include <vector>

namespace phri::sim_process {

// The object to grasp and the BH8 (scenario `grasp:`): the object is where the stage says (an arm
// scenario's moves on task.target's path, a mobile one's rests where platform.objects puts it) until
// the hand grasps it, then with the hand; opened, the hand leaves it where it is. The hand obeys
// phri/gripper/command (nothing during an emergency stop: the fingers halt where they are and wait
// for a new command after the reset) and reports phri/gripper/state; the object is published on
// phri/perception/tracked_object as perception would (ground truth), in the arm base frame. An external hand
// (sim.hand_device: external): its driver obeys the commands and reports the state; phri-sim
// publishes the object between the fingers on sim/hand_object for the hand's emulator, and holds
// the object while the driver says grasped.
class GraspStage {
 public:
  // seen: phri-perception sees the object (sim.task_object_from: images): phri-sim does not
  // publish it on tracked_object, only in the truth the cameras are rendered from.
  GraspStage(ProcessContext& ctx, const scenario::GraspSpec& g, double period_s, bool external, bool seen = false)
      : logger_(ctx.logger),
        g_(g),
        hand_(g.gripper),
        period_s_(period_s),
        estop_(ctx.participant, "phri-sim (the gripper)") {
    if (!seen) object_msg_writer_.emplace(ctx.participant, "phri/perception/tracked_object");
    if (external) {
      hand_object_.emplace(ctx.participant, "sim/hand_object");
      measured_.emplace(ctx.participant, "phri/gripper/state", 0, [this](const phri::msg::GripperState& m) {
        std::lock_guard<std::mutex> lock(mutex_);
        driver_grasped_ = m.grasped();
      });
    } else {
      command_.emplace(ctx.participant, "phri/gripper/command", 0, [this](const phri::msg::GripperCommand& m) { onCommand(m); });
      state_.emplace(ctx.participant, "phri/gripper/state");
    }
  }

  bool held() const { return held_; }
  const kin::Vec3& object() const { return object_; }

  // The object in sim/ground_truth as the cameras see it: `cls` ("target", "handle"), a capsule of
  // the grasp's diameter along `half_axis` (the stage's frame; zero: a sphere), in the arm base frame.
  // Its class only when phri-perception is to see it (else the truth's tracked_object and
  // perception's would both be published).
  void fillTruth(phri::msg::GroundTruth& gt, const char* cls, const kin::Vec3& half_axis) const {
    const kin::Vec3 c = inBase(object_), a = inBase(object_ + half_axis) - c;
    gt.object_base_mm().x(c.x()), gt.object_base_mm().y(c.y()), gt.object_base_mm().z(c.z());
    gt.object_half_axis_mm().x(a.x()), gt.object_half_axis_mm().y(a.y()), gt.object_half_axis_mm().z(a.z());
    gt.object_radius_mm(0.5 * g_.object_diameter_mm);
    gt.object_class(object_msg_writer_ ? "" : cls);
  }
  std::string summary() const {
    if (grasped_at_ < 0) return "the object was not grasped";
    return fmt::format("the object grasped at t = {:.2f} s ({:.1f} mm from the hand), {}", grasped_at_, grasp_error_mm_,
                       released_at_ >= 0 ? fmt::format("released at t = {:.2f} s", released_at_) : std::string("still held"));
  }

  // One loop tick at scenario time t. `hand` and `free_object` (where the object is while nobody has
  // held it yet) in the stage's frame: the arm base frame of an arm scenario, the world of a mobile
  // one (`platform`: the platform's pose there, for the handle phri-sim publishes in the arm base
  // frame, and the arm base's height).
  void step(double t, const kin::Vec3& hand, const kin::Vec3& free_object, bool publish_due, const sim::Pose2* platform = nullptr,
            double arm_base_height_mm = 0) {
    platform_ = platform, arm_base_height_mm_ = arm_base_height_mm;
    if (held_) object_ = hand + hold_offset_;
    else if (released_at_ < 0) object_ = free_object;
    // The handle is between the fingers while held or when the hand is close enough.
    const bool between = held_ || (hand - object_).norm() <= g_.capture_mm;
    if (measured_) {  // an external hand: grasped when its driver says so
      bool grasped;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        grasped = driver_grasped_;
      }
      between_ = between;
      hold(grasped, hand, t);
      if (publish_due) publish();
      return;
    }
    // Commands, in arrival order; none while the emergency stop holds.
    std::vector<phri::msg::GripperCommand> cmds;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      cmds.swap(pending_);
    }
    const bool latched = estop_.latched();
    if (latched != halted_)
      logger_->warn("emergency stop {} at t = {:.3f} s: the fingers {}", latched ? "latched" : "released", t,
                    latched ? "halt where they are" : "wait for a new command");
    halted_ = latched;
    if (latched) {
      hand_.halt();
    } else {
      for (const auto& c : cmds) {
        last_action_ = c.action(), last_seq_ = c.sequence_number();
        switch (c.action()) {
          case phri::msg::GRIPPER_STOP: hand_.command(sim::GripperAction::Stop); break;
          case phri::msg::GRIPPER_OPEN: hand_.command(sim::GripperAction::Open); break;
          case phri::msg::GRIPPER_CLOSE: hand_.command(sim::GripperAction::Close); break;
          case phri::msg::GRIPPER_SPREAD: hand_.command(sim::GripperAction::Spread, c.spread_rad()); break;
        }
      }
    }
    hand_.step(period_s_, between ? std::optional<double>(g_.object_diameter_mm) : std::nullopt);
    hold(hand_.state().grasped, hand, t);
    if (publish_due) publish();
  }

 private:
  void hold(bool grasped, const kin::Vec3& hand, double t) {
    if (grasped && !held_) {
      held_ = true;
      hold_offset_ = object_ - hand;
      grasp_error_mm_ = hold_offset_.norm();
      grasped_at_ = t;
      logger_->info("the hand grasped the object at t = {:.3f} s, {:.1f} mm from the hand", t, grasp_error_mm_);
    } else if (held_ && !grasped) {
      held_ = false;
      released_at_ = t;
      logger_->info("the hand released the object at t = {:.3f} s at ({:.0f}, {:.0f}, {:.0f}) mm", t, object_.x(), object_.y(), object_.z());
    }
  }

  void onCommand(const phri::msg::GripperCommand& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    pending_.push_back(m);
  }

  void publish() {
    if (state_) publishState();
    if (hand_object_) {
      setTimeNow(hand_msg_.header().stamp());
      hand_msg_.between(between_);
      hand_msg_.contact_rad(hand_.contactAngle(g_.object_diameter_mm));
      hand_object_->write(hand_msg_);
    }
    if (!object_msg_writer_) return;
    setTimeNow(obj_.header().stamp());
    obj_.id(1);
    obj_.visible(true);
    const kin::Vec3 h = inBase(object_);
    obj_.handle_mm().x(h.x()), obj_.handle_mm().y(h.y()), obj_.handle_mm().z(h.z());
    obj_.latency_ms(0);
    object_msg_writer_->write(obj_);
  }

  kin::Vec3 inBase(const kin::Vec3& p) const { return platform_ ? platform_->pointToBase(p, arm_base_height_mm_) : p; }

  void publishState() {
    const auto& st = hand_.state();
    setTimeNow(state_msg_.header().stamp());
    for (std::size_t i = 0; i < 3; ++i) {
      state_msg_.finger_rad()[i] = st.finger_rad[i];
      state_msg_.strain()[i] = st.strain[i];
      state_msg_.stalled()[i] = st.stalled[i];
    }
    state_msg_.spread_rad(st.spread_rad);
    state_msg_.grasped(st.grasped);
    state_msg_.moving(st.moving);
    state_msg_.action(last_action_);
    state_msg_.sequence_number(last_seq_);
    state_msg_.halted(halted_);
    state_->write(state_msg_);
  }

  Logger logger_;
  const scenario::GraspSpec& g_;
  sim::Bh8Sim hand_;
  const sim::Pose2* platform_ = nullptr;
  double arm_base_height_mm_ = 0;
  const double period_s_;  // the hand moves on the loop's clock, before the scenario clock too
  std::mutex mutex_;
  std::vector<phri::msg::GripperCommand> pending_;
  bool driver_grasped_ = false, between_ = false;  // an external hand's (driver_grasped_ guarded by mutex_)
  std::optional<phri::dds::Reader<phri::msg::GripperCommandPubSubType>> command_;  // a simulated hand
  std::optional<phri::dds::Writer<phri::msg::GripperStatePubSubType>> state_;
  std::optional<phri::dds::Reader<phri::msg::GripperStatePubSubType>> measured_;  // an external hand
  std::optional<phri::dds::Writer<phri::msg::HandObjectPubSubType>> hand_object_;
  phri::msg::HandObject hand_msg_;
  std::optional<phri::dds::Writer<phri::msg::TrackedObjectPubSubType>> object_msg_writer_;  // not when seen
  phri::EstopWatch estop_;
  phri::msg::GripperState state_msg_;
  phri::msg::TrackedObject obj_;
  phri::msg::GripperAction last_action_ = phri::msg::GRIPPER_STOP;
  std::uint32_t last_seq_ = 0;
  bool held_ = false, halted_ = false;
  kin::Vec3 object_ = kin::Vec3::Zero(), hold_offset_ = kin::Vec3::Zero();
  double grasp_error_mm_ = 0, grasped_at_ = -1, released_at_ = -1;
};

}  // namespace phri::sim_process
