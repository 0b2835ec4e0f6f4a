#include "phri/core/process.hpp"
#include "phri/core/service_notify.hpp"

#include "phri/core/config.hpp"
#include "phri/core/msg_time.hpp"
#include "phri/core/rate_loop.hpp"

#include <phri_msgs/commonPubSubTypes.h>

#include <CLI/CLI.hpp>

#include <algorithm>
#include <atomic>
#include <csignal>
#include <cstring>
#include <sched.h>
#include <sys/mman.h>
#include <ctime>
#include <iostream>

namespace phri {
namespace {
std::atomic<bool> g_stop{false};
// The middleware's threads run this many SCHED_FIFO levels above the process's loop.
constexpr int kMiddlewarePriorityAbove = 10;
extern "C" void onStopSignal(int) { g_stop.store(true); }

double processCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + ts.tv_nsec * 1e-9;
}

// One histogram into its (sparse) message, in place: after the first health message the sequences
// have their capacity and refilling them does not allocate.
void fillLatency(phri::msg::LatencyStats& out, const std::string& name, const LatencyHistogram& h) {
  if (name != out.name().c_str()) out.name(name);
  out.bucket().clear(), out.bucket_count().clear();
  std::uint64_t total = 0;
  for (int k = 0; k < LatencyHistogram::kBuckets; ++k)
    if (const auto c = h.bucket(k)) {
      out.bucket().push_back(static_cast<std::uint8_t>(k));
      out.bucket_count().push_back(c);
      total += c;
    }
  out.count(total), out.max_us(h.maxUs()), out.max_at_s(h.maxAtSeconds()), out.sum_us(h.sumUs());
}

}  // namespace

bool stopRequested() { return g_stop.load(); }

