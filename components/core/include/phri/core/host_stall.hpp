// Host stalls: spans when the host did not run this process (a VM paused by its hypervisor, a
// machine without a real-time kernel busy elsewhere). Every process on such a host stops at once,
// so a deadline that a stream misses during one says nothing about the software; it is reported
// apart, never hidden. StallLog is the bookkeeping over any one clock (seconds); StallWatch ticks a
// log from a thread of its own on the steady clock.
#pragma once

#include <atomic>
#include <chrono>
#include <cstddef>
#include <mutex>
#include <thread>
#include <vector>

namespace phri {

struct StallSpan {
  double start_s = 0, end_s = 0;  // the span the process did not run
};

class StallLog {
 public:
  // A tick later than tick_s + min_stall_s after the previous one records the gap (less one tick)
  // as a stall. At most max_spans are kept; count() and the totals go on counting past it.
  explicit StallLog(double tick_s = 0.001, double min_stall_s = 0.005, std::size_t max_spans = 4096);

  void tick(double now_s);
  // This log as it would be with a tick at now_s: the gap still open since the last tick counts
  // (a fault judged as the host resumes, before the watch has ticked again, sees the stall).
  StallLog through(double now_s) const;
  // Total stalled time within [t0_s, t1_s].
  double stalledWithin(double t0_s, double t1_s) const;
  // Whether a stream silent for silence_s up to end_s, against its deadline_s, missed it because of
  // the host: the host stalled for at least half the deadline within the silence, and the rest of
  // the silence is under two deadlines (what a consumer needs after a stall: a fresh input, then its
  // next tick); or it stalled for at least kMinExplainingStall_s and the rest of the silence is
  // under the deadline (without the stall the stream would have met it: a 40 ms deadline missed
  // by a step that a 14 ms stall stretched).
  bool explainsSilence(double end_s, double silence_s, double deadline_s) const;
  static constexpr double kMinExplainingStall_s = 0.010;

  // The union of several logs' spans (several CPUs' watches): stalled where any of them was.
  static StallLog merged(const std::vector<const StallLog*>& logs);

  std::size_t count() const { return count_; }
  double longestSeconds() const { return longest_s_; }
  double totalSeconds() const { return total_s_; }
  const std::vector<StallSpan>& spans() const { return spans_; }

 private:
  double tick_s_, min_stall_s_;
  std::size_t max_spans_;
  bool has_last_ = false;
  double last_s_ = 0;
  std::vector<StallSpan> spans_;
  std::size_t count_ = 0;
  double longest_s_ = 0, total_s_ = 0;
};

// One thread per CPU, pinned to it and at the highest real-time priority where permitted, that
// sleeps 1 ms at a time and logs the gaps: a shared VM may stop one virtual CPU alone, and a thread
// of the same process on another CPU would not see it; at that priority only the host stops one.
// Times are steady-clock seconds (nowSeconds()); snapshot() is the union over the CPUs, each with
// its gap still open at the call (StallLog::through).
class StallWatch {
 public:
  StallWatch();
  ~StallWatch();
  StallWatch(const StallWatch&) = delete;
  StallWatch& operator=(const StallWatch&) = delete;

  static double nowSeconds();
  void stop();
  StallLog snapshot() const;

 private:
  mutable std::mutex mutex_;
  std::vector<StallLog> logs_;
  std::atomic<bool> running_{true};
  std::vector<std::thread> threads_;
};

}  // namespace phri
