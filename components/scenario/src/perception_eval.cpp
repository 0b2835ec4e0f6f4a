#include "phri/scenario/perception_eval.hpp"

#include "phri/perception/neck.hpp"
#include "phri/perception/stereo_pipeline.hpp"
#include "phri/perception/tracker.hpp"
#include "phri/sim/stereo_render.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

namespace phri::scenario {

using perception::ObjectRole;

perception::PerceptionParams evaluationParams() {
  perception::PerceptionParams p;
  p.classes = perception::defaultClasses();
  return p;
}

double median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

namespace {

// An object counts as visible when at least this share of it is unhidden in both images.
constexpr double kVisibleShare = 0.75;

struct MovingObject {
  int cls;
  Eigen::Vector3d a0, b0, v;  // capsule ends at t = 0 ({0}), velocity
  double radius;
  double appear_s, vanish_s;
};

cv::Vec3b colourOf(ObjectRole r) {
  switch (r) {
    case ObjectRole::Target: return {200, 60, 20};     // blue
    case ObjectRole::Obstacle: return {30, 200, 230};  // yellow
    case ObjectRole::Person: return {40, 30, 200};     // red
    case ObjectRole::Handle: return {40, 190, 40};     // green
  }
  return {128, 128, 128};
}

// A random sequence in the envelope, in the camera's view frame: points ahead of the rig.
std::vector<MovingObject> makeSequence(std::mt19937& rng, const perception::PerceptionParams& params, const Eigen::Isometry3d& cam,
                                       const PerceptionEnvelope& env) {
  std::uniform_real_distribution<double> U(0, 1);
  const double T = env.frames / 30.0;
  const int n = 2 + static_cast<int>(U(rng) * 4);
  std::vector<MovingObject> out;
  for (int i = 0; i < n; ++i) {
    MovingObject o{};
    o.cls = static_cast<int>(U(rng) * static_cast<double>(params.classes.size()));
    const ObjectRole role = params.classes[static_cast<std::size_t>(o.cls)].role;
    const double depth = 600 + 2000 * U(rng);
    // Camera frame: x right, y down, z ahead; within about the field of view at that depth.
    const Eigen::Vector3d c_cam((U(rng) - 0.5) * 1.0 * depth, (U(rng) - 0.5) * 0.7 * depth, depth);
    Eigen::Vector3d half = Eigen::Vector3d::Zero();
    switch (role) {
      case ObjectRole::Target: o.radius = 25 + 15 * U(rng); break;
      case ObjectRole::Obstacle:
        o.radius = 30 + 50 * U(rng);
        if (U(rng) < 0.3) half = Eigen::Vector3d(U(rng) - 0.5, U(rng) - 0.5, 0).normalized() * (100 + 150 * U(rng));  // a long one
        break;
      case ObjectRole::Person: o.radius = 120 + 40 * U(rng), half = Eigen::Vector3d(0, 250, 0); break;
      case ObjectRole::Handle: o.radius = 15 + 10 * U(rng), half = Eigen::Vector3d(60, 0, 0); break;
    }
    const Eigen::Vector3d speed_dir = Eigen::Vector3d(U(rng) - 0.5, U(rng) - 0.5, U(rng) - 0.5).normalized();
    const Eigen::Vector3d v_cam = speed_dir * env.max_speed_mm_s * U(rng);
    o.a0 = cam * (c_cam - half), o.b0 = cam * (c_cam + half);
    o.v = cam.linear() * v_cam;
    o.appear_s = U(rng) < 0.3 ? U(rng) * 0.5 * T : 0.0;
    o.vanish_s = U(rng) < 0.3 ? o.appear_s + (0.3 + 0.5 * U(rng)) * T : 1e9;
    out.push_back(o);
  }
  return out;
}

}  // namespace

PerceptionScore evaluatePerception(const perception::PerceptionParams& params, const perception::StereoCalibration& calib,
                                   unsigned first_seed, int sequences, const PerceptionEnvelope& env) {
  PerceptionScore s;
  perception::StereoPipeline pipe(params, calib);
  sim::StereoRenderer renderer(calib, first_seed);
  perception::NeckState q;
  q.tilt_rad = 0.2;
  const Eigen::Isometry3d cam = perception::cameraInBase(params.neck, q);
  const double f = calib.left.K(0, 0);
  const double fb = pipe.rectification().f_px * pipe.rectification().baseline_mm;
  cv::Mat left, right;
  std::vector<perception::Detection> dets;
  sim::RenderCounts counts;
  for (int seq = 0; seq < sequences; ++seq) {
    const unsigned seed = first_seed + static_cast<unsigned>(seq);
    std::mt19937 rng(seed);
    renderer.reseed(seed);
    std::uniform_real_distribution<double> U(0, 1);
    const auto objects = makeSequence(rng, params, cam, env);
    perception::Tracker tracker(params.tracking);
    std::vector<double> gone_since(objects.size(), -1);
    bool failed = false;
    ++s.sequences;
    for (int fr = 0; fr < env.frames; ++fr) {
      const double t = fr / 30.0;
      sim::RenderScene scene;
      std::vector<int> index;  // scene object -> sequence object
      for (std::size_t i = 0; i < objects.size(); ++i) {
        const auto& o = objects[i];
        if (t < o.appear_s || t >= o.vanish_s) continue;
        sim::RenderCapsule c;
        c.a_mm = o.a0 + t * o.v, c.b_mm = o.b0 + t * o.v, c.radius_mm = o.radius;
        c.bgr = colourOf(params.classes[static_cast<std::size_t>(o.cls)].role);
        c.id = static_cast<int>(i);
        scene.objects.push_back(c);
        index.push_back(static_cast<int>(i));
      }
      sim::RenderOptions ro;
      ro.noise_sd = env.noise_sd, ro.jitter_px = env.jitter_px;
      ro.light_gain = env.light_min + (env.light_max - env.light_min) * U(rng);
      renderer.render(scene, cam, ro, left, right, &counts);
      pipe.detect(left, right, cam, dets);
      tracker.update(dets, t);
      ++s.frames;
      // Ground truth status per present object: 2 visible, 1 don't care, 0 absent from the images.
      std::vector<int> status(scene.objects.size());
      // Objects of one class whose silhouettes touch in either image are one blob to a colour
      // segmentation: don't care (the envelope's stated limit; docs/perception.md).
      std::vector<int> merged(scene.objects.size(), 0);
      for (const cv::Mat* ids : {&counts.ids_left, &counts.ids_right}) {
        for (std::size_t k = 0; k < scene.objects.size(); ++k) {
          bool has_mate = false;
          for (std::size_t j = 0; j < scene.objects.size(); ++j)
            has_mate = has_mate || (j != k && objects[static_cast<std::size_t>(index[j])].cls == objects[static_cast<std::size_t>(index[k])].cls);
          if (!has_mate) continue;
          cv::Mat mine = (*ids == static_cast<int>(k)), grown;
          cv::dilate(mine, grown, cv::Mat(), cv::Point(-1, -1), params.morphology_px + 1);
          for (std::size_t j = 0; j < scene.objects.size(); ++j) {
            if (j == k || objects[static_cast<std::size_t>(index[j])].cls != objects[static_cast<std::size_t>(index[k])].cls) continue;
            cv::Mat theirs = (*ids == static_cast<int>(j));
            if (cv::countNonZero(grown & theirs) > 0) merged[k] = merged[j] = 1;
          }
        }
      }
      for (std::size_t k = 0; k < scene.objects.size(); ++k) {
        const int ml = params.classes[static_cast<std::size_t>(objects[static_cast<std::size_t>(index[k])].cls)].min_area_px;
        const int vl = counts.visible_left[k], vr = counts.visible_right[k];
        const bool cut = !(counts.unoccluded_left[k] > 0 && counts.unoccluded_right[k] > 0) ||
                         // the object's whole silhouette inside both images: its projected bound clears the border
                         [&] {
                           const Eigen::Vector3d mid = cam.inverse() * (0.5 * (scene.objects[k].a_mm + scene.objects[k].b_mm));
                           const double ext = (0.5 * (scene.objects[k].b_mm - scene.objects[k].a_mm)).norm() + scene.objects[k].radius_mm;
                           if (mid.z() <= ext) return true;
                           const double u = f * mid.x() / mid.z() + calib.left.K(0, 2), v = f * mid.y() / mid.z() + calib.left.K(1, 2);
                           const double r = f * ext / mid.z() + 3;
                           const double ur = u - f * calib.T[0] * -1 / mid.z();  // the right image: shifted by the disparity
                           return u - r < 0 || v - r < 0 || u + r >= calib.left.width_px || v + r >= calib.left.height_px ||
                                  ur - r < 0 || ur + r >= calib.left.width_px;
                         }();
        if (!cut && !merged[k] && vl >= 3 * ml && vr >= 3 * ml && vl >= kVisibleShare * counts.unoccluded_left[k] &&
            vr >= kVisibleShare * counts.unoccluded_right[k])
          status[k] = 2;
        else if (vl < ml / 2 && vr < ml / 2)
          status[k] = 0;
        else
          status[k] = 1;
      }
      // A detection is of an object when within its radius (50 mm at least) plus the depth error
      // of 2 px of disparity (each camera off by up to the +-1 px jitter): Z^2 / (f b) per px.
      auto gateOf = [&](const sim::RenderCapsule& c) {
        const double depth = (cam.inverse() * (0.5 * (c.a_mm + c.b_mm))).z();
        return std::max(c.radius_mm, 50.0) + 2 * depth * depth / fb;
      };
      // Detections against the truth.
      std::vector<int> found(scene.objects.size(), 0);
      for (const auto& d : dets) {
        int best = -1;
        double best_err = 1e18;
        for (std::size_t k = 0; k < scene.objects.size(); ++k) {
          if (objects[static_cast<std::size_t>(index[k])].cls != d.cls) continue;
          const double err = (d.centre_mm - 0.5 * (scene.objects[k].a_mm + scene.objects[k].b_mm)).norm();
          if (err < gateOf(scene.objects[k]) && err < best_err) best_err = err, best = static_cast<int>(k);
        }
        if (best >= 0 && status[static_cast<std::size_t>(best)] == 1) continue;  // don't care
        ++s.detections;
        if (best < 0 || status[static_cast<std::size_t>(best)] == 0) {
          if (env.explain) {
            std::fprintf(stderr, "FP seed %u frame %d cls %d at %.0f %.0f %.0f r %.0f disp %.1f best %d\n", seed, fr, d.cls, d.centre_mm.x(), d.centre_mm.y(), d.centre_mm.z(), d.radius_mm, d.disparity_px, best);
            for (std::size_t k = 0; k < scene.objects.size(); ++k) { const auto m = 0.5*(scene.objects[k].a_mm+scene.objects[k].b_mm); std::fprintf(stderr, "   obj %zu cls %d st %d at %.0f %.0f %.0f r %.0f vis %d/%d %d/%d\n", k, objects[static_cast<std::size_t>(index[k])].cls, status[k], m.x(), m.y(), m.z(), scene.objects[k].radius_mm, counts.visible_left[k], counts.unoccluded_left[k], counts.visible_right[k], counts.unoccluded_right[k]); }
          }
          ++s.false_detections, failed = true;
          continue;
        }
        found[static_cast<std::size_t>(best)] = 1;
        const double depth = (cam.inverse() * (0.5 * (scene.objects[static_cast<std::size_t>(best)].a_mm +
                                                      scene.objects[static_cast<std::size_t>(best)].b_mm))).z();
        if (depth >= 800 && depth <= 1200) s.error_1m_mm.push_back(best_err);
        if (depth >= 1800 && depth <= 2200) s.error_2m_mm.push_back(best_err);
      }
      for (std::size_t k = 0; k < scene.objects.size(); ++k) {
        if (status[k] == 1) ++s.dont_care;
        if (status[k] != 2) continue;
        ++s.visible;
        if (found[k]) ++s.detected;
        else {
          failed = true;
          if (env.explain) { const auto m = 0.5*(scene.objects[k].a_mm+scene.objects[k].b_mm); std::fprintf(stderr, "MISS seed %u frame %d obj %zu cls %d at %.0f %.0f %.0f r %.0f vis %d/%d %d/%d dets %zu\n", seed, fr, k, objects[static_cast<std::size_t>(index[k])].cls, m.x(), m.y(), m.z(), scene.objects[k].radius_mm, counts.visible_left[k], counts.unoccluded_left[k], counts.visible_right[k], counts.unoccluded_right[k], dets.size());
            for (const auto& d : dets) std::fprintf(stderr, "   det cls %d at %.0f %.0f %.0f\n", d.cls, d.centre_mm.x(), d.centre_mm.y(), d.centre_mm.z());
            for (const auto& b : pipe.leftBlobs()) std::fprintf(stderr, "   L blob cls %d c %.1f %.1f area %.0f border %d\n", b.cls, b.centroid_px.x, b.centroid_px.y, b.area_px, b.touches_border);
            for (const auto& b : pipe.rightBlobs()) std::fprintf(stderr, "   R blob cls %d c %.1f %.1f area %.0f border %d\n", b.cls, b.centroid_px.x, b.centroid_px.y, b.area_px, b.touches_border);
            std::fprintf(stderr, "   counts border %d depth %d\n", pipe.counts().rejected_border, pipe.counts().rejected_depth); }
        }
      }
      // The published tracks: present for visible objects once confirmed; gone within the persistence.
      for (std::size_t i = 0; i < objects.size(); ++i) {
        const bool present = t >= objects[i].appear_s && t < objects[i].vanish_s;
        if (!present && gone_since[i] < 0 && t >= objects[i].vanish_s) gone_since[i] = objects[i].vanish_s;
      }
      std::vector<int> track_found(scene.objects.size(), 0);
      tracker.forEachPublished(t, [&](const perception::Track& k) {
        int best = -1;
        double best_err = 1e18;
        for (std::size_t j = 0; j < scene.objects.size(); ++j) {
          if (objects[static_cast<std::size_t>(index[j])].cls != k.cls) continue;
          const double err = (k.position_mm - 0.5 * (scene.objects[j].a_mm + scene.objects[j].b_mm)).norm();
          if (err < 1.5 * gateOf(scene.objects[j]) && err < best_err) best_err = err, best = static_cast<int>(j);
        }
        if (best >= 0) {
          track_found[static_cast<std::size_t>(best)] = 1;
          const int st = status[static_cast<std::size_t>(best)];
          // Beside an object no camera sees, a track is false only if a detection fed it this frame
          // (one that left the view or went behind another may linger within the persistence).
          if (st == 1 || (st == 0 && k.last_seen_s != t)) return;
          ++s.track_published;
          if (st == 0) ++s.track_false;
          if (st == 2) {
            const auto& o = scene.objects[static_cast<std::size_t>(best)];
            const double depth = (cam.inverse() * (0.5 * (o.a_mm + o.b_mm))).z();
            if (depth >= 800 && depth <= 1200) s.track_error_1m_mm.push_back(best_err);
            if (depth >= 1800 && depth <= 2200) s.track_error_2m_mm.push_back(best_err);
          }
          return;
        }
        // Near no present object: it left the view, is hidden, or vanished, and was seen within the
        // persistence (forEachPublished publishes nothing older); the removal time is judged below.
      });
      for (std::size_t k = 0; k < scene.objects.size(); ++k) {
        if (status[k] != 2) continue;
        ++s.track_visible;
        if (track_found[k]) ++s.track_present;
      }
      // Removal: how long a track near a vanished object's last position stays published.
      for (std::size_t i = 0; i < objects.size(); ++i) {
        if (gone_since[i] < 0) continue;
        const Eigen::Vector3d last = 0.5 * (objects[i].a0 + objects[i].b0) + gone_since[i] * objects[i].v;
        tracker.forEachPublished(t, [&](const perception::Track& k) {
          if (k.cls != objects[i].cls || (k.position_mm - last).norm() >= 200) return;
          for (std::size_t j = 0; j < scene.objects.size(); ++j)  // another object of the class is there: its track
            if (objects[static_cast<std::size_t>(index[j])].cls == k.cls &&
                (k.position_mm - 0.5 * (scene.objects[j].a_mm + scene.objects[j].b_mm)).norm() < 1.5 * gateOf(scene.objects[j]))
              return;
          const double age = t - gone_since[i];
          s.worst_removal_s = std::max(s.worst_removal_s, age);
          if (age > params.tracking.persistence_s + 1.0 / 30) {
            ++s.stale_tracks, failed = true;
            if (env.explain) {
              std::fprintf(stderr, "STALE seed %u frame %d obj %zu cls %d gone %.3f track %u at %.0f %.0f %.0f last seen %.3f; last %.0f %.0f %.0f\n", seed, fr, i, objects[i].cls, gone_since[i], k.id, k.position_mm.x(), k.position_mm.y(), k.position_mm.z(), k.last_seen_s, last.x(), last.y(), last.z());
              for (std::size_t j = 0; j < scene.objects.size(); ++j) { const auto m = 0.5*(scene.objects[j].a_mm+scene.objects[j].b_mm); std::fprintf(stderr, "   obj %d cls %d st %d at %.0f %.0f %.0f\n", scene.objects[j].id, objects[static_cast<std::size_t>(index[j])].cls, status[j], m.x(), m.y(), m.z()); }
            }
          }
        });
      }
    }
    if (failed) s.failing_seeds.push_back(seed);
  }
  return s;
}

std::string toMarkdown(const PerceptionScore& s) {
  char buf[2048];
  std::snprintf(buf, sizeof buf,
                "| measure | value |\n|---|---|\n"
                "| sequences, frames | %d, %d |\n"
                "| median 3D error at 0.8-1.2 m (detections) | %.1f mm (n = %zu) |\n"
                "| median 3D error at 1.8-2.2 m (detections) | %.1f mm (n = %zu) |\n"
                "| median 3D error of the published tracks at 0.8-1.2 m, 1.8-2.2 m | %.1f mm, %.1f mm (n = %zu, %zu) |\n"
                "| detection recall | %.4f (%ld of %ld visible) |\n"
                "| detection precision | %.4f (%ld false of %ld) |\n"
                "| track recall, precision | %.4f, %.4f |\n"
                "| don't-care object frames (cut by the border, hidden > 25 %%, merged, tiny) | %ld |\n"
                "| tracks published past the persistence | %d |\n"
                "| longest vanish -> removal | %.3f s |\n",
                s.sequences, s.frames, median(s.error_1m_mm), s.error_1m_mm.size(), median(s.error_2m_mm), s.error_2m_mm.size(),
                median(s.track_error_1m_mm), median(s.track_error_2m_mm), s.track_error_1m_mm.size(), s.track_error_2m_mm.size(),
                s.recall(), s.detected, s.visible, s.precision(), s.false_detections, s.detections, s.trackRecall(),
                s.trackPrecision(), s.dont_care, s.stale_tracks, s.worst_removal_s);
  return buf;
}

}  // namespace phri::scenario
