// phri task start NAME [--param k=v ...] | stop | status: requests to phri-supervisor on
// phri/supervisor/task_request, answered on task_status (the answer to this request is printed).
#include "common_flags.hpp"
#include "exit_codes.hpp"

#include "phri/core/dds.hpp"
#include "phri/core/log.hpp"
#include "phri/core/msg_time.hpp"

#include <phri_msgs/supervisorPubSubTypes.h>

#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <mutex>
#include <random>
#include <thread>

namespace phri::task_cli {
namespace {

const char* stateName(phri::msg::TaskState s) {
  switch (s) {
    case phri::msg::TASK_IDLE: return "idle";
    case phri::msg::TASK_RUNNING: return "running";
    case phri::msg::TASK_SUCCEEDED: return "succeeded";
    case phri::msg::TASK_FAILED: return "failed";
    case phri::msg::TASK_CANCELLED: return "cancelled";
    case phri::msg::TASK_REJECTED: return "rejected";
  }
  return "?";
}

struct Args {
  cli::DdsFlags dds;
  std::string task;
  std::vector<std::string> params;
  double wait_s = 5;
};

// Sends one request (or none, for status) and prints the supervisor's answer to it.
int run(const Args& a, bool cancel, bool status_only) {
  std::vector<std::pair<std::string, double>> params;
  for (const auto& kv : a.params) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0) throw std::invalid_argument("--param " + kv + ": expected NAME=VALUE");
    std::size_t used = 0;
    double v = 0;
    try {
      v = std::stod(kv.substr(eq + 1), &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != kv.size() - eq - 1) throw std::invalid_argument("--param " + kv + ": expected a number after '='");
    params.emplace_back(kv.substr(0, eq), v);
  }
  auto logger = makeLogger("task", a.dds.log_level);
  dds::Participant participant(a.dds.participant("phri-task"), logger);
  std::mutex m;
  std::optional<phri::msg::TaskStatus> answer, latest;
  std::uint32_t id = std::random_device{}() | 1u;
  dds::Reader<phri::msg::TaskStatusPubSubType> status(participant, "phri/supervisor/task_status", 0,
                                                       [&](const phri::msg::TaskStatus& s) {
                                                         std::lock_guard<std::mutex> lock(m);
                                                         latest = s;
                                                         if (s.request_id() == id) answer = s;
                                                       });
  dds::Writer<phri::msg::TaskRequestPubSubType> writer(participant, "phri/supervisor/task_request");
  writer.waitForReaders(1, 0.5, 5.0);  // discovery: the supervisor's reader
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // and our status reader matched to its writer
  if (!status_only) {
    phri::msg::TaskRequest r;
    setTimeNow(r.header().stamp());
    r.request_id(id);
    r.task(a.task.substr(0, 64));
    r.cancel(cancel);
    for (const auto& [k, v] : params) {
      phri::msg::TaskParameter p;
      p.name(k.substr(0, 64));
      p.value(v);
      r.parameters().push_back(p);
    }
    writer.write(r);
    writer.waitForAcknowledgments(2.0);
  }
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(a.wait_s);
  while (std::chrono::steady_clock::now() < until) {
    {
      std::lock_guard<std::mutex> lock(m);
      if (status_only ? latest.has_value() : answer.has_value()) break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  std::lock_guard<std::mutex> lock(m);
  const auto& s = status_only ? latest : answer;
  if (!s) {
    std::fprintf(stderr, "phri task: no answer from phri-supervisor within %.1f s (domain %d)\n", a.wait_s,
                 participant.domainId());
    return cli::kExitFailure;
  }
  const std::string task = s->task().c_str(), step = s->step().c_str(), detail = s->detail().c_str();
  std::printf("task %s: %s%s%s%s%s\n", task.empty() ? "-" : task.c_str(), stateName(s->state()),
              step.empty() ? "" : ", step ", step.c_str(), detail.empty() ? "" : ": ", detail.c_str());
  return s->state() == phri::msg::TASK_REJECTED || s->state() == phri::msg::TASK_FAILED ? cli::kExitFailure : cli::kExitOk;
}

}  // namespace

void addCommands(CLI::App& app, int& rc) {
  static Args a;
  auto* t = app.add_subcommand("task", "start, stop or show the supervisor's task");
  t->require_subcommand(1);
  auto* start = t->add_subcommand("start", "start a task (guided_walk, ...)");
  start->add_option("name", a.task, "task name")->required();
  start->add_option("--param", a.params, "NAME=VALUE (repeatable)");
  auto* stop = t->add_subcommand("stop", "stop the running task");
  auto* status = t->add_subcommand("status", "the current task and its state");
  for (auto* s : {start, stop, status}) {
    a.dds.add(s);
    s->add_option("--wait", a.wait_s, "wait this long for the supervisor's answer (s)")->check(CLI::Range(0.1, 60.0));
  }
  start->callback([&] { rc = cli::guarded("phri task start", [&] { return run(a, false, false); }); });
  stop->callback([&] { rc = cli::guarded("phri task stop", [&] { return run(a, true, false); }); });
  status->callback([&] { rc = cli::guarded("phri task status", [&] { return run(a, false, true); }); });
}

}  // namespace phri::task_cli
