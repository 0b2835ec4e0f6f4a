// The count of rejected inputs every process keeps (reported in its status and metrics), with the
// rule for which rejections are logged: the first nine, then every thousandth, so a stream of bad
// messages cannot flood the log while none is lost from the count.
#pragma once

#include <cstdint>

namespace phri {

class RejectionCounter {
 public:
  // Counts one; true when this one should be logged.
  bool count() {
    ++total_;
    return total_ < 10 || total_ % 1000 == 0;
  }
  std::uint32_t total() const { return total_; }

 private:
  std::uint32_t total_ = 0;
};

}  // namespace phri
