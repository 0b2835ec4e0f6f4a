// phri-perception's parameters: the colour classes, stereo matching, tracking and the neck.
// Strict YAML (config/perception.yaml); `phri params` documents every field.
#pragma once

#include "phri/core/config.hpp"
#include "phri/perception/neck.hpp"

#include <array>
#include <string>
#include <vector>

namespace phri::perception {

// What a class of coloured blobs is to the robot.
enum class ObjectRole { Target, Obstacle, Person, Handle };
const char* toString(ObjectRole r);
constexpr auto enumNames(ObjectRole) {
  return std::array{config::EnumName<ObjectRole>{"target", ObjectRole::Target},
                    config::EnumName<ObjectRole>{"obstacle", ObjectRole::Obstacle},
                    config::EnumName<ObjectRole>{"person", ObjectRole::Person},
                    config::EnumName<ObjectRole>{"handle", ObjectRole::Handle}};
}

// One colour class in OpenCV's 8-bit HSV (hue 0..179). hue_min > hue_max wraps through 0 (red).
struct ColorClass {
  std::string name;
  ObjectRole role = ObjectRole::Obstacle;
  int hue_min = 0, hue_max = 179;
  int saturation_min = 100, saturation_max = 255;
  int value_min = 50, value_max = 255;
  int min_area_px = 40;           // smaller blobs are noise
  double radius_margin_mm = 10;   // added to the measured radius (Eq 4.15-4.16's effective radius)
  template <class A>
  void fields(A& a);  // the one field list: read, write and list (config::Reader, Writer, Lister)
  config::Issues validate() const;
};

struct MatchParams {
  double max_row_difference_px = 4;  // rectified rows of a match
  double max_area_ratio = 1.6;       // larger / smaller blob area (a view hidden more than the other is not matched)
  double min_depth_mm = 200, max_depth_mm = 4000;
  double long_ratio = 2.0;           // major / minor axis above which a blob is sampled along its axis
  template <class A>
  void fields(A& a);  // the one field list: read, write and list (config::Reader, Writer, Lister)
  config::Issues validate() const;
};

struct TrackingParams {
  double gate_mm = 120;              // a detection farther from every prediction starts a track
  int confirm_frames = 2;            // consecutive detections before a track is published
  double persistence_s = 0.25;       // a track unseen longer is removed from the output
  double process_noise_mm_s2 = 3000; // white acceleration of the constant-velocity Kalman filter
  double measurement_noise_mm = 8;
  template <class A>
  void fields(A& a);  // the one field list: read, write and list (config::Reader, Writer, Lister)
  config::Issues validate() const;
};

// Where the stereo pairs come from.
enum class SourceKind { Simulator, V4l2, Files, Video };
constexpr auto enumNames(SourceKind) {
  return std::array{config::EnumName<SourceKind>{"simulator", SourceKind::Simulator},
                    config::EnumName<SourceKind>{"v4l2", SourceKind::V4l2},
                    config::EnumName<SourceKind>{"files", SourceKind::Files},
                    config::EnumName<SourceKind>{"video", SourceKind::Video}};
}
struct SourceParams {
  SourceKind kind = SourceKind::Simulator;  // simulator: rendered from phri-sim's ground truth
  int left_device = 0, right_device = 1;    // v4l2: /dev/videoN
  std::string folder;                       // files: left_*.png with right_*.png, in name order
  std::string left_video, right_video;      // video: one file per camera (relative to this file), frame by frame
  bool loop = false;                        // files, video: start again at the end
  std::string robot;                        // simulator: the arm drawn grey from joint_states, hiding what is behind it
  double link_radius_mm = 40;               // simulator: the links' radius when drawn
  template <class A>
  void fields(A& a);  // the one field list: read, write and list (config::Reader, Writer, Lister)
};

struct PerceptionParams {
  std::string calibration;   // FileStorage YAML, relative to this file ("" in tests: the designed rig)
  double rate_hz = 30;       // stereo pairs per second
  int morphology_px = 3;     // opening kernel (odd; 1 = none)
  std::vector<ColorClass> classes;
  MatchParams matching;
  TrackingParams tracking;
  NeckParams neck;
  std::string look_at = "target";  // class whose track the neck keeps centred ("" = the rest gaze)
  std::array<double, 3> rest_gaze_mm{500, -400, -400};  // {0}: where the neck looks with no such track
  SourceParams source;
  // sensor_msgs Image + CameraInfo of both cameras for monitoring, this often (0: none)
  double monitor_images_hz = 0;
  template <class A>
  void fields(A& a);  // the one field list: read, write and list (config::Reader, Writer, Lister)
  config::Issues validate() const;
  std::string file;  // where it was loaded from
};

PerceptionParams loadPerceptionParams(const std::string& file);
// The classes of config/perception.yaml: target blue, obstacle yellow, person red, handle green.
std::vector<ColorClass> defaultClasses();

}  // namespace phri::perception
