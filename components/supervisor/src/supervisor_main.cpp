// phri-supervisor: the speech rules of §6.5 on phri/base/ves_state (speech requests to phri-speech),
// the task requests (one task at a time; task_status), and the emergency stop: it announces it and
// aborts the running task (its EstopWatch relays it, as every component's does). A thin adapter over
// phri_supervisor.
#include "phri/core/estop_watch.hpp"
#include "phri/core/msg_time.hpp"
#include "phri/core/process.hpp"
#include "phri/supervisor/fragile_drawing.hpp"
#include "phri/supervisor/joint_transportation.hpp"
#include "phri/supervisor/process_params.hpp"
#include "phri/supervisor/ready_from_compact.hpp"
#include "phri/supervisor/speech_rules.hpp"
#include "phri/supervisor/task_manager.hpp"
#include "phri/supervisor/track_grasp_drop.hpp"

#include <phri_msgs/armPubSubTypes.h>
#include <phri_msgs/basePubSubTypes.h>
#include <phri_msgs/commonPubSubTypes.h>
#include <phri_msgs/forcePubSubTypes.h>
#include <phri_msgs/gripperPubSubTypes.h>
#include <phri_msgs/perceptionPubSubTypes.h>
#include <phri_msgs/supervisorPubSubTypes.h>

#include <deque>
#include <filesystem>
#include <mutex>
#include <optional>

namespace {
using namespace phri;
using Clock = std::chrono::steady_clock;

supervisor::SupervisorParams loadParams(const std::string& file) {
  auto p = config::loadFile<supervisor::SupervisorParams>(file);
  if (!p.phrases_file.empty())
    p.phrases = config::loadFile<supervisor::PhraseBook>((std::filesystem::path(file).parent_path() / p.phrases_file).string());
  return p;
}

class SupervisorComponent : public Component {
 public:
  explicit SupervisorComponent(ProcessContext& ctx)
      : logger_(ctx.logger),
        params_(loadParams(ctx.options.config_file)),
        rules_(params_.speech),
        ves_(ctx.participant, "phri/base/ves_state"),
        requests_(ctx.participant, "phri/supervisor/task_request", 0,
                  [this](const phri::msg::TaskRequest& r) { onRequest(r); }),
        speech_(ctx.participant, "phri/supervisor/speech"),
        status_(ctx.participant, "phri/supervisor/task_status"),
        mode_(ctx.participant, "phri/arm/mode"),
        target_(ctx.participant, "phri/arm/target"),
        gripper_cmd_(ctx.participant, "phri/gripper/command"),
        arm_status_(ctx.participant, "phri/arm/status"),
        participant_(ctx.participant),
        hand_twist_(ctx.participant, "phri/arm/hand_twist"),
        zero_bias_(ctx.participant, "phri/force/zero_bias"),
        estop_(ctx.participant, "phri-supervisor", ctx.logger) {}

  double rateHz() const override { return params_.rate_hz; }
  std::uint32_t rejectedInputs() const override { return rejected_; }
  bool estopLatched() const override { return estop_.latched(); }
  std::string healthMessage() const override {
    const auto& c = tasks_.current();
    return std::string("task ") + (c.task.empty() ? "none" : c.task + " " + supervisor::toString(c.state)) +
           (estop_.latched() ? "; emergency stop " + estop_.describe() : "");
  }

  void activate() override { publishStatus(tasks_.current()); }

