// Writes a file atomically: a temporary beside it, then renamed over it, so a reader never sees
// half a file (run folders, calibrations).
#pragma once

#include <string>

namespace phri {

void writeFileAtomically(const std::string& file, const std::string& content);

}  // namespace phri
