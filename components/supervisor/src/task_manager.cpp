#include "phri/supervisor/task_manager.hpp"

#include <cmath>
#include <sstream>

namespace phri::supervisor {

const char* toString(TaskState s) {
  switch (s) {
    case TaskState::Idle: return "idle";
    case TaskState::Running: return "running";
    case TaskState::Succeeded: return "succeeded";
    case TaskState::Failed: return "failed";
    case TaskState::Cancelled: return "cancelled";
    case TaskState::Rejected: return "rejected";
  }
  return "?";
}

const std::vector<TaskKind>& taskKinds() {
  static const std::vector<TaskKind> kinds = {
      {"guided_walk", "the person leads the robot by its hand (hand-velocity mode; the platform follows through the VES)",
       {{"duration_s", 0, 0, 86400}}, true},
      {"joint_transportation",
       "Fig 6.17: the person leads the robot to the object and lowers the hand; the robot grasps the handle, lifts, carries "
       "it with the person and releases it when they lower the load",
       {{"arrive_drop_mm", 100, 30, 500},
        {"arrive_hold_s", 0.5, 0, 10},
        {"reach_mm", 700, 100, 1200},
        {"tolerance_mm", 20, 1, 200},
        {"lift_mm", 100, 0, 500},
        {"release_drop_mm", 100, 30, 500},
        {"release_hold_s", 0.5, 0, 10},
        {"min_carry_s", 2, 0, 600},
        {"timeout_s", 600, 1, 7200}},
       true},
      {"track_grasp_drop", "Fig 4.9: track a moving target, grasp within tolerance, lift, move, drop",
       {{"tolerance_mm", 20, 1, 200},
        {"goal_x_mm", 550, -1500, 1500},
        {"goal_y_mm", -250, -1500, 1500},
        {"goal_z_mm", -350, -1500, 1500},
        {"lift_mm", 100, 0, 500},
        {"lead_s", 0.5, 0, 5},
        {"attempts", 3, 1, 10},
        {"timeout_s", 90, 1, 3600}},
       true},
      {"fragile_drawing", "Fig 5.3-5.5: hold the contact force along the tool axis while a shape is drawn",
       {{"force_n", 2, 0.5, 20},
        {"band_n", 1, 0.1, 10},
        {"max_force_n", 5, 1, 50},
        {"ax_mm_s", 40, 0, 100},
        {"ay_mm_s", 60, 0, 100},
        {"omega_rad_s", 0.2, 0.01, 2},
        {"duration_s", 31.4, 1, 600},
        {"approach_timeout_s", 30, 1, 300}},
       true},
      {"ready_from_compact", "Fig 6.7: the VES brings the arm from the compact pose to the ready pose while the person holds the hand",
       {{"phi1_deg", 130, 0, 360},
        {"l2_mm", 630, 100, 2000},
        {"tolerance_deg", 5, 0.5, 45},
        {"tolerance_mm", 20, 1, 300},
        {"hold_s", 1, 0, 30},
        {"timeout_s", 30, 1, 600}},
       true},
  };
  return kinds;
}

namespace {
std::string names() {
  std::string s;
  for (const auto& k : taskKinds()) s += (s.empty() ? "" : ", ") + k.name;
  return s;
}
std::string number(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}
}  // namespace

TaskVerdict TaskManager::request(const TaskRequestIn& r, bool estop_latched) {
  TaskVerdict v;
  v.request_id = r.request_id;
  v.task = r.task;
  const auto reject = [&](std::string why) {
    v.state = TaskState::Rejected;
    v.detail = std::move(why);
    return v;
  };
  if (r.cancel) {
    if (!running()) return reject("no task is running");
    current_.state = TaskState::Cancelled;
    current_.detail = "stopped by request " + std::to_string(r.request_id);
    TaskVerdict c = current_;
    c.request_id = r.request_id;
    return c;
  }
  const TaskKind* kind = nullptr;
  for (const auto& k : taskKinds())
    if (k.name == r.task) kind = &k;
  if (!kind) return reject("unknown task '" + r.task + "' (expected one of: " + names() + ")");
  if (running())
    return reject("task '" + current_.task + "' (request " + std::to_string(current_.request_id) +
                  ") is running: stop it first");
  if (estop_latched) return reject("the emergency stop is latched: reset it first (phri estop --reset)");
  if (!kind->available) return reject("task '" + r.task + "' is not available in this build yet");
  std::map<std::string, double> params;
  for (const auto& p : kind->params) params[p.name] = p.default_value;
  for (const auto& [name, value] : r.parameters) {
    const TaskKind::Param* p = nullptr;
    for (const auto& q : kind->params)
      if (q.name == name) p = &q;
    if (!p) {
      std::string known;
      for (const auto& q : kind->params) known += (known.empty() ? "" : ", ") + q.name;
      return reject("task '" + r.task + "': unknown parameter '" + name + "' (expected " +
                    (known.empty() ? std::string("none") : "one of: " + known) + ")");
    }
    if (!std::isfinite(value) || value < p->min || value > p->max)
      return reject("task '" + r.task + "': " + name + ": expected a value in [" + number(p->min) + ", " +
                    number(p->max) + "], got " + number(value));
    params[name] = value;
  }
  current_ = {r.request_id, r.task, TaskState::Running, "start", "", params};
  return current_;
}

std::optional<TaskVerdict> TaskManager::onEstop() {
  if (!running()) return std::nullopt;
  return finish(TaskState::Failed, "aborted by the emergency stop");
}

TaskVerdict TaskManager::finish(TaskState how, const std::string& detail) {
  current_.state = how;
  current_.detail = detail;
  return current_;
}

}  // namespace phri::supervisor
