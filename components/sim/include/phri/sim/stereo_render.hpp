// The simulator's stereo pair: coloured spheres and capsules (obstacles, targets, a person, a
// handle) and a checkerboard, ray-cast through the same camera model perception uses (distortion
// included), with Lambertian shading, a lighting gain, pixel noise and a per-frame sub-pixel
// jitter of each camera. Per object it also counts the pixels that see it, so tests know what was
// visible and what was occluded. Units: mm, px.
#pragma once

#include "phri/perception/camera.hpp"

#include <opencv2/core.hpp>

#include <Eigen/Geometry>

#include <optional>
#include <random>
#include <vector>

namespace phri::sim {

// The simulator's stereo head: VGA, 50 deg horizontal field of view (fx 686 px), 150 mm baseline,
// mild barrel distortion. config/perception/sim_stereo.yaml is this rig in FileStorage form.
perception::StereoCalibration simulatorRig();

struct RenderCapsule {  // a sphere when a == b
  Eigen::Vector3d a_mm = Eigen::Vector3d::Zero(), b_mm = Eigen::Vector3d::Zero();
  double radius_mm = 50;
  cv::Vec3b bgr{0, 200, 230};
  int id = 0;
};

struct RenderCheckerboard {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // board frame in the scene: corners in its x-y plane
  int inner_cols = 9, inner_rows = 6;
  double square_mm = 30;
};

struct RenderScene {
  std::vector<RenderCapsule> objects;          // in the scene frame ({0})
  std::optional<RenderCheckerboard> board;
};

struct RenderOptions {
  double light_gain = 1.0;                     // lighting variation: scales every colour
  double ambient = 0.55;                       // the share of light from everywhere
  Eigen::Vector3d light_dir{0.3, -0.4, -1.0};  // direction the light travels, scene frame
  double noise_sd = 2.0;                       // per-channel Gaussian pixel noise (8-bit levels)
  double jitter_px = 0.0;                      // each camera shifted by up to +-jitter_px per frame, x and y
  int supersample = 1;                         // rays per pixel side (2: 4 rays, anti-aliased edges)
  bool cull_tiles = true;                      // skip tiles no object can reach (exact; off: ray-cast every pixel)
  bool noise_bank = false;                     // live: one of 8 noise images drawn once (a Gaussian fill costs 6 ms per image)
};

struct RenderCounts {  // per object, indexed as RenderScene::objects
  std::vector<int> visible_left, visible_right;      // pixels where it is the nearest surface
  std::vector<int> unoccluded_left, unoccluded_right;  // pixels whose ray meets it at all
  cv::Mat ids_left, ids_right;                         // CV_16SC1: the nearest object per pixel, -1 none
};

class StereoRenderer {
 public:
  explicit StereoRenderer(const perception::StereoCalibration& calibration, unsigned seed = 1);
  // left_camera_in_scene: the left optical frame in the scene frame. Images are 8-bit BGR.
  void render(const RenderScene& scene, const Eigen::Isometry3d& left_camera_in_scene, const RenderOptions& options,
              cv::Mat& left, cv::Mat& right, RenderCounts* counts = nullptr);
  const perception::StereoCalibration& calibration() const { return calib_; }
  // Restart the noise and jitter streams (a sequence is then reproducible on its own).
  void reseed(unsigned seed) { rng_.seed(seed), noise_rng_ = cv::RNG(seed * 7919u + 1u); }

 private:
  struct Tile {  // kTile x kTile pixels: the ray of its centre and the cone holding all of its rays
    Eigen::Vector3d dir;
    double angle;
  };
  static constexpr int kTile = 16;
  struct Rays {
    int factor = 0;
    std::vector<Eigen::Vector3f> dirs;  // unit rays, camera frame, row-major, factor^2 per pixel
    std::vector<Tile> tiles;            // row-major over the image
    int tiles_x = 0;
    cv::Mat background;                 // CV_32FC3, before the lighting gain
  };
  const Rays& rays(int camera, int factor);
  void renderOne(const RenderScene& scene, const Eigen::Isometry3d& camera_in_scene, const RenderOptions& o,
                 const Rays& rays, const cv::Size& size, cv::Mat& out, std::vector<int>* visible, std::vector<int>* unoccluded,
                 cv::Mat* ids);
  struct Obj {  // an object in the camera frame, with the cone that bounds it
    Eigen::Vector3d a, b, dir_c;
    double r, cos_cone;
    Eigen::Vector3d bgr;
  };
  perception::StereoCalibration calib_;
  Rays rays_[2];
  std::vector<Obj> objs_;
  std::mt19937 rng_;
  cv::RNG noise_rng_;
  cv::Mat noise_, wide_;
  std::vector<cv::Mat> bank_;
  double bank_sd_ = -1;
};

// Checkerboard pairs for calibration: boards at random poses 0.6..1.2 m ahead, between the two
// cameras, tilted up to +-29 deg, anti-aliased (3x3 rays per pixel) with pixel noise.
void renderCalibrationBoards(StereoRenderer& renderer, const RenderCheckerboard& board, int pairs, unsigned seed,
                             std::vector<cv::Mat>& left, std::vector<cv::Mat>& right);

}  // namespace phri::sim
