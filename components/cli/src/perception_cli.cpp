// phri perception evaluate: the perception campaign (rendered sequences with known ground truth
// through the real pipeline; docs/perception.md). phri calibrate stereo: a stereo calibration from
// checkerboard image pairs (files, live cameras, or rendered by the simulator), refused with the
// reason when the views are too few or the reprojection error is above the bound.
#include "exit_codes.hpp"
#include "phri/perception/stereo_calibration.hpp"
#include "phri/scenario/perception_eval.hpp"
#include "phri/sim/stereo_render.hpp"

#include <CLI/CLI.hpp>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <thread>

namespace phri::perception_cli {
namespace {

struct EvalArgs {
  std::string config, calibration, out;
  unsigned seed = 1;
  int sequences = 200;
  scenario::PerceptionEnvelope env;
  double hfov_deg = 0, baseline_mm = 0;  // 0: the simulator's rig
  double min_recall = 0.99, min_precision = 0.99, max_error_1m = 15, max_error_2m = 40;
};

int evaluate(const EvalArgs& a) {
  perception::PerceptionParams p = a.config.empty() ? scenario::evaluationParams() : perception::loadPerceptionParams(a.config);
  const perception::StereoCalibration c = !a.calibration.empty() ? perception::loadStereoCalibration(a.calibration)
                                          : !p.calibration.empty()  ? perception::loadStereoCalibration(p.calibration)
                                                                    : a.hfov_deg > 0 ? perception::idealStereo(640, 480, a.hfov_deg, a.baseline_mm > 0 ? a.baseline_mm : 150,
                                                                                       {-0.08, 0.015, 0, 0, 0})
                                                                    : sim::simulatorRig();
  const auto s = scenario::evaluatePerception(p, c, a.seed, a.sequences, a.env);
  const std::string table = scenario::toMarkdown(s);
  std::printf("%s", table.c_str());
  if (!a.out.empty()) std::ofstream(a.out) << table;
  std::vector<std::string> failed;
  if (s.recall() < a.min_recall) failed.push_back("detection recall below " + std::to_string(a.min_recall));
  if (s.precision() < a.min_precision) failed.push_back("detection precision below " + std::to_string(a.min_precision));
  if (!(scenario::median(s.track_error_1m_mm) < a.max_error_1m)) failed.push_back("median track error at 1 m not below the bound");
  if (!(scenario::median(s.track_error_2m_mm) < a.max_error_2m)) failed.push_back("median track error at 2 m not below the bound");
  if (s.stale_tracks) failed.push_back("a vanished object outlived the persistence");
  std::string seeds;
  for (std::size_t i = 0; i < s.failing_seeds.size() && i < 20; ++i) seeds += " " + std::to_string(s.failing_seeds[i]);
  std::printf("sequences with a miss, a false detection or a stale track: %zu%s\n", s.failing_seeds.size(), seeds.c_str());
  for (const auto& f : failed) std::fprintf(stderr, "phri perception evaluate: %s\n", f.c_str());
  return failed.empty() ? cli::kExitOk : cli::kExitFailure;
}

struct CalArgs {
  std::string dir, out, board = "9x6";
  std::vector<int> devices;
  int render = 0, pairs = 20;
  unsigned seed = 1;
  double square_mm = 30, max_error_px = 0.3;
  int min_pairs = 8;
};

perception::CheckerboardSpec boardOf(const CalArgs& a) {
  perception::CheckerboardSpec b;
  char x = 0;
  if (std::sscanf(a.board.c_str(), "%d%c%d", &b.inner_cols, &x, &b.inner_rows) != 3 || x != 'x' || b.inner_cols < 2 ||
      b.inner_rows < 2)
    throw std::invalid_argument("--board: expected COLSxROWS inner corners, got '" + a.board + "'");
  b.square_mm = a.square_mm;
  return b;
}

int calibrate(const CalArgs& a) {
  const perception::CheckerboardSpec board = boardOf(a);
  std::vector<cv::Mat> left, right;
  std::vector<std::string> names;
  if (!a.dir.empty()) {  // left_*.png with right_*.png of the same suffix
    std::vector<std::string> files;
    for (const auto& e : std::filesystem::directory_iterator(a.dir)) {
      const std::string n = e.path().filename().string();
      if (n.rfind("left_", 0) == 0) files.push_back(n);
    }
    std::sort(files.begin(), files.end());
    if (files.empty()) throw std::invalid_argument("--images: no left_*.png in " + a.dir);
    for (const auto& f : files) {
      const std::string r = "right_" + f.substr(5);
      left.push_back(cv::imread((std::filesystem::path(a.dir) / f).string(), cv::IMREAD_COLOR));
      right.push_back(cv::imread((std::filesystem::path(a.dir) / r).string(), cv::IMREAD_COLOR));
      names.push_back(f + " + " + r);
    }
  } else if (a.devices.size() == 2) {
    cv::VideoCapture l(a.devices[0], cv::CAP_V4L2), r(a.devices[1], cv::CAP_V4L2);
    if (!l.isOpened()) throw std::runtime_error("camera device " + std::to_string(a.devices[0]) + " (left) cannot be opened");
    if (!r.isOpened()) throw std::runtime_error("camera device " + std::to_string(a.devices[1]) + " (right) cannot be opened");
    for (int i = 0; i < a.pairs; ++i) {
      cv::Mat fl, fr;
      l >> fl, r >> fr;
      left.push_back(fl), right.push_back(fr), names.push_back("grab " + std::to_string(i));
      std::this_thread::sleep_for(std::chrono::milliseconds(500));  // time to move the board
    }
  } else if (a.render > 0) {  // the simulator's rig, boards 0.6..1.2 m ahead
    sim::StereoRenderer ren(sim::simulatorRig(), a.seed);
    sim::RenderCheckerboard b;
    b.inner_cols = board.inner_cols, b.inner_rows = board.inner_rows, b.square_mm = board.square_mm;
    sim::renderCalibrationBoards(ren, b, a.render, a.seed, left, right);
    for (int i = 0; i < a.render; ++i) names.push_back("rendered " + std::to_string(i));
  } else {
    throw std::invalid_argument("expected one of --images DIR, --cameras LEFT RIGHT or --render N");
  }
  perception::StereoCalibrationOptions o;
  o.board = board, o.max_error_px = a.max_error_px, o.min_pairs = a.min_pairs;
  const auto res = perception::calibrateStereo(left, right, o, names);
  for (const auto& s : res.skipped) std::printf("skipped %s\n", s.c_str());
  std::printf("pairs used %d; reprojection error left %.3f px, right %.3f px, stereo %.3f px\n", res.pairs_used, res.left_error_px,
              res.right_error_px, res.stereo_error_px);
  if (!res.ok) {
    std::fprintf(stderr, "phri calibrate stereo: refused: %s; %s not written\n", res.reason.c_str(), a.out.c_str());
    return cli::kExitFailure;
  }
  perception::saveStereoCalibration(res.calibration, a.out);
  std::printf("fx %.2f fy %.2f px, baseline %.2f mm; wrote %s\n", res.calibration.left.K(0, 0), res.calibration.left.K(1, 1),
              cv::norm(res.calibration.T), a.out.c_str());
  return cli::kExitOk;
}

}  // namespace

void addCommands(CLI::App& app, int& rc) {
  static EvalArgs e;
  auto* p = app.add_subcommand("perception", "stereo perception tools");
  p->require_subcommand(1);
  auto* ev = p->add_subcommand("evaluate", "the perception campaign: rendered sequences with ground truth through the pipeline");
  ev->add_option("--config", e.config, "perception YAML (default: the built-in classes)")->check(CLI::ExistingFile);
  ev->add_option("--calibration", e.calibration, "stereo calibration (default: the config's, else the simulator's rig)")
      ->check(CLI::ExistingFile);
  ev->add_option("--hfov", e.hfov_deg, "instead of the simulator's rig: an ideal one with this horizontal field of view (deg)")
      ->check(CLI::Range(20.0, 120.0));
  ev->add_option("--baseline", e.baseline_mm, "that ideal rig's baseline (mm, default 150)")->check(CLI::Range(20.0, 1000.0));
  ev->add_option("--sequences", e.sequences, "random sequences")->check(CLI::Range(1, 100000));
  ev->add_option("--seed", e.seed, "first seed");
  ev->add_option("--frames", e.env.frames, "frames per sequence (30 Hz)")->check(CLI::Range(1, 10000));
  ev->add_option("--jitter-px", e.env.jitter_px, "each camera shifted by up to +-J px per frame")->check(CLI::Range(0.0, 5.0));
  ev->add_option("--noise", e.env.noise_sd, "pixel noise (8-bit levels)")->check(CLI::Range(0.0, 50.0));
  ev->add_option("--max-speed", e.env.max_speed_mm_s, "object speed bound (mm/s)")->check(CLI::Range(0.0, 3000.0));
  ev->add_flag("--explain", e.env.explain, "print every miss, false detection and stale track with the scene");
  ev->add_option("--out", e.out, "write the table (Markdown) here");
  ev->callback([&rc] { rc = cli::guarded("phri perception evaluate", [] { return evaluate(e); }); });

  static CalArgs c;
  CLI::App* cal = app.get_subcommand("calibrate");
  auto* st = cal->add_subcommand("stereo", "stereo calibration from checkerboard image pairs");
  st->add_option("--out", c.out, "calibration (OpenCV FileStorage YAML) to write")->required();
  st->add_option("--images", c.dir, "folder of left_*.png and right_*.png pairs")->check(CLI::ExistingDirectory);
  st->add_option("--cameras", c.devices, "two V4L2 device indices (left right)")->expected(2);
  st->add_option("--pairs", c.pairs, "pairs to grab from the cameras")->check(CLI::Range(1, 500));
  st->add_option("--render", c.render, "render N pairs of the simulator's rig instead")->check(CLI::Range(1, 500));
  st->add_option("--seed", c.seed, "seed of the rendered boards");
  st->add_option("--board", c.board, "inner corners, COLSxROWS");
  st->add_option("--square-mm", c.square_mm, "square size (mm)")->check(CLI::PositiveNumber);
  st->add_option("--min-pairs", c.min_pairs, "refuse with fewer usable pairs")->check(CLI::Range(3, 500));
  st->add_option("--max-error", c.max_error_px, "refuse above this RMS reprojection error (px)")->check(CLI::PositiveNumber);
  st->callback([&rc] { rc = cli::guarded("phri calibrate stereo", [] { return calibrate(c); }); });
}

}  // namespace phri::perception_cli
