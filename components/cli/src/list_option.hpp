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

template <class T>
CLI::Option* addList(CLI::App* app, const std::string& name, std::vector<T>& out, const std::string& help, int count = -1) {
  CLI::Option* o = app->add_option(name, out, help)->delimiter(',')->check(finiteNumber());
  if (count > 0) o->expected(count);
  return o;
}

}  // namespace phri::cli