  Step step() override {
    const double now = wallSeconds();
    // The emergency stop: announce it, abort the task; and its reset.
    const bool latched = estop_.latched();
    if (latched != was_latched_) {
      was_latched_ = latched;
      if (latched) {
        say(supervisor::Phrase::EmergencyStop, {});
        if (auto v = tasks_.onEstop()) publishStatus(*v);
        dropTask();  // the hand halts where it is (the simulator or the driver does)
      } else {
        say(supervisor::Phrase::EstopReset, {});
      }
    }
    // Task requests, in arrival order.
    std::deque<supervisor::TaskRequestIn> reqs;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      reqs.swap(pending_);
    }
    for (const auto& r : reqs) handle(r, latched);
    // The VES state, once per step (nothing while it is old: a reading that is not there).
    supervisor::VesReading v;
    v.t_s = now;
    if ((v.valid = fresh(ves_, ves_msg_, params_.ves_timeout_s)))
      v.phi1_rad = ves_msg_.phi1_rad(), v.l2_mm = ves_msg_.l2_mm(), v.f2 = ves_msg_.f2(), v.f_way = ves_msg_.f_way();
    // A guided walk with a duration ends by itself.
    if (tasks_.running() && tasks_.current().task == "guided_walk") {
      const double d = tasks_.current().parameters.at("duration_s");
      if (d > 0 && now - task_started_ >= d) publishStatus(tasks_.finish(supervisor::TaskState::Succeeded, "duration reached"));
    }
    if (ready_ && tasks_.running()) stepReady(v);
    if (tasks_.running() && tasks_.current().task == "fragile_drawing") {
      if (drawing_wait_until_ > 0) waitToStartDrawing(now);
      else if (drawing_) applyDrawing(drawing_->step(drawingInput(now)));
    }
    if (tasks_.running() && tasks_.current().task == "track_grasp_drop") {
      if (grasp_wait_until_ > 0) waitToStartGrasp(now);
      else if (grasp_) stepGrasp(now);
    }
    if (tasks_.running() && tasks_.current().task == "joint_transportation") {
      if (transport_wait_until_ > 0) waitToStartTransport(now);
      else if (transport_) stepTransport(now);
    }
    // The speech rules on the VES state (none while a task moves the hand itself: no reading).
    if (transport_ && !transport_->personLeads()) v.valid = false;
    if (!latched)
      if (auto u = rules_.step(v)) say(u->phrase, *u);
    return Step::Continue;
  }

 private:
  static double wallSeconds() { return 1e-9 * static_cast<double>(wallNs()); }

  void onRequest(const phri::msg::TaskRequest& m) {
    supervisor::TaskRequestIn r;
    r.request_id = m.request_id();
    r.task = m.task().c_str();
    r.cancel = m.cancel();
    for (const auto& p : m.parameters()) r.parameters.emplace_back(p.name().c_str(), p.value());
    std::lock_guard<std::mutex> lock(mutex_);
    pending_.push_back(std::move(r));
  }

  void handle(const supervisor::TaskRequestIn& r, bool latched) {
    const bool was_running = tasks_.running();
    const supervisor::TaskVerdict v = tasks_.request(r, latched);
    if (v.state == supervisor::TaskState::Rejected) {
      ++rejected_;
      logger_->warn("task request {} rejected: {}", r.request_id, v.detail);
    } else {
      logger_->info("task {} {} (request {})", v.task, supervisor::toString(v.state), r.request_id);
    }
    if (v.state == supervisor::TaskState::Running && !was_running) {
      task_started_ = wallSeconds();
      if (v.task == "guided_walk") sendMode(phri::msg::ARM_HAND_VELOCITY);
      if (v.task == "track_grasp_drop") return startGrasp(v);
      if (v.task == "fragile_drawing") return startDrawing(v);
      if (v.task == "ready_from_compact") return startReady(v);
      if (v.task == "joint_transportation") return startTransport(v);
    }
    if (v.state == supervisor::TaskState::Cancelled) {
      sendMode(phri::msg::ARM_HOLD);
      if (grasp_ || transport_) sendGripper(phri::msg::GRIPPER_STOP);
      dropTask();
    }
    publishStatus(v);
    // The topic's last sample is the current task's state (what `phri task status` and a late
    // joiner see), not the rejection just answered.
    if (v.state == supervisor::TaskState::Rejected && !tasks_.current().task.empty()) publishStatus(tasks_.current());
  }

  void sendMode(phri::msg::ArmMode mode, const supervisor::Point3* target = nullptr) {
    phri::msg::ArmModeRequest m;
    setTimeNow(m.header().stamp());
    m.mode(mode);
    if (target) m.target_mm().x((*target)[0]), m.target_mm().y((*target)[1]), m.target_mm().z((*target)[2]);
    mode_.write(m);
  }

  void sendGripper(phri::msg::GripperAction a) {
    phri::msg::GripperCommand c;
    setTimeNow(c.header().stamp());
    c.action(a);
    c.sequence_number(++gripper_seq_);
    gripper_cmd_.write(c);
  }

  void sendGripper(supervisor::GripperOrder o) {
    switch (o) {
      case supervisor::GripperOrder::None: break;
      case supervisor::GripperOrder::Open: sendGripper(phri::msg::GRIPPER_OPEN); break;
      case supervisor::GripperOrder::Close: sendGripper(phri::msg::GRIPPER_CLOSE); break;
      case supervisor::GripperOrder::Stop: sendGripper(phri::msg::GRIPPER_STOP); break;
    }
  }

