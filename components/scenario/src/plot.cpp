#include "phri/scenario/plot.hpp"

#include "phri/kinematics/model.hpp"
#include "phri/scenario/run_folder.hpp"

#include <nlohmann/json.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>

namespace phri::scenario {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {
bool plotsEnabled() { return std::getenv("PHRI_NO_PLOTS") == nullptr; }

// JSON has no inf or NaN: such a sample is written as null and drawn as a gap.
json numbers(const std::vector<double>& v) {
  json a = json::array();
  for (double x : v) a.push_back(std::isfinite(x) ? json(x) : json(nullptr));
  return a;
}

void writeSpec(const std::string& png, const json& spec) { writeFileAtomically(png + ".fig.json", spec.dump(-1, ' ', false, json::error_handler_t::replace)); }
}  // namespace

void plotJointSeries(const std::string& png, const std::string& title, const std::string& unit,
                     const std::vector<double>& t, const std::vector<std::vector<double>>& series,
                     const std::vector<double>& lo, const std::vector<double>& hi) {
  if (!plotsEnabled()) return;
  json s{{"kind", "joints"}, {"title", title}, {"unit", unit}, {"t_s", numbers(t)}, {"lo", numbers(lo)}, {"hi", numbers(hi)}};
  s["series"] = json::array();
  s["labels"] = json::array();
  for (std::size_t j = 0; j < series.size(); ++j) {
    s["series"].push_back(numbers(series[j]));
    s["labels"].push_back("q" + std::to_string(j + 1));
  }
  writeSpec(png, s);
}

void plotSeries(const std::string& png, const std::string& title, const std::string& ylabel,
                const std::vector<double>& t, const std::vector<std::vector<double>>& series,
                const std::vector<std::string>& labels, double band_lo, double band_hi) {
  if (!plotsEnabled()) return;
  json s{{"kind", "series"}, {"title", title}, {"ylabel", ylabel}, {"t_s", numbers(t)}, {"labels", labels},
         {"band", {band_lo, band_hi}}, {"band_label", "target band"}};
  s["series"] = json::array();
  for (const auto& v : series) s["series"].push_back(numbers(v));
  writeSpec(png, s);
}

void plotLatency(const std::string& png, const std::string& title, const std::vector<LatencyPanel>& panels) {
  if (!plotsEnabled()) return;
  json s{{"kind", "latency"}, {"title", title}, {"groups", json::array()}};
  for (const auto& p : panels) {
    json g{{"title", p.title}, {"curves", json::array()}};
    for (const auto& c : p.curves) {
      double total = 0;
      for (double n : c.count) total += n;
      if (total <= 0) continue;
      std::vector<double> us, share;
      double above = total;  // samples in this bucket or later
      for (std::size_t k = 0; k < c.count.size(); ++k) {
        if (c.count[k] <= 0) continue;
        us.push_back(c.upper_us[k]);
        share.push_back(above / total);
        above -= c.count[k];
      }
      g["curves"].push_back({{"label", c.label}, {"us", numbers(us)}, {"share_at_or_above", numbers(share)}});
    }
    s["groups"].push_back(g);
  }
  writeSpec(png, s);
}

void plotTopView(const std::string& png, const std::string& title, const TopView& v) {
  if (!plotsEnabled()) return;
  json s{{"kind", "top_view"}, {"title", title}, {"footprint_radius_mm", v.footprint_radius_mm}};
  s["platform"] = json::array();
  for (const auto& p : v.platform)
    if (std::isfinite(p.x_mm) && std::isfinite(p.y_mm)) s["platform"].push_back({p.x_mm, p.y_mm, p.yaw_rad});
  for (const auto& [key, pts] : {std::pair{"hand", &v.hand}, std::pair{"human", &v.human}}) {
    s[key] = json::array();
    for (const auto& p : *pts)
      if (p.allFinite()) s[key].push_back({p.x(), p.y()});
  }
  s["obstacles"] = json::array();
  for (const auto& o : v.obstacles) {
    switch (o.shape) {
      case sim::GroundShape::Wall:
        s["obstacles"].push_back({{"kind", "wall"}, {"from_mm", o.from_mm}, {"to_mm", o.to_mm}, {"thickness_mm", o.thickness_mm}});
        break;
      case sim::GroundShape::Circle:
        s["obstacles"].push_back({{"kind", "circle"}, {"center_mm", o.center_mm}, {"radius_mm", o.radius_mm}});
        break;
      case sim::GroundShape::Box: {
        const double c = std::cos(o.yaw_deg * kin::kDeg), sn = std::sin(o.yaw_deg * kin::kDeg);
        json corners = json::array();
        for (auto [a, b] : {std::pair{1, 1}, {-1, 1}, {-1, -1}, {1, -1}}) {
          const double lx = 0.5 * a * o.size_mm[0], ly = 0.5 * b * o.size_mm[1];
          corners.push_back({o.center_mm[0] + c * lx - sn * ly, o.center_mm[1] + sn * lx + c * ly});
        }
        s["obstacles"].push_back({{"kind", "box"}, {"corners_mm", corners}});
        break;
      }
    }
  }
  writeSpec(png, s);
}

bool renderFigures(const std::string& dir) {
  if (!plotsEnabled()) return true;
  std::error_code ec;
  const fs::path plotter = fs::canonical("/proc/self/exe", ec).parent_path() / "phri_plot.py";
  if (ec || !fs::exists(plotter)) {
    std::cerr << "phri: no plotter beside the binary (" << plotter.string() << "): figures left as *.fig.json in " << dir << "\n";
    return false;
  }
  // Debian's interpreter, where python3-matplotlib is installed, whatever python3 PATH finds first.
  const std::string python = fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  const pid_t pid = fork();
  if (pid == 0) {
    execlp(python.c_str(), python.c_str(), plotter.c_str(), dir.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  if (pid < 0 || waitpid(pid, &status, 0) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::cerr << "phri: the plotter failed on " << dir << " (figures left as *.fig.json; is python3-matplotlib installed?)\n";
    return false;
  }
  return true;
}

}  // namespace phri::scenario
