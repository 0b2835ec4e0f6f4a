#include "phri/core/host_stall.hpp"

#include <algorithm>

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

double StallLog::stalledWithin(double t0_s, double t1_s) const {
  double sum = 0;
  for (const auto& s : spans_) sum += std::max(0.0, std::min(t1_s, s.end_s) - std::max(t0_s, s.start_s));
  return sum;
}

bool StallLog::explainsSilence(double end_s, double silence_s, double deadline_s) const {
  const double stalled = stalledWithin(end_s - silence_s, end_s);
  return stalled >= 0.5 * deadline_s && silence_s - stalled < 2.0 * deadline_s;
}

StallWatch::StallWatch() {
  thread_ = std::thread([this] {
    while (running_.load(std::memory_order_relaxed)) {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        log_.tick(nowSeconds());
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  });
}

StallWatch::~StallWatch() { stop(); }

double StallWatch::nowSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

void StallWatch::stop() {
  running_ = false;
  if (thread_.joinable()) thread_.join();
}

StallLog StallWatch::snapshot() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return log_;
}

}  // namespace phri