  void sendTarget(const supervisor::Point3& p) {
    phri::msg::TargetCommand t;
    setTimeNow(t.header().stamp());
    t.target_mm().x(p[0]), t.target_mm().y(p[1]), t.target_mm().z(p[2]);
    t.timeout_s(params_.target_timeout_s);
    target_.write(t);
  }

  template <class Reader, class Msg>
  bool fresh(Reader& r, Msg& m, double max_age_s) {
    Clock::time_point at;
    return r.latest(m, &at) && Clock::now() - at < std::chrono::duration<double>(max_age_s);
  }

  supervisor::GraspInput graspInput(double now) {
    supervisor::GraspInput in;
    in.t_s = now;
    if ((in.hand_valid = fresh(arm_status_, arm_msg_, params_.input_timeout_s)))
      in.hand_mm = {arm_msg_.hand_mm().x(), arm_msg_.hand_mm().y(), arm_msg_.hand_mm().z()};
    if (fresh(*object_, object_msg_, params_.input_timeout_s) && object_msg_.visible()) {
      const auto& h = object_msg_.handle_mm();
      if (std::isfinite(h.x()) && std::isfinite(h.y()) && std::isfinite(h.z())) {
        in.object_seen = true;
        in.handle_mm = {h.x(), h.y(), h.z()};
      } else if (const auto seq = object_->counters().samples.load(); seq != bad_object_seen_) {
        bad_object_seen_ = seq;  // counted once per sample, never aimed at
        ++rejected_;
      }
    }
    if ((in.gripper_valid = fresh(*gripper_state_, gripper_msg_, params_.input_timeout_s))) {
      in.grasped = gripper_msg_.grasped();
      in.fingers_moving = gripper_msg_.moving();
      in.fingers_open = true;
      for (double f : gripper_msg_.finger_rad()) in.fingers_open &= f < 0.05;
    }
    return in;
  }

  void startGrasp(const supervisor::TaskVerdict& v) {
    supervisor::TrackGraspDropParams p;
    const auto& q = v.parameters;
    p.tolerance_mm = q.at("tolerance_mm");
    p.goal_mm = {q.at("goal_x_mm"), q.at("goal_y_mm"), q.at("goal_z_mm")};
    p.lift_mm = q.at("lift_mm");
    p.lead_s = q.at("lead_s");
    p.attempts = static_cast<int>(q.at("attempts"));
    p.timeout_s = q.at("timeout_s");
    grasp_params_ = p;
    object_.emplace(participant_, "phri/perception/tracked_object");
    gripper_state_.emplace(participant_, "phri/gripper/state");
    grasp_wait_until_ = wallSeconds() + kStartWait_s;
    tasks_.setStep("waiting for the arm and the gripper");
    publishStatus(tasks_.current());
  }

  // A task starts from where the hand is, with the gripper's state: both may come a moment after
  // the request (a system that is just starting).
  static constexpr double kStartWait_s = 5.0;
  void waitToStartGrasp(double now) {
    waitForHandAndGripper(now, grasp_wait_until_, [&](const supervisor::GraspInput& in) {
      grasp_.emplace(grasp_params_);
      applyGrasp(grasp_->start(now));
      sendMode(phri::msg::ARM_TARGET_TRACKING, &in.hand_mm);  // from where the hand is; the targets move it
    });
  }

  // A grasping task starts once the hand's and the gripper's states have come (wait_until: the
  // latest start), or fails naming the one missing.
  template <class Start>
  void waitForHandAndGripper(double now, double& wait_until, Start start) {
    const supervisor::GraspInput in = graspInput(now);
    if (in.hand_valid && in.gripper_valid) {
      wait_until = 0;
      return start(in);
    }
    if (now < wait_until) return;
    endTask(false, !in.hand_valid ? supervisor::kHandStateMissing : supervisor::kGripperStateMissing);
  }

  supervisor::DrawingInput drawingInput(double now) {
    supervisor::DrawingInput in;
    in.t_s = now;
    if ((in.force_valid = fresh(*wrench_, wrench_msg_, params_.input_timeout_s))) in.contact_force_n = wrench_msg_.wrench().force().z();
    return in;
  }

