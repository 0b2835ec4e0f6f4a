// phri-sim --config SCENARIO.yaml: the simulated robot on the real topics, playing a scenario. One
// player for every scenario: the arm (joint_states out, joint velocity commands in, the mode
// request, sim/faults) and the scenario's stage, either an arm scenario's task and obstacles or a
// mobile scenario's platform, laser, person and world (player.hpp). The scenario clock starts when
// the controller commands in the requested mode; at the end of the scenario the process exits 0,
// which ends a `phri run`.
#include "player.hpp"

#include "phri/core/process.hpp"

#include <memory>
#include <optional>

namespace phri::sim_process {
namespace {

class ScenarioPlayer : public Component {
 public:
  ScenarioPlayer(ProcessContext& ctx, scenario::Scenario sc)
      : logger_(ctx.logger),
        sc_(std::move(sc)),
        model_(scenario::scenarioRobot(sc_)),
        stage_(sc_.mobile() ? makePlatformStage(ctx, sc_, model_) : makeArmStage(ctx, sc_, model_)),
        arm_(ctx, sc_, model_, stage_->requestedMode()),
        js_due_(std::max(1L, std::lround(sc_.sim.rate_hz / sc_.sim.joint_state_rate_hz)), 0) {
    logger_->info("scenario '{}': {} s, waiting for the controller in mode {}", sc_.name, sc_.duration_s,
                  arm::toString(stage_->requestedMode()));
  }

  double rateHz() const override { return sc_.sim.rate_hz; }
  std::uint32_t rejectedInputs() const override { return arm_.badCommands(); }

  void activate() override {
    arm_.activate(stage_->sendsModeRequest() ? std::optional(stage_->modeRequest()) : std::nullopt);
  }

  Step step() override {
    const auto now = ArmPlayer::Clock::now();
    const double dt = arm_.advance(now, stage_->startWait());
    // The tick on the loop's time grid (overrun ticks counted), for the publication dividers.
    if (tick_ == 0) first_tick_ = now;
    tick_ = 1 + static_cast<long>(std::chrono::duration<double>(now - first_tick_).count() * sc_.sim.rate_hz);
    if (js_due_(tick_)) arm_.publishJointState();
    stage_->step(arm_, dt, tick_);
    arm_.publishFaults(stage_->takeFaults());
    if (arm_.started() && arm_.t() >= sc_.duration_s) {
      const std::string more = stage_->summary();
      logger_->info("scenario done at t = {:.2f} s, {} fault(s){}{}", arm_.t(), arm_.faultCount(),
                    more.empty() ? "" : " and ", more);
      return Step::Finished;
    }
    return Step::Continue;
  }

  void safeStop() noexcept override {
    try {
      arm_.publishFaults(stage_->takeFaults());
    } catch (...) {
    }
  }

 private:
  Logger logger_;
  scenario::Scenario sc_;
  kin::ChainModel model_;
  std::unique_ptr<Stage> stage_;
  ArmPlayer arm_;
  Divider js_due_;
  long tick_ = 0;
  ArmPlayer::Clock::time_point first_tick_{};
};

}  // namespace
}  // namespace phri::sim_process

int main(int argc, char** argv) {
  return phri::runComponent(argc, argv, "sim", [](phri::ProcessContext& ctx) -> std::unique_ptr<phri::Component> {
    return std::make_unique<phri::sim_process::ScenarioPlayer>(ctx, phri::scenario::loadScenario(ctx.options.config_file));
  });
}
