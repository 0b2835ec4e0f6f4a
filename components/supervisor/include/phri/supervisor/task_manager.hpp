// Task requests (phri/supervisor/task_request) against what the supervisor can run: one task at a
// time, none during an emergency stop, known names only, parameters checked. Pure: the supervisor
// process turns its verdicts into TaskStatus messages and its tasks into arm modes.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace phri::supervisor {

enum class TaskState { Idle, Running, Succeeded, Failed, Cancelled, Rejected };
const char* toString(TaskState s);

// A task the supervisor knows: its parameters with their defaults and ranges, and whether this
// build runs it (the others are refused with the reason, never faked).
struct TaskKind {
  std::string name;
  std::string summary;
  struct Param {
    std::string name;
    double default_value, min, max;
  };
  std::vector<Param> params;
  bool available = false;
};
const std::vector<TaskKind>& taskKinds();

struct TaskRequestIn {
  std::uint32_t request_id = 0;
  std::string task;
  bool cancel = false;
  std::vector<std::pair<std::string, double>> parameters;
};

struct TaskVerdict {
  std::uint32_t request_id = 0;
  std::string task;
  TaskState state = TaskState::Idle;
  std::string step;    // the running task's step
  std::string detail;  // why it was rejected, failed or ended
  std::map<std::string, double> parameters;  // the running task's, defaults filled in
};

class TaskManager {
 public:
  // A request: the verdict to report (Running, Cancelled or Rejected with the reason).
  TaskVerdict request(const TaskRequestIn& r, bool estop_latched);
  // The emergency stop aborts the running task (Failed: "emergency stop").
  std::optional<TaskVerdict> onEstop();
  // The running task ended by itself.
  TaskVerdict finish(TaskState how, const std::string& detail);
  void setStep(const std::string& step) { current_.step = step; }
  void setDetail(const std::string& detail) { current_.detail = detail; }
  const TaskVerdict& current() const { return current_; }
  bool running() const { return current_.state == TaskState::Running; }

 private:
  TaskVerdict current_;
};

}  // namespace phri::supervisor