  void startDrawing(const supervisor::TaskVerdict& v) {
    supervisor::FragileDrawingParams p;
    const auto& q = v.parameters;
    p.force_n = q.at("force_n"), p.band_n = q.at("band_n"), p.max_force_n = q.at("max_force_n");
    p.ax_mm_s = q.at("ax_mm_s"), p.ay_mm_s = q.at("ay_mm_s"), p.omega_rad_s = q.at("omega_rad_s");
    p.duration_s = q.at("duration_s"), p.approach_timeout_s = q.at("approach_timeout_s");
    drawing_params_ = p;
    wrench_.emplace(participant_, "force/compensated");
    drawing_wait_until_ = wallSeconds() + kStartWait_s;
    tasks_.setStep("waiting for the contact force");
    publishStatus(tasks_.current());
  }

  void waitToStartDrawing(double now) {
    if (fresh(*wrench_, wrench_msg_, params_.input_timeout_s)) {
      drawing_wait_until_ = 0;
      drawing_.emplace(drawing_params_);
      sendMode(phri::msg::ARM_HAND_VELOCITY);
      applyDrawing(drawing_->start(now));
      return;
    }
    if (now < drawing_wait_until_) return;
    drawing_wait_until_ = 0;
    endTask(false, "the contact force is missing (force/compensated)");
  }

  void startReady(const supervisor::TaskVerdict& v) {
    supervisor::ReadyFromCompactParams p;
    const auto& q = v.parameters;
    p.phi1_deg = q.at("phi1_deg"), p.l2_mm = q.at("l2_mm"), p.tolerance_deg = q.at("tolerance_deg");
    p.tolerance_mm = q.at("tolerance_mm"), p.hold_s = q.at("hold_s"), p.timeout_s = q.at("timeout_s");
    ready_.emplace(p);
    ready_->start(wallSeconds());
    sendMode(phri::msg::ARM_HAND_VELOCITY);  // the person holds the hand; the VES moves the platform
    tasks_.setStep("waiting for the ready pose");
    publishStatus(tasks_.current());
  }

  void stepReady(const supervisor::VesReading& ves) {
    const supervisor::ReadyResult r = ready_->step({ves.t_s, ves.valid, ves.phi1_rad, ves.l2_mm});
    if (r == supervisor::ReadyResult::Running) return;
    const std::string detail = ready_->detail();
    // Succeeded: the person goes on leading (the arm stays in hand-velocity mode); failed: hold.
    if (r == supervisor::ReadyResult::Failed) sendMode(phri::msg::ARM_HOLD);
    dropTask();
    publishStatus(tasks_.finish(r == supervisor::ReadyResult::Succeeded ? supervisor::TaskState::Succeeded
                                                                        : supervisor::TaskState::Failed,
                                detail));
  }

  void dropTask() {
    grasp_.reset(), drawing_.reset(), ready_.reset(), transport_.reset();
    grasp_wait_until_ = drawing_wait_until_ = transport_wait_until_ = 0;
    object_.reset(), gripper_state_.reset(), wrench_.reset(), force_status_.reset();
  }

  // The joint transportation (Fig 6.17): the grasp's streams and the force sensing's status.
  void startTransport(const supervisor::TaskVerdict& v) {
    transport_params_ = supervisor::transportParams(v.parameters);
    object_.emplace(participant_, "phri/perception/tracked_object");
    gripper_state_.emplace(participant_, "phri/gripper/state");
    force_status_.emplace(participant_, "phri/force/status");
    transport_wait_until_ = wallSeconds() + kStartWait_s;
    tasks_.setStep("waiting for the arm and the gripper");
    publishStatus(tasks_.current());
  }

  void waitToStartTransport(double now) {
    waitForHandAndGripper(now, transport_wait_until_, [&](const supervisor::GraspInput& in) {
      transport_.emplace(transport_params_);
      applyTransport(transport_->start(now), in.hand_mm);
    });
  }

