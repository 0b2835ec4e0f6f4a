// Files written atomically: a temporary beside the file, then renamed over it, so a reader never
// sees half a file (run folders, calibrations), and a writer that stops early (an exception, a
// kill) leaves the previous file or none.
#pragma once

#include <fstream>
#include <string>

namespace phri {

void writeFileAtomically(const std::string& file, const std::string& content);

// A file streamed as it is produced (a run's trace), put in place by commit(). Not committed (an
// exception unwound past it): its temporary is removed and the file is left as it was.
class AtomicOfstream : public std::ofstream {
 public:
  AtomicOfstream() = default;
  explicit AtomicOfstream(const std::string& file) { open(file); }
  AtomicOfstream(const AtomicOfstream&) = delete;
  AtomicOfstream& operator=(const AtomicOfstream&) = delete;
  ~AtomicOfstream() override;
  void open(const std::string& file);  // throws std::runtime_error when it cannot
  void commit();                       // flush, close, rename; throws on a failed write
 private:
  std::string file_, tmp_;
};

}  // namespace phri
