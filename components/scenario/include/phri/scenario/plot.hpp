// The run folders' figures. Each call below writes the figure's content as PNG.fig.json beside
// the PNG; renderFigures(dir) then draws every figure of the folder at once with matplotlib
// (scripts/phri_plot.py, installed as bin/phri_plot.py): axes with ticks and units, legends, tight
// extents, the thesis's layouts. Set PHRI_NO_PLOTS=1 to write no figures at all.
#pragma once

#include "phri/sim/world.hpp"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace phri::scenario {

// Fig 4.4 / 4.8: one panel per joint, the series (in `unit`) against its [lo, hi] limits.
void plotJointSeries(const std::string& png, const std::string& title, const std::string& unit,
                     const std::vector<double>& t, const std::vector<std::vector<double>>& series,
                     const std::vector<double>& lo, const std::vector<double>& hi);
// Labelled curves in one panel, with a band [band_lo, band_hi] (e.g. the contact force's 1-3 N).
void plotSeries(const std::string& png, const std::string& title, const std::string& ylabel,
                const std::vector<double>& t, const std::vector<std::vector<double>>& series,
                const std::vector<std::string>& labels, double band_lo, double band_hi);

// Latency distributions: panels of curves, each the share of samples at or above a latency (log
// axes), from histograms given as bucket upper edges (us) and counts.
struct LatencyCurve {
  std::string label;
  std::vector<double> upper_us;
  std::vector<double> count;
};
struct LatencyPanel {
  std::string title;
  std::vector<LatencyCurve> curves;
};
void plotLatency(const std::string& png, const std::string& title, const std::vector<LatencyPanel>& panels);

// Top view (Fig 6.19): obstacles, platform path and footprints, hand and human paths.
struct TopView {
  std::vector<sim::Pose2> platform;
  std::vector<Eigen::Vector2d> hand, human;
  std::vector<sim::GroundObstacleSpec> obstacles;
  double footprint_radius_mm = 300;
};
void plotTopView(const std::string& png, const std::string& title, const TopView& v);

// Draws every figure written to dir; false (with a warning on stderr) when the plotter could not
// run, in which case the figure files stay for a later `phri_plot.py DIR`.
bool renderFigures(const std::string& dir);

}  // namespace phri::scenario
