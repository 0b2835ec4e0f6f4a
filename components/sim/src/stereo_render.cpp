#include "phri/sim/stereo_render.hpp"

#include <opencv2/calib3d.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace phri::sim {

namespace {

// Nearest hit of a ray (origin o, unit direction d) with a capsule; t < 0: none. n: surface normal.
double hitCapsule(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                  double r, Eigen::Vector3d* n) {
  const Eigen::Vector3d ba = b - a, oa = o - a;
  const double baba = ba.dot(ba);
  auto sphere = [&](const Eigen::Vector3d& c) {
    const Eigen::Vector3d oc = o - c;
    const double bb = oc.dot(d), cc = oc.dot(oc) - r * r, h = bb * bb - cc;
    if (h < 0) return -1.0;
    return -bb - std::sqrt(h);
  };
  double t = -1;
  if (baba < 1e-12) {
    t = sphere(a);
    if (t > 0 && n) *n = (o + t * d - a) / r;
    return t;
  }
  const double bard = ba.dot(d), baoa = ba.dot(oa), rdoa = d.dot(oa), oaoa = oa.dot(oa);
  const double A = baba - bard * bard, B = baba * rdoa - baoa * bard, C = baba * oaoa - baoa * baoa - r * r * baba;
  const double h = B * B - A * C;
  if (h >= 0 && A > 1e-12) {
    const double tc = (-B - std::sqrt(h)) / A;
    const double y = baoa + tc * bard;
    if (y > 0 && y < baba && tc > 0) {
      if (n) *n = (oa + tc * d - ba * (y / baba)) / r;
      return tc;
    }
  }
  const double ta = sphere(a), tb = sphere(b);
  const Eigen::Vector3d* c = nullptr;
  if (ta > 0 && (tb <= 0 || ta < tb)) t = ta, c = &a;
  else if (tb > 0) t = tb, c = &b;
  if (t > 0 && n) *n = (o + t * d - *c) / r;
  return t;
}

// Whether a ray cone (unit axis u from the origin, half angle a) can meet a capsule: the closest
// points of the axis (s >= 0) and the segment are within r plus the cone's width there.
bool rayNearCapsule(const Eigen::Vector3d& u, double a, const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, double r) {
  const Eigen::Vector3d v = p1 - p0;
  const double vv = v.dot(v), uv = u.dot(v), up = u.dot(p0), vp = v.dot(p0);
  double s = 0, t = 0;
  const double den = vv - uv * uv;  // |u| = 1
  if (vv < 1e-12) {
    s = std::max(0.0, up);
  } else {
    t = den > 1e-12 ? std::clamp((uv * up - vp) / den, 0.0, 1.0) : 0.0;
    s = std::max(0.0, up + t * uv);
    t = std::clamp((s * uv - vp) / vv, 0.0, 1.0);  // re-project once after clamping s
    s = std::max(0.0, up + t * uv);
  }
  const double dist = (s * u - (p0 + t * v)).norm();
  return dist <= r + s * std::tan(a) * 1.05 + 1.0;
}

// A grey, unsaturated background with a soft gradient (never any class's colour).
double backgroundGrey(const Eigen::Vector3d& d, int x, int y) { return 95 + 40 * d.y() + 15 * std::sin(0.02 * x) * std::cos(0.03 * y); }

}  // namespace

perception::StereoCalibration simulatorRig() {
  perception::StereoCalibration c = perception::idealStereo(640, 480, 50, 150, {-0.08, 0.015, 0, 0, 0});
  c.source = "the simulator's rig";
  return c;
}

StereoRenderer::StereoRenderer(const perception::StereoCalibration& calibration, unsigned seed)
    : calib_(calibration), rng_(seed), noise_rng_(seed * 7919u + 1u) {}

