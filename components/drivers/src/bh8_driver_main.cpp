// phri-bh8-driver --config FILE: the BarrettHand BH8-262 on its serial port (supervisory mode) in
// place of phri-sim's hand: phri/gripper/command in, phri/gripper/state out. A supervisory command
// holds the line until its motion ends, so the hand is driven from its own thread and the loop
// publishes the newest state (`moving` while a command runs). The newest command rules; none is
// started while the emergency stop holds, and when it latches the hand is stopped (T) as soon as
// the line is free: supervisory mode cannot interrupt a motion (docs/drivers.md).
#include "phri/core/estop_watch.hpp"
#include "phri/core/msg_time.hpp"
#include "phri/core/process.hpp"
#include "phri/drivers/bh8_driver.hpp"
#include "phri/drivers/process_params.hpp"
#include "phri/drivers/serial_port.hpp"

#include <phri_msgs/gripperPubSubTypes.h>

#include <atomic>
#include <cmath>
#include <mutex>
#include <optional>
#include <thread>

namespace {
using namespace phri;


const char* actionName(phri::msg::GripperAction a) {
  switch (a) {
    case phri::msg::GRIPPER_STOP: return "stop";
    case phri::msg::GRIPPER_OPEN: return "open";
    case phri::msg::GRIPPER_CLOSE: return "close";
    case phri::msg::GRIPPER_SPREAD: return "spread";
  }
  return "?";
}

class Bh8DriverComponent : public Component {
 public:
  explicit Bh8DriverComponent(ProcessContext& ctx)
      : logger_(ctx.logger),
        params_(config::loadFile<drivers::Bh8DriverProcessParams>(ctx.options.config_file)),
        port_(drivers::openSerialWhenPresent(drivers::serialDevicePath(params_.serial, ctx.options.domain_id), params_.baud, params_.connect_timeout_s)),
        driver_(*port_, driverConfig(), drivers::steadySeconds),
        commands_(ctx.participant, "phri/gripper/command", 0, [this](const phri::msg::GripperCommand& m) { onCommand(m); }),
        state_(ctx.participant, "phri/gripper/state", params_.rate_hz),
        estop_(ctx.participant, "phri-bh8-driver", ctx.logger) {
    driver_.start();  // the prompt, then HI: the hand initialised (its fingers open)
    msg_.header().frame_id("hand");
    logger_->info("BarrettHand on {}: initialised", port_->name());
  }
  ~Bh8DriverComponent() override { joinWorker(); }

  double rateHz() const override { return params_.rate_hz; }
  bool commandsActuators() const override { return true; }
  bool estopLatched() const override { return estop_.latched(); }
  std::uint32_t rejectedInputs() const override { return bad_commands_.load(); }
  std::string healthMessage() const override {
    std::lock_guard<std::mutex> lock(mutex_);
    return closed_ ? "port closed: " + port_->name() : last_error_;
  }

  void activate() override { worker_ = std::thread([this] { drive(); }); }

  Step step() override {
    std::lock_guard<std::mutex> lock(mutex_);
    if (closed_ || !have_state_) return Step::Continue;  // nothing known to publish (said when it happened)
    setTimeNow(msg_.header().stamp());
    state_.write(msg_);
    return Step::Continue;
  }

  void safeStop() noexcept override {
    try {
      joinWorker();
      if (!closed_) driver_.stop();  // the motors idle, the fingers hold where they are
      logger_->info("stopped: {} commands done, {} failed, {} bad", done_, failed_, bad_commands_.load());
    } catch (...) {
    }
  }

 private:
  drivers::Bh8DriverConfig driverConfig() const {
    drivers::Bh8DriverConfig c;
    c.prompt_timeout_s = params_.prompt_timeout_s;
    c.motion_timeout_s = params_.motion_timeout_s;
    return c;
  }

  void joinWorker() {
    stop_ = true;
    if (worker_.joinable()) worker_.join();
  }

  // The newest command rules (one waiting at most); a bad one is counted and never executed.
  void onCommand(const phri::msg::GripperCommand& m) {
    const bool known = m.action() == phri::msg::GRIPPER_STOP || m.action() == phri::msg::GRIPPER_OPEN ||
                       m.action() == phri::msg::GRIPPER_CLOSE || m.action() == phri::msg::GRIPPER_SPREAD;
    if (!known || (m.action() == phri::msg::GRIPPER_SPREAD && !(m.spread_rad() >= 0 && m.spread_rad() <= M_PI))) {
      ++bad_commands_;
      logger_->warn("phri/gripper/command: {} (sequence {}): not executed", known ? "spread_rad outside 0..pi" : "unknown action",
                    m.sequence_number());
      return;
    }
    std::lock_guard<std::mutex> lock(mutex_);
    if (estop_.latched()) {  // as phri-sim's hand: nothing during an emergency stop, nothing kept for after it
      logger_->warn("phri/gripper/command {} during the emergency stop: not executed", actionName(m.action()));
      return;
    }
    pending_ = m;
  }

