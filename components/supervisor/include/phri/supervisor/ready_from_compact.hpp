// The compact-to-ready transformation (Fig 6.7) as a task: the arm follows the person's hand
// (hand-velocity mode) while phri-base-control's VES moves the platform until the arm is in its
// desired pose; the task watches the VES state and succeeds when phi1 and L2 have held within
// tolerance of the ready pose for hold_s. Pure: the supervisor process puts it on the topics.
#pragma once

#include <string>

namespace phri::supervisor {

struct ReadyFromCompactParams {
  double phi1_deg = 130, l2_mm = 630;  // the ready pose (the VES's desired values, Table C.3)
  double tolerance_deg = 5, tolerance_mm = 20;
  double hold_s = 1;
  double timeout_s = 30;
  double missing_s = 0.5;  // the VES state missing this long: failed
};

struct VesSample {
  double t_s = 0;
  bool valid = false;
  double phi1_rad = 0, l2_mm = 0;
};

enum class ReadyResult { Running, Succeeded, Failed };

class ReadyFromCompact {
 public:
  explicit ReadyFromCompact(const ReadyFromCompactParams& p) : p_(p) {}
  void start(double t_s);
  ReadyResult step(const VesSample& v);
  const std::string& detail() const { return detail_; }

 private:
  ReadyFromCompactParams p_;
  double started_s_ = 0, within_since_s_ = -1, last_valid_s_ = 0;
  ReadyResult result_ = ReadyResult::Running;
  std::string detail_;
};

}  // namespace phri::supervisor
