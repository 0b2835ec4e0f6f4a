// phri estop: raise (or, with --reset, release) the latched emergency stop on phri/safety/estop, then
// report which components hold their actuators at rest, from their health.
#include "common_flags.hpp"
#include "exit_codes.hpp"
#include "timing_report.hpp"

#include "phri/core/log.hpp"
#include "phri/core/msg_time.hpp"

#include <phri_msgs/supervisorPubSubTypes.h>

#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <thread>

namespace phri::estop_cli {
namespace {

struct Args {
  cli::DdsFlags dds;
  bool reset = false;
  std::string reason = "operator";
  double wait_s = 3;
};

int run(const Args& a) {
  auto logger = makeLogger("estop", a.dds.log_level);
  dds::Participant participant(a.dds.participant("phri-estop"), logger);
  run_cli::HealthLedger health(participant);
  dds::Writer<phri::msg::EmergencyStopPubSubType> writer(participant, "phri/safety/estop");
  // Sent as soon as a reader matched (the latency of a stop is discovery's first match); then this
  // short-lived participant stays until no new reader matched for 2 s (on a loaded host with
  // real-time loops discovery trickles in over seconds): a reader matched later gets the event
  // from the transient-local history meanwhile (and a raise from phri-supervisor's relay after).
  writer.waitForReaders(1, 0.0, 8.0);
  phri::msg::EmergencyStop ev;
  setTimeNow(ev.header().stamp());
  ev.raise(!a.reset);
  ev.source("phri estop");
  ev.reason(a.reason.substr(0, 128));
  writer.write(ev);  // with no reader yet, the history delivers it to one that matches below
  const int readers = writer.waitForReaders(1, 2.0, 8.0);
  if (readers == 0) {
    std::fprintf(stderr, "phri estop: no component listens to phri/safety/estop on domain %d\n", participant.domainId());
    return cli::kExitFailure;
  }
  // Acknowledgments come with the writer's heartbeats (every few seconds): the components'
  // health below is the confirmation; this only keeps the participant until the event is out.
  const bool acked = writer.waitForAcknowledgments(2.0);
  if (a.wait_s == 0) {
    std::printf("emergency stop %s (%s): sent to %d reader(s)%s\n", a.reset ? "reset" : "raised", a.reason.c_str(), readers,
                acked ? ", acknowledged" : "");
    return cli::kExitOk;
  }
  const bool want = !a.reset;
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(a.wait_s);
  std::map<std::string, phri::msg::ComponentHealth> seen;
  const auto sent = std::chrono::steady_clock::now();
  bool all = false;
  while (std::chrono::steady_clock::now() < until) {
    seen = health.snapshot();
    // Those that command actuators must agree; the others have none to stop.
    int actuators = 0;
    all = true;
    for (const auto& [name, h] : seen) {
      if (h.state() != phri::msg::LIFECYCLE_ACTIVE || !h.commands_actuators()) continue;
      ++actuators;
      if (h.estop_latched() != want) all = false;
    }
    all = all && actuators > 0;
    // Health comes at 1 Hz: the verdict needs one sent after the event.
    if (all && std::chrono::steady_clock::now() - sent > std::chrono::milliseconds(1200)) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  std::printf("emergency stop %s (%s)\n", a.reset ? "reset" : "raised", a.reason.c_str());
  for (const auto& [name, h] : seen)
    if (h.state() == phri::msg::LIFECYCLE_ACTIVE)
      std::printf("  %-20s %s\n", name.c_str(),
                  !h.commands_actuators() ? (h.estop_latched() ? "latched (commands no actuator)" : "running (commands no actuator)")
                  : h.estop_latched()     ? "latched: actuators at rest"
                                          : "running");
  if (seen.empty()) std::printf("  no component answered on this domain\n");
  // Give the reliable writer time to deliver before the participant goes.
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  return all ? cli::kExitOk : cli::kExitFailure;
}

}  // namespace

void addCommands(CLI::App& app, int& rc) {
  static Args a;
  auto* e = app.add_subcommand("estop", "raise the latched emergency stop (or release it with --reset)");
  a.dds.add(e);
  e->add_flag("--reset", a.reset, "release it: components come out of the stop, holding until commanded again");
  e->add_option("--reason", a.reason, "why (logged by every component, shown in health)");
  e->add_option("--wait", a.wait_s, "wait this long for every component's health to agree (s; 0: do not wait)")->check(CLI::Range(0.0, 60.0));
  e->callback([&] { rc = cli::guarded("phri estop", [&] { return run(a); }); });
}

}  // namespace phri::estop_cli