  drivers::HandResult execute(const phri::msg::GripperCommand& c) {
    switch (c.action()) {
      case phri::msg::GRIPPER_OPEN: return driver_.open();
      case phri::msg::GRIPPER_CLOSE: return driver_.close();
      case phri::msg::GRIPPER_SPREAD: return driver_.spread(c.spread_rad());
      default: return driver_.stop();
    }
  }

  // The hand's own thread: a command, then the positions, at the state's rate.
  void drive() {
    const auto period = std::chrono::duration<double>(1.0 / params_.rate_hz);
    auto next = std::chrono::steady_clock::now();
    bool halted = false;
    while (!stop_) {
      std::optional<phri::msg::GripperCommand> cmd;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        cmd.swap(pending_);
        if (cmd && estop_.latched()) cmd.reset();  // it came just before the latch: never executed
        if (cmd) msg_.action(cmd->action()), msg_.sequence_number(cmd->sequence_number()), msg_.moving(true);
      }
      drivers::HandResult r = drivers::HandResult::Ok;
      if (cmd) {
        r = execute(*cmd);
        if (r != drivers::HandResult::Ok) cmd.reset();  // said below; not "done"
        std::lock_guard<std::mutex> lock(mutex_);
        if (r == drivers::HandResult::Ok) ++done_;
        else ++failed_, last_error_ = driver_.message();
      }
      if (r == drivers::HandResult::Error || r == drivers::HandResult::Timeout) logger_->error("gripper command: {}", driver_.message());
      if (r != drivers::HandResult::Closed && estop_.latched() != halted) {
        halted = estop_.latched();
        if (halted) r = driver_.stop();
        logger_->warn(halted ? "emergency stop: the hand stopped where it is" : "emergency stop released: commands accepted again");
      }
      drivers::HandState hs;
      if (r != drivers::HandResult::Closed) r = driver_.read(hs);
      {
        std::lock_guard<std::mutex> lock(mutex_);
        if (r == drivers::HandResult::Closed) {
          closed_ = true;
          logger_->error("{}: publishing nothing", driver_.message());
          return;
        }
        if (r == drivers::HandResult::Ok) {
          for (std::size_t i = 0; i < 3; ++i) msg_.finger_rad()[i] = hs.finger_rad[i], msg_.strain()[i] = hs.strain[i], msg_.stalled()[i] = hs.stalled[i];
          msg_.spread_rad(hs.spread_rad);
          msg_.grasped(hs.grasped);
          msg_.moving(false);
          msg_.halted(halted);
          have_state_ = true;
          if (cmd)
            logger_->info("{} (sequence {}) done: fingers {:.3f} {:.3f} {:.3f} rad, spread {:.3f} rad, strain {:.2f} {:.2f} {:.2f}{}",
                          actionName(cmd->action()), cmd->sequence_number(), hs.finger_rad[0], hs.finger_rad[1], hs.finger_rad[2],
                          hs.spread_rad, hs.strain[0], hs.strain[1], hs.strain[2], hs.grasped ? ", grasped" : "");
        } else {
          last_error_ = driver_.message();
        }
      }
      next += std::chrono::duration_cast<std::chrono::steady_clock::duration>(period);
      const auto now = std::chrono::steady_clock::now();
      if (next < now) next = now;  // after a motion: from now, no burst of reads
      std::this_thread::sleep_until(next);
    }
  }

  Logger logger_;
  drivers::Bh8DriverProcessParams params_;
  std::unique_ptr<drivers::SerialPort> port_;
  drivers::Bh8Driver driver_;
  phri::dds::Reader<phri::msg::GripperCommandPubSubType> commands_;
  phri::dds::Writer<phri::msg::GripperStatePubSubType> state_;
  EstopWatch estop_;
  mutable std::mutex mutex_;
  phri::msg::GripperState msg_;
  std::optional<phri::msg::GripperCommand> pending_;
  bool have_state_ = false, closed_ = false;
  std::string last_error_;
  std::uint64_t done_ = 0, failed_ = 0;
  std::atomic<std::uint32_t> bad_commands_{0};
  std::atomic<bool> stop_{false};
  std::thread worker_;
};

}  // namespace

int main(int argc, char** argv) {
  return phri::runComponent(argc, argv, "bh8-driver", [](phri::ProcessContext& ctx) -> std::unique_ptr<phri::Component> {
    return std::make_unique<Bh8DriverComponent>(ctx);
  });
}
