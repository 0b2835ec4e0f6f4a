#include "phri/core/log.hpp"

#include <spdlog/sinks/stdout_color_sinks.h>

#include <stdexcept>

namespace phri {

spdlog::level::level_enum parseLogLevel(const std::string& level) {
  static const char* names[] = {"trace", "debug", "info", "warn", "error", "critical", "off"};
  for (int i = 0; i < 7; ++i)
    if (level == names[i]) return static_cast<spdlog::level::level_enum>(i);
  throw std::invalid_argument("--log-level: expected one of trace, debug, info, warn, error, "
                              "critical, off, got '" + level + "'");
}

Logger makeLogger(const std::string& component, const std::string& level) {
  auto lvl = parseLogLevel(level);
  Logger logger = spdlog::get(component);
  if (!logger) {
    logger = spdlog::stderr_color_mt(component);
    logger->set_pattern("%H:%M:%S.%e %^%l%$ [%n] %v");
  }
  logger->set_level(lvl);
  return logger;
}

}  // namespace phri
