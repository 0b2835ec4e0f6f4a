// Writers on one topic whose samples interleave. A sample from another writer than the previous
// one is a switch; one switch is a handover (a controller restarted after a killed one, whose proxy
// may stay matched and even "alive" for a while), two within the window are two writers commanding
// at once (so a writer that lasts less than a window before the next takes over counts as
// interleaving). While interleaving lasts (one window after the last such switch), count() is the writers
// that delivered a sample in the window; otherwise 1. Tracks at most 4 writers (a new one replaces
// the one silent longest). No allocation.
#pragma once

#include <array>
#include <chrono>
#include <utility>

namespace phri {

template <class Handle, class Clock = std::chrono::steady_clock>
class WriterSwitches {
 public:
  using TimePoint = typename Clock::time_point;
  explicit WriterSwitches(typename Clock::duration window = std::chrono::milliseconds(100)) : window_(window) {}

  // A sample from `h` taken at `now`; returns count().
  int sample(const Handle& h, TimePoint now) {
    bool known = false;
    for (auto& w : writers_)
      if (w.used && w.handle == h) w.last = now, known = true;
    if (!known) {
      Slot* oldest = &writers_[0];
      for (auto& w : writers_)
        if (!w.used || (oldest->used && w.last < oldest->last)) oldest = &w;
      *oldest = {h, now, true};
    }
    if (has_previous_ && !(previous_ == h)) {
      if (switched_ && now - last_switch_ < window_) interleaving_until_ = now + window_, interleaving_ = true;
      last_switch_ = now, switched_ = true;
    }
    previous_ = h, has_previous_ = true;
    count_ = 1;
    if (interleaving_ && now < interleaving_until_) {
      count_ = 0;
      for (const auto& w : writers_) count_ += w.used && now - w.last < window_ ? 1 : 0;
    }
    return count_;
  }
  int count() const { return count_; }

 private:
  struct Slot {
    Handle handle{};
    TimePoint last{};
    bool used = false;
  };
  typename Clock::duration window_;
  std::array<Slot, 4> writers_{};
  Handle previous_{};
  bool has_previous_ = false, switched_ = false, interleaving_ = false;
  TimePoint last_switch_{}, interleaving_until_{};
  int count_ = 0;
};

}  // namespace phri
