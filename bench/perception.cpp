// The colour stereo pipeline on one VGA pair (segmentation of 4 classes in both images, blob
// rectification, matching, triangulation) beside OpenCV's StereoSGBM dense disparity on the same
// pair (grey, 128 disparities, 5x5 blocks, rectified by cv::remap first as SGBM needs): the
// baseline the issue names. Both single-threaded (cv::setNumThreads(1)): one core's throughput.
#include "phri/perception/stereo_pipeline.hpp"
#include "phri/perception/tracker.hpp"
#include "phri/scenario/perception_eval.hpp"
#include "phri/sim/stereo_render.hpp"

#include <benchmark/benchmark.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

namespace {
using namespace phri;

struct Pair {
  perception::PerceptionParams params = scenario::evaluationParams();
  perception::StereoCalibration calib = sim::simulatorRig();
  Eigen::Isometry3d cam = perception::cameraInBase(params.neck, perception::NeckState{0, 0.2});
  cv::Mat left, right;
  Pair() {
    cv::setNumThreads(1);
    sim::StereoRenderer ren(calib, 3);
    sim::RenderScene s;
    const cv::Vec3b colours[] = {{200, 60, 20}, {30, 200, 230}, {40, 30, 200}, {40, 190, 40}, {30, 200, 230}};
    const Eigen::Vector3d at[] = {{-200, 0, 900}, {150, 100, 1300}, {500, -50, 2000}, {0, -150, 1100}, {-400, 120, 1700}};
    for (int i = 0; i < 5; ++i) {
      sim::RenderCapsule c;
      c.a_mm = c.b_mm = cam * at[i];
      if (i == 2) c.a_mm = cam * (at[i] - Eigen::Vector3d(0, 250, 0)), c.b_mm = cam * (at[i] + Eigen::Vector3d(0, 250, 0));
      c.radius_mm = i == 2 ? 140 : 50;
      c.bgr = colours[i];
      s.objects.push_back(c);
    }
    ren.render(s, cam, sim::RenderOptions{}, left, right);
  }
};

void BM_ColourStereoPipeline(benchmark::State& st) {
  Pair p;
  perception::StereoPipeline pipe(p.params, p.calib);
  perception::Tracker tracker(p.params.tracking);
  std::vector<perception::Detection> dets;
  double t = 0;
  for (auto _ : st) {
    pipe.detect(p.left, p.right, p.cam, dets);
    tracker.update(dets, t += 1.0 / 30);
    benchmark::DoNotOptimize(dets.data());
  }
  if (dets.size() != 5) st.SkipWithError("expected 5 detections");
  st.counters["pairs_per_s"] = benchmark::Counter(static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ColourStereoPipeline)->Unit(benchmark::kMillisecond);

void BM_StereoSGBM(benchmark::State& st) {
  Pair p;
  const perception::Rectification r = perception::rectify(p.calib);
  const cv::Size size(p.calib.left.width_px, p.calib.left.height_px);
  cv::Mat m1l, m2l, m1r, m2r;
  cv::initUndistortRectifyMap(p.calib.left.K, p.calib.left.distortion, r.R1, r.P1, size, CV_16SC2, m1l, m2l);
  cv::initUndistortRectifyMap(p.calib.right.K, p.calib.right.distortion, r.R2, r.P2, size, CV_16SC2, m1r, m2r);
  auto sgbm = cv::StereoSGBM::create(0, 128, 5, 8 * 25, 32 * 25, 1, 0, 10, 100, 2, cv::StereoSGBM::MODE_SGBM);
  cv::Mat gl, gr, rl, rr, disp;
  for (auto _ : st) {
    cv::cvtColor(p.left, gl, cv::COLOR_BGR2GRAY);
    cv::cvtColor(p.right, gr, cv::COLOR_BGR2GRAY);
    cv::remap(gl, rl, m1l, m2l, cv::INTER_LINEAR);
    cv::remap(gr, rr, m1r, m2r, cv::INTER_LINEAR);
    sgbm->compute(rl, rr, disp);
    benchmark::DoNotOptimize(disp.data);
  }
  st.counters["pairs_per_s"] = benchmark::Counter(static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_StereoSGBM)->Unit(benchmark::kMillisecond);

// What the simulator's images cost (phri-perception renders them live from phri-sim's truth).
void BM_RenderStereoPair(benchmark::State& st) {
  Pair p;
  sim::StereoRenderer ren(p.calib, 3);
  sim::RenderScene s;
  sim::RenderCapsule c;
  c.a_mm = c.b_mm = p.cam * Eigen::Vector3d(0, 0, 1000);
  s.objects.assign(3, c);
  s.objects[1].a_mm = s.objects[1].b_mm = p.cam * Eigen::Vector3d(200, 100, 1300);
  s.objects[2].a_mm = s.objects[2].b_mm = p.cam * Eigen::Vector3d(-300, -100, 800);
  sim::RenderOptions o;
  o.noise_sd = st.range(0);
  o.noise_bank = st.range(1) != 0;
  cv::Mat l, r;
  for (auto _ : st) ren.render(s, p.cam, o, l, r);
}
BENCHMARK(BM_RenderStereoPair)->Args({0, 0})->Args({3, 0})->Args({3, 1})->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
