// Fixed-rate loop on the steady clock with absolute deadlines: period errors never accumulate,
// and a late tick is counted as an overrun instead of silently stretching the period.
#pragma once

#include <chrono>
#include <cstdint>
#include <thread>

namespace phri {

class FixedRateLoop {
 public:
  using Clock = std::chrono::steady_clock;

  explicit FixedRateLoop(double rate_hz)
      : period_(std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / rate_hz))),
        next_(Clock::now() + period_) {}

  // Sleeps until the next absolute deadline. If one or more deadlines were already missed,
  // counts them as overruns and re-anchors on the next future deadline (no burst of catch-up ticks).
  void waitNext() {
    const auto now = Clock::now();
    if (now > next_) {
      const auto late = (now - next_) / period_ + 1;
      overruns_ += static_cast<std::uint64_t>(late);
      next_ += period_ * late;
    }
    std::this_thread::sleep_until(next_);
    next_ += period_;
    ++ticks_;
  }

  Clock::duration period() const { return period_; }
  Clock::time_point nextDeadline() const { return next_; }
  // The deadline the last waitNext() waited for (its lateness is now - lastDeadline()).
  Clock::time_point lastDeadline() const { return next_ - period_; }
  double periodSeconds() const { return std::chrono::duration<double>(period_).count(); }
  std::uint64_t overruns() const { return overruns_; }
  std::uint64_t ticks() const { return ticks_; }

 private:
  Clock::duration period_;
  Clock::time_point next_;
  std::uint64_t overruns_ = 0;
  std::uint64_t ticks_ = 0;
};

}  // namespace phri
