#include "phri/core/host_stall.hpp"

#include <algorithm>

#include <pthread.h>
#include <sched.h>
#include <unistd.h>

namespace phri {

StallLog::StallLog(double tick_s, double min_stall_s, std::size_t max_spans)
    : tick_s_(tick_s), min_stall_s_(min_stall_s), max_spans_(max_spans) {
  spans_.reserve(std::min<std::size_t>(max_spans_, 256));
}

void StallLog::tick(double now_s) {
  if (has_last_ && now_s - last_s_ > tick_s_ + min_stall_s_) {
    const StallSpan s{last_s_ + tick_s_, now_s};
    ++count_;
    longest_s_ = std::max(longest_s_, s.end_s - s.start_s);
    total_s_ += s.end_s - s.start_s;
    if (spans_.size() < max_spans_) spans_.push_back(s);
  }
  has_last_ = true;
  last_s_ = now_s;
}

StallLog StallLog::through(double now_s) const {
  StallLog copy = *this;
  if (has_last_ && now_s > last_s_) copy.tick(now_s);
  return copy;
}

double StallLog::stalledWithin(double t0_s, double t1_s) const {
  double sum = 0;
  for (const auto& s : spans_) sum += std::max(0.0, std::min(t1_s, s.end_s) - std::max(t0_s, s.start_s));
  return sum;
}

bool StallLog::explainsSilence(double end_s, double silence_s, double deadline_s) const {
  const double stalled = stalledWithin(end_s - silence_s, end_s);
  // A stall through most of a deadline and what riding through it takes; or a shorter one (10 ms,
  // the shortest the live tests call a stall) without which the deadline would have held.
  return (stalled >= 0.5 * deadline_s && silence_s - stalled < 2.0 * deadline_s) ||
         (stalled >= kMinExplainingStall_s && silence_s - stalled < deadline_s);
}

StallLog StallLog::merged(const std::vector<const StallLog*>& logs) {
  std::vector<StallSpan> all;
  StallLog out(logs.empty() ? 0.001 : logs.front()->tick_s_, logs.empty() ? 0.005 : logs.front()->min_stall_s_);
  for (const auto* l : logs) all.insert(all.end(), l->spans_.begin(), l->spans_.end());
  std::sort(all.begin(), all.end(), [](const StallSpan& a, const StallSpan& b) { return a.start_s < b.start_s; });
  for (const auto& s : all) {
    if (!out.spans_.empty() && s.start_s <= out.spans_.back().end_s) {
      out.spans_.back().end_s = std::max(out.spans_.back().end_s, s.end_s);
    } else {
      out.spans_.push_back(s);
    }
  }
  out.count_ = out.spans_.size();
  for (const auto& s : out.spans_) {
    out.longest_s_ = std::max(out.longest_s_, s.end_s - s.start_s);
    out.total_s_ += s.end_s - s.start_s;
  }
  return out;
}

StallWatch::StallWatch() {
  const long cpus = std::max(1L, sysconf(_SC_NPROCESSORS_ONLN));
  logs_.resize(static_cast<std::size_t>(cpus));
  for (long c = 0; c < cpus; ++c) {
    threads_.emplace_back([this, c] {
      cpu_set_t set;
      CPU_ZERO(&set);
      CPU_SET(static_cast<int>(c), &set);
      pthread_setaffinity_np(pthread_self(), sizeof set, &set);  // best effort, like the priority
      sched_param sp{};
      sp.sched_priority = sched_get_priority_max(SCHED_FIFO);
      pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp);
      while (running_.load(std::memory_order_relaxed)) {
        {
          std::lock_guard<std::mutex> lock(mutex_);
          logs_[static_cast<std::size_t>(c)].tick(nowSeconds());
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
      }
    });
  }
}

StallWatch::~StallWatch() { stop(); }

double StallWatch::nowSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

void StallWatch::stop() {
  running_ = false;
  for (auto& t : threads_)
    if (t.joinable()) t.join();
}

StallLog StallWatch::snapshot() const {
  const double now = nowSeconds();
  std::lock_guard<std::mutex> lock(mutex_);
  // Each CPU's gap still open counts: the thread that raised a fault may run before the watch on
  // its CPU has ticked again after the host resumed (a 15 ms stall in the recorder's log was missed
  // so, and its command-deadline fault counted as the software's).
  std::vector<StallLog> open;
  open.reserve(logs_.size());
  for (const auto& l : logs_) open.push_back(l.through(now));
  std::vector<const StallLog*> logs;
  for (const auto& l : open) logs.push_back(&l);
  return StallLog::merged(logs);
}

}  // namespace phri