const StereoRenderer::Rays& StereoRenderer::rays(int camera, int factor) {
  Rays& r = rays_[camera];
  if (r.factor == factor) return r;
  const perception::CameraIntrinsics& cam = camera == 0 ? calib_.left : calib_.right;
  std::vector<cv::Point2f> px;
  px.reserve(static_cast<std::size_t>(cam.width_px * cam.height_px * factor * factor));
  for (int y = 0; y < cam.height_px; ++y)
    for (int x = 0; x < cam.width_px; ++x)
      for (int sy = 0; sy < factor; ++sy)
        for (int sx = 0; sx < factor; ++sx)
          px.emplace_back(static_cast<float>(x + (sx + 0.5) / factor - 0.5), static_cast<float>(y + (sy + 0.5) / factor - 0.5));
  std::vector<cv::Point2f> norm;
  cv::undistortPoints(px, norm, cam.K, cam.distortion, cv::noArray(), cv::noArray(),
                      cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 20, 1e-6));
  r.dirs.resize(norm.size());
  for (std::size_t i = 0; i < norm.size(); ++i) r.dirs[i] = Eigen::Vector3f(norm[i].x, norm[i].y, 1.0f).normalized();
  r.factor = factor;
  // Tiles: a ray of a tile lies within `angle` of its centre ray (an object's cone that misses this
  // cone misses every pixel of the tile).
  const int w = cam.width_px, h = cam.height_px, ff = factor * factor;
  r.tiles_x = (w + kTile - 1) / kTile;
  r.tiles.clear();
  for (int ty = 0; ty < h; ty += kTile)
    for (int tx = 0; tx < w; tx += kTile) {
      const int cx = std::min(w - 1, tx + kTile / 2), cy = std::min(h - 1, ty + kTile / 2);
      Tile t;
      t.dir = r.dirs[static_cast<std::size_t>((cy * w + cx) * ff)].cast<double>();
      double cosmin = 1;
      for (int y = ty; y < std::min(h, ty + kTile); ++y)
        for (int x = tx; x < std::min(w, tx + kTile); ++x)
          for (int s = 0; s < ff; ++s)
            cosmin = std::min(cosmin, t.dir.dot(r.dirs[static_cast<std::size_t>((y * w + x) * ff + s)].cast<double>()));
      t.angle = std::acos(std::clamp(cosmin, -1.0, 1.0)) + 1e-6;
      r.tiles.push_back(t);
    }
  r.background.create(h, w, CV_32FC3);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      double g = 0;
      for (int s = 0; s < ff; ++s) g += backgroundGrey(r.dirs[static_cast<std::size_t>((y * w + x) * ff + s)].cast<double>(), x, y);
      g /= ff;
      r.background.at<cv::Vec3f>(y, x) = cv::Vec3f(static_cast<float>(g), static_cast<float>(g + 3), static_cast<float>(g + 6));
    }
  return r;
}

void StereoRenderer::render(const RenderScene& scene, const Eigen::Isometry3d& left_in_scene, const RenderOptions& o,
                            cv::Mat& left, cv::Mat& right, RenderCounts* counts) {
  const int f = std::max(1, o.supersample);
  const cv::Size size(calib_.left.width_px, calib_.left.height_px);
  // The right camera in the left one: x_r = R x_l + T.
  Eigen::Matrix3d R;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) R(i, j) = calib_.R(i, j);
  Eigen::Isometry3d right_in_left = Eigen::Isometry3d::Identity();
  right_in_left.linear() = R.transpose();
  right_in_left.translation() = -R.transpose() * Eigen::Vector3d(calib_.T[0], calib_.T[1], calib_.T[2]);
  // The jitter: a sub-pixel shift of each image is a small rotation of its camera.
  std::uniform_real_distribution<double> jit(-o.jitter_px, o.jitter_px);
  auto jittered = [&](const Eigen::Isometry3d& cam, double fx) {
    if (o.jitter_px <= 0) return cam;
    Eigen::Isometry3d j = Eigen::Isometry3d::Identity();
    j.linear() = (Eigen::AngleAxisd(jit(rng_) / fx, Eigen::Vector3d::UnitY()) *
                  Eigen::AngleAxisd(-jit(rng_) / fx, Eigen::Vector3d::UnitX())).toRotationMatrix();
    return cam * j;
  };
  const Eigen::Isometry3d lc = jittered(left_in_scene, calib_.left.K(0, 0));
  const Eigen::Isometry3d rc = jittered(left_in_scene * right_in_left, calib_.right.K(0, 0));
  if (counts) {
    const std::size_t n = scene.objects.size();
    counts->visible_left.assign(n, 0), counts->visible_right.assign(n, 0);
    counts->unoccluded_left.assign(n, 0), counts->unoccluded_right.assign(n, 0);
  }
  renderOne(scene, lc, o, rays(0, f), size, left, counts ? &counts->visible_left : nullptr, counts ? &counts->unoccluded_left : nullptr,
            counts ? &counts->ids_left : nullptr);
  renderOne(scene, rc, o, rays(1, f), size, right, counts ? &counts->visible_right : nullptr,
            counts ? &counts->unoccluded_right : nullptr, counts ? &counts->ids_right : nullptr);
}