void installStopHandlers() {
  struct sigaction sa {};
  sa.sa_handler = onStopSignal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

int runComponent(int argc, char** argv, const std::string& name, const ComponentFactory& factory) {
  ProcessOptions opt;
  int domain = -1;
  CLI::App app{"phri-" + name + ": a phri component process"};
  app.add_option("--config", opt.config_file, "component configuration (YAML)")->required();
  app.add_option("--domain", domain, "DDS domain id (default: PHRI_DOMAIN_ID, else 0)");
  app.add_option("--log-level", opt.log_level, "trace, debug, info, warn, error, critical, off");
  app.add_option("--profiles", opt.profiles_file, "Fast DDS XML profiles file");
  app.add_option("--profile", opt.profile, "participant profile in the XML (default: PHRI_PROFILE, else phri)");
  int rt_priority = 0;
  app.add_option("--rt-priority", rt_priority, "SCHED_FIFO priority of the loop (1-99; 0: normal scheduling)")
      ->check(CLI::Range(0, 99));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }

  Logger logger;
  try {
    logger = makeLogger(name, opt.log_level);
    opt.domain_id = dds::resolveDomainId(domain);
    opt.profiles_file = dds::resolveProfilesFile(opt.profiles_file);
  } catch (const std::exception& e) {
    std::cerr << "phri-" << name << ": " << e.what() << "\n";
    return 2;
  }

  installStopHandlers();
  // With --rt-priority, the middleware's threads (reception, event timers, discovery) are created
  // from a SCHED_FIFO thread a few levels above the loops and inherit it: a sample's reception and a
  // deadline event preempt every control loop instead of waiting behind them on a busy host (at
  // normal priority the simulator's receive thread fell behind its own 1 kHz loop and the other
  // processes' loops, so its reader saw a deadline that the wire had met).
  bool rt_ok = rt_priority > 0;
  if (rt_ok) {
    sched_param sp{};
    sp.sched_priority = std::min(99, rt_priority + kMiddlewarePriorityAbove);
    rt_ok = sched_setscheduler(0, SCHED_FIFO, &sp) == 0;
  }
  std::unique_ptr<dds::Participant> participant;
  std::unique_ptr<Component> component;
  try {
    participant = std::make_unique<dds::Participant>(
        dds::ParticipantOptions{opt.domain_id, opt.profiles_file, opt.profile, "phri-" + name}, logger);
    ProcessContext ctx{opt, logger, *participant};
    component = factory(ctx);
  } catch (const config::Error& e) {
    std::cerr << "phri-" << name << ": bad config: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "phri-" << name << ": cannot configure: " << e.what() << "\n";
    return 2;
  }
  logger->info("configured (domain {}, {} Hz)", opt.domain_id, component->rateHz());

  dds::Writer<phri::msg::ComponentHealthPubSubType> health(*participant, "phri/health");
  phri::msg::ComponentHealth h;
  h.component_name(name);
  // The loop's own timing beside its readers' latencies: how late each tick woke after its deadline
  // and how long its step took.
  LatencyHistogram lateness, step_time;
  participant->addLatency("loop/lateness", &lateness);
  participant->addLatency("loop/step", &step_time);
  const auto started = std::chrono::steady_clock::now();
  auto publishHealth = [&](phri::msg::LifecycleState state, std::uint64_t overruns, const std::string& msg) {
    setTimeNow(h.stamp());
    h.state(state);
    h.loop_overruns(static_cast<uint32_t>(overruns));
    h.rejected_inputs(component->rejectedInputs());
    h.deadline_misses(component->deadlineMisses());
    h.message((msg.empty() ? component->healthMessage() : msg).substr(0, 255));
    h.estop_latched(component->estopLatched());
    h.commands_actuators(component->commandsActuators());
    h.uptime_s(std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count());
    h.cpu_s(processCpuSeconds());
    std::size_t i = 0;
    participant->forEachLatency([&](const std::string& n, const LatencyHistogram& hist) {
      if (i >= 32) return;  // the IDL's bound
      if (h.latency().size() <= i) h.latency().emplace_back();
      fillLatency(h.latency()[i++], n, hist);
    });
    h.latency().resize(i);
    health.write(h);
  };

  if (rt_priority > 0) {
    // Real-time scheduling for the control loop, memory locked so no page fault stalls a cycle.
    sched_param sp{};
    sp.sched_priority = rt_priority;
    if (!rt_ok || sched_setscheduler(0, SCHED_FIFO, &sp) != 0 || mlockall(MCL_CURRENT | MCL_FUTURE) != 0)
      logger->warn("--rt-priority {}: not permitted here ({}); running with normal scheduling", rt_priority,
                   std::strerror(errno));
    else
      logger->info("SCHED_FIFO priority {} (middleware threads {}), memory locked", rt_priority,
                   std::min(99, rt_priority + kMiddlewarePriorityAbove));
  }
  int rc = 0;
  ServiceNotifier service;  // systemd Type=notify (nothing without NOTIFY_SOCKET)
  FixedRateLoop loop(component->rateHz());
  std::uint64_t ticks = 0;
  const auto health_every = std::max<std::uint64_t>(1, static_cast<std::uint64_t>(component->rateHz()));
  try {
    component->activate();
    logger->info("active");
    publishHealth(phri::msg::LIFECYCLE_ACTIVE, 0, "");
    service.ready("active");
    if (service.watchdogInterval().count() > 0)
      logger->info("systemd watchdog: fed from the control loop every {} ms", service.watchdogInterval().count() / 2000);
    // Lateness: of the wake-up after the period's deadline (timer), or after the input's arrival
    // (event-driven; after `until` when none came).
    const bool event_driven = component->eventDriven();
    const auto wait_at_most = std::chrono::duration_cast<std::chrono::steady_clock::duration>(1.5 * loop.period());
    auto last_wake = std::chrono::steady_clock::now();
    while (!stopRequested()) {
      std::chrono::steady_clock::time_point due;
      if (event_driven) {
        const auto until = last_wake + wait_at_most;
        due = component->waitForInput(until).value_or(until);
      } else {
        loop.waitNext();
        due = loop.lastDeadline();
      }
      const auto woke = last_wake = std::chrono::steady_clock::now();
      service.watchdog(woke);  // only a loop that runs feeds it
      lateness.record(std::chrono::duration<double, std::micro>(woke - due).count());
      const Step st = component->step();
      step_time.record(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - woke).count());
      if (st == Step::Finished) break;
      if (++ticks % health_every == 0) {
        publishHealth(phri::msg::LIFECYCLE_ACTIVE, loop.overruns(), "");
        if (service.enabled()) service.status("active: " + std::to_string(ticks) + " ticks, " + std::to_string(loop.overruns()) + " overruns");
      }
    }
  } catch (const std::exception& e) {
    component->safeStop();
    logger->critical("stopped after a failure: {}", e.what());
    service.stopping(std::string("failed: ") + e.what());
    publishHealth(phri::msg::LIFECYCLE_FAULT, loop.overruns(), e.what());
    rc = 1;
  }
  if (rc == 0) {
    service.stopping("stopping");
    component->safeStop();
    publishHealth(phri::msg::LIFECYCLE_STOPPED, loop.overruns(), "");
    logger->info("stopped ({} ticks, {} overruns)", ticks, loop.overruns());
  }
  participant->removeLatency(&lateness);
  participant->removeLatency(&step_time);
  return rc;
}

}  // namespace phri
