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

  // Sleeps until the next absolute deadline. A deadline that already passed is served at once, late
  // (its lateness is now - lastDeadline()), and counted as an overrun; deadlines a whole period or
  // more older are skipped and counted too (no burst of catch-up ticks). Skipping the late one as
  // well, as this loop once did, turned any tick that overran by a microsecond into a silence of two
  // periods: exactly the 2-period DDS deadline of a command stream.
  void waitNext() {
    const auto now = Clock::now();
    if (now > next_) {
      const auto skipped = (now - next_) / period_;
      overruns_ += static_cast<std::uint64_t>(skipped) + 1;
      next_ += period_ * skipped;
    } else {
      std::this_thread::sleep_until(next_);
    }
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
