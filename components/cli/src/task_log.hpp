// A supervised live run (task.supervisor, platform.supervisor_task): every task_status of
// phri-supervisor, into the run folder's task.csv and the final state into metrics.json.
#pragma once

#include "live_recorder.hpp"
#include "phri/core/atomic_file.hpp"

#include <phri_msgs/supervisorPubSubTypes.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <iomanip>
#include <mutex>
#include <sstream>
#include <vector>

namespace phri::run_cli {

struct TaskLog {
  std::mutex mutex;
  std::vector<phri::msg::TaskStatus> states;
  dds::Reader<phri::msg::TaskStatusPubSubType> reader;
  explicit TaskLog(dds::Participant& p)
      : reader(p, "phri/supervisor/task_status", 0, [this](const phri::msg::TaskStatus& m) {
          std::lock_guard<std::mutex> lock(mutex);
          states.push_back(m);
        }) {}
  void write(const std::filesystem::path& out, nlohmann::json& m) {
    std::lock_guard<std::mutex> lock(mutex);
    std::ostringstream csv;
    csv << "wall_s,request_id,task,state,step,detail\n";
    static const char* names[] = {"idle", "running", "succeeded", "failed", "cancelled", "rejected"};
    for (const auto& s : states)
      csv << std::fixed << std::setprecision(3) << seconds(s.header().stamp()) << "," << s.request_id() << "," << s.task().c_str()
          << "," << names[static_cast<int>(s.state())] << "," << s.step().c_str() << ",\"" << s.detail().c_str() << "\"\n";
    writeFileAtomically((out / "task.csv").string(), csv.str());
    m["task_state"] = states.empty() ? nlohmann::json(nullptr) : nlohmann::json(names[static_cast<int>(states.back().state())]);
    m["task_detail"] = states.empty() ? nlohmann::json(nullptr) : nlohmann::json(states.back().detail().c_str());
  }
};


}  // namespace phri::run_cli