  void stepTransport(double now) {
    const supervisor::GraspInput g = graspInput(now);
    supervisor::TransportInput in;
    in.t_s = g.t_s, in.hand_valid = g.hand_valid, in.hand_mm = g.hand_mm;
    in.following = g.hand_valid && arm_msg_.following_task() && arm_msg_.task_feasible();
    in.object_seen = g.object_seen, in.handle_mm = g.handle_mm;
    in.gripper_valid = g.gripper_valid, in.grasped = g.grasped, in.fingers_open = g.fingers_open, in.fingers_moving = g.fingers_moving;
    if ((in.bias_valid = fresh(*force_status_, force_msg_, params_.input_timeout_s))) in.bias_age_s = force_msg_.bias_age_s();
    applyTransport(transport_->step(in), g.hand_mm);
  }

  void applyTransport(const supervisor::TransportOutput& o, const supervisor::Point3& hand) {
    sendGripper(o.gripper);
    switch (o.mode) {
      case supervisor::ArmOrder::None: break;
      case supervisor::ArmOrder::Hold: sendMode(phri::msg::ARM_HOLD); break;
      case supervisor::ArmOrder::HandVelocity: sendMode(phri::msg::ARM_HAND_VELOCITY); break;
      case supervisor::ArmOrder::TargetTracking: sendMode(phri::msg::ARM_TARGET_TRACKING, o.target_mm ? &*o.target_mm : &hand); break;
    }
    if (o.zero_bias) {
      phri::msg::ZeroBiasRequest z;
      setTimeNow(z.header().stamp());
      z.samples(params_.zero_bias_samples);
      zero_bias_.write(z);
      logger_->info("joint_transportation: re-zeroing the wrist sensor's bias ({} samples)", params_.zero_bias_samples);
    }
    if (o.target_mm && o.mode == supervisor::ArmOrder::None) sendTarget(*o.target_mm);  // a mode request carries its own
    if (o.step_changed)
      stepChanged("joint_transportation", supervisor::toString(o.step), o.detail,
                  o.step == supervisor::TransportStep::Done || o.step == supervisor::TransportStep::Failed,
                  o.step == supervisor::TransportStep::Done);
  }

  // A task's end: the arm holds, the task's streams are no longer read.
  void endTask(bool ok, const std::string& detail) {
    sendMode(phri::msg::ARM_HOLD);
    dropTask();
    publishStatus(tasks_.finish(ok ? supervisor::TaskState::Succeeded : supervisor::TaskState::Failed, detail));
  }

  void applyDrawing(const supervisor::DrawingOutput& o) {
    if (o.send_twist) {
      phri::msg::HandTwistCommand c;
      setTimeNow(c.header().stamp());
      c.twist().linear().x(o.twist_mm_s[0]), c.twist().linear().y(o.twist_mm_s[1]), c.twist().linear().z(o.twist_mm_s[2]);
      c.axis_mask(phri::msg::AXIS_VX | phri::msg::AXIS_VY | phri::msg::AXIS_VZ);
      c.timeout_s(params_.target_timeout_s);
      hand_twist_.write(c);
    }
    if (o.step_changed)
      stepChanged("fragile_drawing", supervisor::toString(o.step), o.detail,
                  o.step == supervisor::DrawingStep::Done || o.step == supervisor::DrawingStep::Failed,
                  o.step == supervisor::DrawingStep::Done);
  }

  // A task's state machine changed step: logged and reported; at its end the task ends. `detail`
  // is taken by value: it belongs to the state machine that ending the task destroys.
  void stepChanged(const char* task, const char* step, std::string detail, bool ended, bool ok) {
    logger_->info("{}: {}{}", task, step, detail.empty() ? "" : " (" + detail + ")");
    if (ended) return endTask(ok, detail);
    tasks_.setStep(step);
    tasks_.setDetail(detail);
    publishStatus(tasks_.current());
  }

  void stepGrasp(double now) { applyGrasp(grasp_->step(graspInput(now))); }

  void applyGrasp(const supervisor::GraspOutput& o) {
    sendGripper(o.gripper);
    if (o.target_mm) sendTarget(*o.target_mm);
    if (o.step_changed)
      stepChanged("track_grasp_drop", supervisor::toString(o.step), o.detail,
                  o.step == supervisor::GraspStep::Done || o.step == supervisor::GraspStep::Failed,
                  o.step == supervisor::GraspStep::Done);
  }

  void publishStatus(const supervisor::TaskVerdict& v) {
    phri::msg::TaskStatus s;
    setTimeNow(s.header().stamp());
    s.request_id(v.request_id);
    s.task(v.task.substr(0, 64));
    s.state(static_cast<phri::msg::TaskState>(static_cast<int>(v.state)));
    s.step(v.step.substr(0, 64));
    s.detail(v.detail.substr(0, 256));
    status_.write(s);
  }