void StereoRenderer::renderOne(const RenderScene& scene, const Eigen::Isometry3d& cam, const RenderOptions& o, const Rays& rays,
                               const cv::Size& size, cv::Mat& out, std::vector<int>* visible, std::vector<int>* unoccluded,
                               cv::Mat* ids) {
  out.create(size, CV_8UC3);
  if (ids) ids->create(size, CV_16SC1);
  const int f = rays.factor, ff = f * f;
  // Everything in the camera frame (a member: no allocation per frame once grown).
  std::vector<Obj>& objs = objs_;
  objs.clear();
  const Eigen::Isometry3d inv = cam.inverse();
  for (const RenderCapsule& c : scene.objects) {
    Obj k;
    k.a = inv * c.a_mm, k.b = inv * c.b_mm, k.r = c.radius_mm;
    const Eigen::Vector3d mid = 0.5 * (k.a + k.b);
    const double bound = 0.5 * (k.b - k.a).norm() + k.r, dist = mid.norm();
    k.dir_c = mid / std::max(dist, 1e-9);
    k.cos_cone = dist > bound ? std::cos(std::asin(bound / dist)) : -2.0;  // inside the bound: test every ray
    k.bgr = Eigen::Vector3d(c.bgr[0], c.bgr[1], c.bgr[2]);
    objs.push_back(k);
  }
  const Eigen::Vector3d light = -(inv.linear() * o.light_dir).normalized();  // toward the light
  Eigen::Isometry3d board_inv = Eigen::Isometry3d::Identity();
  if (scene.board) board_inv = (cam.inverse() * scene.board->pose).inverse();
  const Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  // Without a board, a tile no object's cone reaches is the background: copied, not ray-cast.
  for (int ty = 0; ty < size.height; ty += kTile)
    for (int tx = 0; tx < size.width; tx += kTile) {
      const Tile& tile = rays.tiles[static_cast<std::size_t>((ty / kTile) * rays.tiles_x + tx / kTile)];
      bool any = scene.board.has_value() || !o.cull_tiles;
      for (const Obj& k : objs) {
        if (any) break;
        if (k.cos_cone < -1.0) any = true;
        else if (std::acos(std::clamp(tile.dir.dot(k.dir_c), -1.0, 1.0)) < std::acos(k.cos_cone) + tile.angle)
          any = rayNearCapsule(tile.dir, tile.angle, k.a, k.b, k.r);  // the cone only bounds a long link loosely
      }
      const cv::Rect rt(tx, ty, std::min(kTile, size.width - tx), std::min(kTile, size.height - ty));
      if (!any) {
        rays.background(rt).convertTo(out(rt), CV_8UC3, o.light_gain);
        if (ids) (*ids)(rt).setTo(-1);
        continue;
      }
  for (int y = rt.y; y < rt.y + rt.height; ++y) {
    cv::Vec3b* row = out.ptr<cv::Vec3b>(y);
    for (int x = rt.x; x < rt.x + rt.width; ++x) {
      Eigen::Vector3d acc = Eigen::Vector3d::Zero();
      int nearest_obj = -1;
      for (int s = 0; s < ff; ++s) {
        const Eigen::Vector3d d = rays.dirs[static_cast<std::size_t>((y * size.width + x) * ff + s)].cast<double>();
        double best = std::numeric_limits<double>::infinity();
        int hit = -1;
        Eigen::Vector3d n = Eigen::Vector3d::UnitZ(), nb = Eigen::Vector3d::UnitZ();
        for (std::size_t i = 0; i < objs.size(); ++i) {
          const Obj& k = objs[i];
          if (d.dot(k.dir_c) < k.cos_cone) continue;
          const double t = hitCapsule(origin, d, k.a, k.b, k.r, &nb);
          if (t <= 0) continue;
          if (unoccluded && s == 0) ++(*unoccluded)[i];
          if (t < best) best = t, hit = static_cast<int>(i), n = nb;
        }
        Eigen::Vector3d colour = Eigen::Vector3d::Zero();
        bool on_board = false;
        if (scene.board) {
          // The ray in the board frame; the board is its z = 0 plane.
          const Eigen::Vector3d ob = board_inv.translation(), db = board_inv.linear() * d;
          if (std::abs(db.z()) > 1e-9) {
            const double t = -ob.z() / db.z();
            if (t > 0 && t < best) {
              const Eigen::Vector3d p = ob + t * db;
              const double sq = scene.board->square_mm;
              const double u = p.x() / sq + 1, v = p.y() / sq + 1;  // squares from the board's outer corner
              const int cols = scene.board->inner_cols + 1, rows = scene.board->inner_rows + 1;
              if (u >= -1 && v >= -1 && u < cols + 1 && v < rows + 1) {  // one white square of margin
                const bool inside = u >= 0 && v >= 0 && u < cols && v < rows;
                const bool black = inside && ((static_cast<int>(std::floor(u)) + static_cast<int>(std::floor(v))) % 2 == 0);
                colour = Eigen::Vector3d::Constant(black ? 25.0 : 225.0);
                on_board = true;
                hit = -1;
              }
            }
          }
        }
        if (!on_board) {
          if (hit >= 0) {
            const double shade = o.ambient + (1 - o.ambient) * std::max(0.0, n.dot(light));
            colour = objs[static_cast<std::size_t>(hit)].bgr * shade;
            if (s == 0) nearest_obj = hit;
          } else {
            const double g = backgroundGrey(d, x, y);
            colour = Eigen::Vector3d(g, g + 3, g + 6);
          }
        }
        acc += colour;
      }
      if (visible && nearest_obj >= 0) ++(*visible)[static_cast<std::size_t>(nearest_obj)];
      if (ids) ids->at<short>(y, x) = static_cast<short>(nearest_obj);
      acc *= o.light_gain / ff;
      row[x] = cv::Vec3b(cv::saturate_cast<uchar>(acc[0]), cv::saturate_cast<uchar>(acc[1]), cv::saturate_cast<uchar>(acc[2]));
    }
  }
    }
  if (o.noise_sd > 0) {
    const cv::Mat* noise = &noise_;
    if (o.noise_bank) {
      if (bank_sd_ != o.noise_sd) {
        bank_.assign(8, cv::Mat());
        for (auto& m : bank_) m.create(size, CV_16SC3), noise_rng_.fill(m, cv::RNG::NORMAL, cv::Scalar::all(0), cv::Scalar::all(o.noise_sd));
        bank_sd_ = o.noise_sd;
      }
      noise = &bank_[static_cast<std::size_t>(rng_() % bank_.size())];
    } else {
      noise_.create(size, CV_16SC3);
      noise_rng_.fill(noise_, cv::RNG::NORMAL, cv::Scalar::all(0), cv::Scalar::all(o.noise_sd));
    }
    out.convertTo(wide_, CV_16SC3);
    wide_ += *noise;
    wide_.convertTo(out, CV_8UC3);
  }
}

