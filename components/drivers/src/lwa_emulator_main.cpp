// phri-lwa-emulator --config FILE: the Light Weight Arm's PowerCube modules, emulated, on the test
// bus (an abstract Unix socket), for phri-lwa-driver when no arm is connected. It listens, takes
// one driver at a time, and answers it as the modules would (docs/drivers.md).
#include "phri/core/process.hpp"
#include "phri/drivers/can_serve.hpp"
#include "phri/drivers/powercube_emulator.hpp"
#include "phri/drivers/process_params.hpp"
#include "phri/kinematics/model.hpp"

#include <filesystem>

namespace {
using namespace phri;

class LwaEmulatorComponent : public Component {
 public:
  explicit LwaEmulatorComponent(ProcessContext& ctx)
      : logger_(ctx.logger),
        params_(config::loadFile<drivers::LwaEmulatorProcessParams>(ctx.options.config_file)),
        model_(kin::ChainModel::fromYamlFile(
            (std::filesystem::path(ctx.options.config_file).parent_path() / params_.robot).string())),
        emu_(modules()),
        listener_(drivers::busForDomain(params_.can, ctx.options.domain_id).substr(5)) {
    logger_->info("{} PowerCube modules on unix:{}", model_.nq(), listener_.name());
  }

  double rateHz() const override { return params_.rate_hz; }

  Step step() override {
    // Every frame waiting now, answered at once; then the modules advance to now.
    const auto link = drivers::serveTick(listener_, port_, emu_, drivers::steadySeconds, out_);
    if (link == drivers::Link::JustConnected) logger_->info("a driver connected");
    if (link == drivers::Link::JustDisconnected) logger_->warn("the driver disconnected; the modules' watchdogs halt them");
    emu_.advance(drivers::steadySeconds());
    return Step::Continue;
  }

  void safeStop() noexcept override {
    try {
      std::string q;
      for (const auto& m : modules_) q += (q.empty() ? "" : " ") + fmt::format("{:.4f}", emu_.state(m.address).position_rad);
      logger_->info("modules at exit (rad): {}", q);
    } catch (...) {
    }
  }

 private:
  std::vector<drivers::powercube::EmulatedModule> modules() {
    if (!params_.start_deg.empty() && static_cast<int>(params_.start_deg.size()) != model_.nq())
      throw config::Error("start_deg: expected " + std::to_string(model_.nq()) + " values (one per joint of " + model_.name() +
                          "), got " + std::to_string(params_.start_deg.size()));
    for (int j = 0; j < model_.nq(); ++j) {
      drivers::powercube::EmulatedModule m;
      m.address = j + 1;
      m.serial = 41000u + static_cast<unsigned>(j);
      m.position_rad = params_.start_deg.empty() ? 0.0 : params_.start_deg[static_cast<std::size_t>(j)] * M_PI / 180.0;
      m.homing_time_s = params_.homing_time_s;
      modules_.push_back(m);
    }
    return modules_;
  }

  Logger logger_;
  drivers::LwaEmulatorProcessParams params_;
  kin::ChainModel model_;
  std::vector<drivers::powercube::EmulatedModule> modules_;
  drivers::powercube::PowerCubeEmulator emu_;
  drivers::UnixBusListener listener_;
  std::unique_ptr<drivers::SocketPairCanPort> port_;
  std::vector<drivers::CanFrame> out_;
};

}  // namespace

int main(int argc, char** argv) {
  return phri::runComponent(argc, argv, "lwa-emulator", [](phri::ProcessContext& ctx) -> std::unique_ptr<phri::Component> {
    return std::make_unique<LwaEmulatorComponent>(ctx);
  });
}
