// List options through CLI11: "--q 0,-10,100" (commas) or "--q 0 -10 100"; each entry a finite
// number, and with count > 0 exactly that many, else CLI11's usage error naming the option.
#pragma once

#include <CLI/CLI.hpp>

#include <cmath>
#include <string>
#include <vector>

namespace phri::cli {

inline const CLI::Validator& finiteNumber() {
  static const CLI::Validator v(
      [](std::string& s) -> std::string {
        std::size_t used = 0;
        double x = 0;
        try { x = std::stod(s, &used); } catch (...) { used = 0; }
        if (used == 0 || used != s.size() || !std::isfinite(x)) return "expected a finite number, got '" + s + "'";
        return {};
      },
      "NUMBER");
  return v;
}

// Seconds in [0, max_s]: CLI11's Range lets NaN through (every comparison with it is false), and
// `--duration nan` ran forever, `-1` silently meant the default.
inline CLI::Validator seconds(double max_s) {
  return CLI::Validator(
      [max_s](std::string& s) -> std::string {
        std::size_t used = 0;
        double x = 0;
        try { x = std::stod(s, &used); } catch (...) { used = 0; }
        if (used == 0 || used != s.size() || !std::isfinite(x) || x < 0 || x > max_s)
          return "expected seconds in [0, " + std::to_string(static_cast<long long>(max_s)) + "], got '" + s + "'";
        return {};
      },
      "SECONDS");
}

// A DDS domain id, or -1 for the default (Fast DDS's ports overflow past 232).
inline const CLI::Validator& domainId() {
  static const CLI::Validator v = CLI::Range(-1, 232).description("DOMAIN");
  return v;
}

template <class T>
CLI::Option* addList(CLI::App* app, const std::string& name, std::vector<T>& out, const std::string& help, int count = -1) {
  CLI::Option* o = app->add_option(name, out, help)->delimiter(',')->check(finiteNumber());
  if (count > 0) o->expected(count);
  return o;
}

}  // namespace phri::cli
