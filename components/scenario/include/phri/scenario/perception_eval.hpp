// The perception campaign: seeded random sequences rendered by the simulator's stereo pair with
// known ground truth, run through the real pipeline and tracker, scored for 3D accuracy by depth,
// detection recall and precision, and how fast a vanished object leaves the output.
#pragma once

#include "phri/perception/params.hpp"
#include "phri/perception/camera.hpp"

#include <string>
#include <vector>

namespace phri::scenario {

// The stated envelope (docs/perception.md): per sequence 2..5 objects of the four classes at
// 0.6..2.6 m, moving up to max_speed, entering and leaving the view, occluding each other.
struct PerceptionEnvelope {
  int frames = 60;                 // per sequence, at 30 Hz
  double max_speed_mm_s = 300;
  double noise_sd = 3;             // pixel noise, 8-bit levels
  double jitter_px = 1.0;          // each camera shifted up to +-1 px per frame
  double light_min = 0.75, light_max = 1.25;
  bool explain = false;            // print each miss, false detection and stale track (stderr)
};

struct PerceptionScore {
  int sequences = 0, frames = 0;
  long visible = 0, detected = 0;             // recall = detected / visible
  long detections = 0, false_detections = 0;  // precision = 1 - false / detections (don't-care excluded)
  long dont_care = 0;                         // objects cut by the border, hidden > 25 %, merged with one of their class, or too small
  std::vector<double> error_1m_mm, error_2m_mm;  // detections of visible objects at 0.8..1.2 m, 1.8..2.2 m
  std::vector<double> track_error_1m_mm, track_error_2m_mm;  // the published tracks (what the arm uses)
  long track_visible = 0, track_present = 0, track_published = 0, track_false = 0;
  int stale_tracks = 0;                       // frames a vanished object's track outlived the persistence (+1 frame)
  double worst_removal_s = 0;                 // object gone -> its track left the output
  std::vector<unsigned> failing_seeds;
  double recall() const { return visible ? double(detected) / double(visible) : 1.0; }
  double precision() const { return detections ? 1.0 - double(false_detections) / double(detections) : 1.0; }
  double trackRecall() const { return track_visible ? double(track_present) / double(track_visible) : 1.0; }
  double trackPrecision() const { return track_published ? 1.0 - double(track_false) / double(track_published) : 1.0; }
};

perception::PerceptionParams evaluationParams();
PerceptionScore evaluatePerception(const perception::PerceptionParams& params, const perception::StereoCalibration& calib,
                                   unsigned first_seed, int sequences, const PerceptionEnvelope& env = {});
double median(std::vector<double> v);
std::string toMarkdown(const PerceptionScore& s);

}  // namespace phri::scenario