void renderCalibrationBoards(StereoRenderer& renderer, const RenderCheckerboard& board, int pairs, unsigned seed,
                             std::vector<cv::Mat>& left, std::vector<cv::Mat>& right) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(-1, 1);
  const double half_baseline = 0.5 * cv::norm(renderer.calibration().T);
  for (int i = 0; i < pairs; ++i) {
    RenderScene s;
    RenderCheckerboard b = board;
    const double z = 900 + 300 * U(rng);
    const Eigen::Vector3d centre(0.1 * z * U(rng) + half_baseline, 0.08 * z * U(rng), z);
    const Eigen::Matrix3d R = (Eigen::AngleAxisd(0.5 * U(rng), Eigen::Vector3d::UnitX()) *
                               Eigen::AngleAxisd(0.5 * U(rng), Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(0.2 * U(rng), Eigen::Vector3d::UnitZ()))
                                  .toRotationMatrix();
    b.pose.linear() = R;
    b.pose.translation() = centre - R * Eigen::Vector3d(0.5 * (b.inner_cols - 1) * b.square_mm, 0.5 * (b.inner_rows - 1) * b.square_mm, 0);
    s.board = b;
    RenderOptions o;
    o.supersample = 3, o.noise_sd = 2;
    cv::Mat l, r;
    renderer.render(s, Eigen::Isometry3d::Identity(), o, l, r);
    left.push_back(l), right.push_back(r);
  }
}

}  // namespace phri::sim