  void say(supervisor::Phrase ph, const supervisor::Utterance& u) {
    phri::msg::SpeechRequest r;
    setTimeNow(r.header().stamp());
    r.priority(static_cast<phri::msg::SpeechPriority>(static_cast<int>(supervisor::priorityOf(ph))));
    r.rule(supervisor::ruleName(ph));
    r.text(params_.phrases.text(ph).substr(0, 256));
    r.cause().phi1_rad(u.cause.phi1_rad), r.cause().l2_mm(u.cause.l2_mm), r.cause().f2(u.cause.f2), r.cause().f_way(u.cause.f_way);
    r.cause().condition_s(u.t_s - u.condition_s);
    speech_.write(r);
    logger_->info("says \"{}\" ({}; phi1 {:.1f} deg, L2 {:.0f} mm, F2 {:.0f}, F way {:.0f})", params_.phrases.text(ph),
                  supervisor::ruleName(ph), u.cause.phi1_rad * 180 / M_PI, u.cause.l2_mm, u.cause.f2, u.cause.f_way);
  }

  Logger logger_;
  supervisor::SupervisorParams params_;
  supervisor::SpeechRules rules_;
  supervisor::TaskManager tasks_;
  phri::dds::Reader<phri::msg::VesStatePubSubType> ves_;
  phri::msg::VesState ves_msg_;
  std::mutex mutex_;
  std::deque<supervisor::TaskRequestIn> pending_;
  phri::dds::Reader<phri::msg::TaskRequestPubSubType> requests_;
  phri::dds::Writer<phri::msg::SpeechRequestPubSubType> speech_;
  phri::dds::Writer<phri::msg::TaskStatusPubSubType> status_;
  phri::dds::Writer<phri::msg::ArmModeRequestPubSubType> mode_;
  phri::dds::Writer<phri::msg::TargetCommandPubSubType> target_;
  phri::dds::Writer<phri::msg::GripperCommandPubSubType> gripper_cmd_;
  phri::dds::Reader<phri::msg::ArmStatusPubSubType> arm_status_;
  // A task's own streams are read only while it runs (force/compensated is 100 Hz: a guided walk
  // must not pay for it).
  phri::dds::Participant& participant_;
  std::optional<phri::dds::Reader<phri::msg::TrackedObjectPubSubType>> object_;
  std::optional<phri::dds::Reader<phri::msg::GripperStatePubSubType>> gripper_state_;
  std::optional<phri::dds::Reader<geometry_msgs::msg::WrenchStampedPubSubType>> wrench_;
  phri::dds::Writer<phri::msg::HandTwistCommandPubSubType> hand_twist_;
  phri::dds::Writer<phri::msg::ZeroBiasRequestPubSubType> zero_bias_;
  std::optional<phri::dds::Reader<phri::msg::ForceSensingStatusPubSubType>> force_status_;
  phri::msg::ForceSensingStatus force_msg_;
  std::optional<supervisor::JointTransportation> transport_;
  supervisor::JointTransportationParams transport_params_;
  double transport_wait_until_ = 0;
  geometry_msgs::msg::WrenchStamped wrench_msg_;
  std::optional<supervisor::FragileDrawing> drawing_;
  std::optional<supervisor::ReadyFromCompact> ready_;
  phri::msg::ArmStatus arm_msg_;
  phri::msg::TrackedObject object_msg_;
  std::uint64_t bad_object_seen_ = 0;
  phri::msg::GripperState gripper_msg_;
  std::optional<supervisor::TrackGraspDrop> grasp_;
  supervisor::TrackGraspDropParams grasp_params_;
  supervisor::FragileDrawingParams drawing_params_;
  double drawing_wait_until_ = 0;
  double grasp_wait_until_ = 0;  // > 0: the task waits for the hand's and the gripper's state
  std::uint32_t gripper_seq_ = 0;
  phri::EstopWatch estop_;
  bool was_latched_ = false;
  double task_started_ = 0;
  std::uint32_t rejected_ = 0;
};
}  // namespace

int main(int argc, char** argv) {
  return phri::runComponent(argc, argv, "supervisor",
                            [](phri::ProcessContext& ctx) { return std::make_unique<SupervisorComponent>(ctx); });
}
