// phri-supervisor: the speech rules of §6.5 on phri/base/ves_state (speech requests to phri-speech),
// the task requests (one task at a time; task_status), and the emergency stop: it announces it and
// aborts the running task (its EstopWatch relays it, as every component's does). A thin adapter over
// phri_supervisor.
#include "phri/core/estop_watch.hpp"
#include "phri/core/msg_time.hpp"
#include "phri/core/process.hpp"
#include "phri/supervisor/process_params.hpp"
#include "phri/supervisor/speech_rules.hpp"
#include "phri/supervisor/task_manager.hpp"

#include <phri_msgs/armPubSubTypes.h>
#include <phri_msgs/basePubSubTypes.h>
#include <phri_msgs/supervisorPubSubTypes.h>

#include <deque>
#include <filesystem>
#include <mutex>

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
    // A guided walk with a duration ends by itself.
    if (tasks_.running() && tasks_.current().task == "guided_walk") {
      const double d = tasks_.current().parameters.at("duration_s");
      if (d > 0 && now - task_started_ >= d) publishStatus(tasks_.finish(supervisor::TaskState::Succeeded, "duration reached"));
    }
    // The speech rules on the VES state (nothing while it is old: a reading that is not there).
    Clock::time_point at;
    supervisor::VesReading v;
    v.t_s = now;
    if (ves_.latest(ves_msg_, &at) && Clock::now() - at < std::chrono::duration<double>(params_.ves_timeout_s)) {
      v.phi1_rad = ves_msg_.phi1_rad(), v.l2_mm = ves_msg_.l2_mm(), v.f2 = ves_msg_.f2();
      v.valid = true;
    }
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
    }
    if (v.state == supervisor::TaskState::Cancelled) sendMode(phri::msg::ARM_HOLD);
    publishStatus(v);
    // The topic's last sample is the current task's state (what `phri task status` and a late
    // joiner see), not the rejection just answered.
    if (v.state == supervisor::TaskState::Rejected && !tasks_.current().task.empty()) publishStatus(tasks_.current());
  }

  void sendMode(phri::msg::ArmMode mode) {
    phri::msg::ArmModeRequest m;
    setTimeNow(m.header().stamp());
    m.mode(mode);
    mode_.write(m);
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
    r.cause().phi1_rad(u.cause.phi1_rad), r.cause().l2_mm(u.cause.l2_mm), r.cause().f2(u.cause.f2);
    r.cause().condition_s(u.t_s - u.condition_s);
    speech_.write(r);
    logger_->info("says \"{}\" ({}; phi1 {:.1f} deg, L2 {:.0f} mm, F2 {:.0f})", params_.phrases.text(ph), supervisor::ruleName(ph),
                  u.cause.phi1_rad * 180 / M_PI, u.cause.l2_mm, u.cause.f2);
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
