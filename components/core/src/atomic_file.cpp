#include "phri/core/atomic_file.hpp"

#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace phri {

void writeFileAtomically(const std::string& file, const std::string& content) {
  const std::string tmp = file + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary);
    if (!f) throw std::runtime_error(tmp + ": cannot write");
    f << content;
    if (!f) throw std::runtime_error(tmp + ": write failed");
  }
  if (std::rename(tmp.c_str(), file.c_str()) != 0) throw std::runtime_error(file + ": cannot replace");
}

}  // namespace phri
