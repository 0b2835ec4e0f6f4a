#include "phri/core/atomic_file.hpp"

#include <cstdio>
#include <stdexcept>

namespace phri {

void writeFileAtomically(const std::string& file, const std::string& content) {
  AtomicOfstream f(file);
  f << content;
  f.commit();
}

void AtomicOfstream::open(const std::string& file) {
  file_ = file, tmp_ = file + ".tmp";
  std::ofstream::open(tmp_, std::ios::binary | std::ios::trunc);
  if (!is_open()) throw std::runtime_error(tmp_ + ": cannot write");
}

void AtomicOfstream::commit() {
  if (tmp_.empty()) return;
  flush();
  const bool ok = static_cast<bool>(*this);
  close();
  if (!ok) {
    std::remove(tmp_.c_str());
    throw std::runtime_error(tmp_ + ": write failed");
  }
  if (std::rename(tmp_.c_str(), file_.c_str()) != 0) throw std::runtime_error(file_ + ": cannot replace");
  tmp_.clear();
}

AtomicOfstream::~AtomicOfstream() {
  if (tmp_.empty()) return;
  close();
  std::remove(tmp_.c_str());
}

}  // namespace phri
