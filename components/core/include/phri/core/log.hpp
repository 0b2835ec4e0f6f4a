// One spdlog logger per component; the level comes from --log-level.
#pragma once

#include <spdlog/spdlog.h>

#include <memory>
#include <string>

namespace phri {

using Logger = std::shared_ptr<spdlog::logger>;

// Returns the component's logger (created on first use, to stderr), set to `level`
// ("trace", "debug", "info", "warn", "error", "critical", "off"). Throws on an unknown level.
Logger makeLogger(const std::string& component, const std::string& level = "info");
spdlog::level::level_enum parseLogLevel(const std::string& level);

}  // namespace phri
