// phri-lwa-driver --config FILE: the Light Weight Arm on its CAN bus in place of phri-sim's arm.
// phri/arm/joint_velocity_command in, joint_states out (the topics phri-sim's arm has), the latched
// emergency stop obeyed. A thin adapter over drivers::LwaDriver, which refuses, brakes and halts.
#include "phri/core/estop_watch.hpp"
#include "phri/core/msg_time.hpp"
#include "phri/core/process.hpp"
#include "phri/drivers/lwa_driver.hpp"
#include "phri/drivers/process_params.hpp"
#include "phri/kinematics/model.hpp"

#include <phri_msgs/armPubSubTypes.h>
#include <phri_msgs/commonPubSubTypes.h>

#include <filesystem>
#include <mutex>

namespace {
using namespace phri;


class LwaDriverComponent : public Component {
 public:
  explicit LwaDriverComponent(ProcessContext& ctx)
      : logger_(ctx.logger),
        params_(config::loadFile<drivers::LwaDriverProcessParams>(ctx.options.config_file)),
        model_(kin::ChainModel::fromYamlFile(
            (std::filesystem::path(ctx.options.config_file).parent_path() / params_.robot).string())),
        port_(drivers::openCanPort(drivers::busForDomain(params_.can, ctx.options.domain_id), params_.connect_timeout_s)),
        driver_(*port_, driverConfig(), drivers::steadySeconds),
        commands_(ctx.participant, "phri/arm/joint_velocity_command", params_.rate_hz,
                  [this](const phri::msg::JointVelocityCommand& m) { onCommand(m); }),
        joint_states_(ctx.participant, "joint_states", params_.rate_hz),
        estop_(ctx.participant, "phri-lwa-driver", ctx.logger) {
    const auto n = static_cast<std::size_t>(model_.nq());
    js_.name(model_.jointNames());
    js_.position().assign(n, 0.0);
    js_.velocity().assign(n, 0.0);
    js_.header().frame_id("arm_base");
    cmd_.assign(n, 0.0);
    driver_.start();
    if (params_.home) driver_.home();
    logger_->info("{} modules on {}: ready", model_.nq(), port_->name());
  }

  double rateHz() const override { return params_.rate_hz; }
  bool commandsActuators() const override { return true; }
  bool estopLatched() const override { return estop_.latched(); }
  std::uint32_t rejectedInputs() const override {
    return static_cast<std::uint32_t>(driver_.counters().refused_commands + bad_commands_);
  }
  std::string healthMessage() const override {
    return std::string(drivers::toString(driver_.state())) + (driver_.message().empty() ? "" : ": " + driver_.message());
  }

  Step step() override {
    const double now = drivers::steadySeconds();
    drivers::JointCommandIn in;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      // The emergency stop: no command passes; the driver brakes to rest as on a stale stream.
      if (have_cmd_ && !estop_.latched()) in = {cmd_.data(), static_cast<int>(cmd_.size()), received_s_, cmd_sequence_, stream_start_};
    }
    const auto r = driver_.cycle(in, now);
    if (r != last_result_) {
      if (r == drivers::CycleResult::Halted) logger_->error("halted: {}", driver_.message());
      else if (r == drivers::CycleResult::Refused) logger_->warn("command refused: {}", driver_.message());
      else if (r == drivers::CycleResult::Stale && driver_.state() == drivers::LwaState::Braking)  // moving: worth a warning
        logger_->warn("no command for {:.0f} ms: braking to rest", 1000 * params_.command_deadline_s);
      else logger_->info("{}", drivers::toString(r));
      last_result_ = r;
    }
    // Halted, the modules no longer answer the cycle: no fresh joint state to publish, and the arm
    // controller's gate then holds for it.
    if (r != drivers::CycleResult::Halted && driver_.readback().complete) publish();
    return Step::Continue;
  }

  void safeStop() noexcept override {
    try {
      driver_.stop();
      const auto& c = driver_.counters();
      logger_->info("stopped: {} cycles, {} refused, {} stale, {} replies missed, {} bad frames, {} bad commands", c.cycles,
                    c.refused_commands, c.stale_cycles, c.missed_replies, c.bad_frames, bad_commands_);
    } catch (...) {
    }
  }

 private:
  drivers::LwaDriverConfig driverConfig() const {
    if (!params_.addresses.empty() && static_cast<int>(params_.addresses.size()) != model_.nq())
      throw config::Error("addresses: expected " + std::to_string(model_.nq()) + " (one per joint of " + model_.name() +
                          "), got " + std::to_string(params_.addresses.size()));
    drivers::LwaDriverConfig c;
    for (int j = 0; j < model_.nq(); ++j) {
      c.addresses.push_back(params_.addresses.empty() ? j + 1 : params_.addresses[static_cast<std::size_t>(j)]);
      const auto& l = model_.limits()[static_cast<std::size_t>(j)];
      c.limits.push_back({l.min_rad, l.max_rad, l.max_velocity_rad_s, l.max_acceleration_rad_s2});
    }
    c.joint_names = model_.jointNames();
    c.command_period_s = 1.0 / params_.rate_hz;
    c.command_deadline_s = params_.command_deadline_s;
    c.reply_timeout_s = params_.reply_timeout_s;
    c.module_silent_s = params_.module_silent_s;
    c.startup_timeout_s = params_.connect_timeout_s;
    return c;
  }

  void onCommand(const phri::msg::JointVelocityCommand& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto& v = m.velocity_rad_s();
    if (v.size() != cmd_.size()) {  // the driver refuses it too; counted here, it never replaces a good one
      ++bad_commands_;
      return;
    }
    for (std::size_t i = 0; i < v.size(); ++i) cmd_[i] = v[i];
    const double now = drivers::steadySeconds();
    if (!have_cmd_ || now - received_s_ > params_.command_deadline_s) stream_start_ = m.sequence_number();  // after a silence
    received_s_ = now;
    cmd_sequence_ = m.sequence_number();
    have_cmd_ = true;
  }

  void publish() {
    const auto& rb = driver_.readback();
    for (std::size_t i = 0; i < rb.q.size(); ++i) {
      js_.position()[i] = rb.q[i];
      js_.velocity()[i] = rb.qdot[i];
    }
    setTimeNow(js_.header().stamp());
    joint_states_.write(js_);
  }

  Logger logger_;
  drivers::LwaDriverProcessParams params_;
  kin::ChainModel model_;
  std::unique_ptr<drivers::CanPort> port_;
  drivers::LwaDriver driver_;
  phri::dds::Reader<phri::msg::JointVelocityCommandPubSubType> commands_;
  phri::dds::Writer<sensor_msgs::msg::JointStatePubSubType> joint_states_;
  EstopWatch estop_;
  sensor_msgs::msg::JointState js_;
  std::mutex mutex_;
  std::vector<double> cmd_;
  double received_s_ = -1;
  std::uint64_t cmd_sequence_ = 0, stream_start_ = 0;
  bool have_cmd_ = false;
  std::uint32_t bad_commands_ = 0;
  drivers::CycleResult last_result_ = drivers::CycleResult::Ok;
};

}  // namespace

int main(int argc, char** argv) {
  return phri::runComponent(argc, argv, "lwa-driver", [](phri::ProcessContext& ctx) -> std::unique_ptr<phri::Component> {
    return std::make_unique<LwaDriverComponent>(ctx);
  });
}
