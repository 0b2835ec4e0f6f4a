#include "phri/perception/params.hpp"

#include <algorithm>
#include <filesystem>

namespace phri::perception {

const char* toString(ObjectRole r) { return config::enumName(r); }

template <class A>
void ColorClass::fields(A& a) {
  a.required("name", name);
  a.required("role", role);
  a.required("hue_min", hue_min);
  a.required("hue_max", hue_max);
  a.optional("saturation_min", saturation_min);
  a.optional("saturation_max", saturation_max);
  a.optional("value_min", value_min);
  a.optional("value_max", value_max);
  a.optional("min_area_px", min_area_px);
  a.optional("radius_margin_mm", radius_margin_mm);
}
PHRI_CONFIG_FIELDS(ColorClass)

config::Issues ColorClass::validate() const {
  using config::formatNumber;
  using config::requireThat;
  config::Issues is;
  auto in = [&](int v, int hi, const char* key) {
    requireThat(is, v >= 0 && v <= hi, key, "expected 0.." + std::to_string(hi) + ", got " + std::to_string(v));
  };
  in(hue_min, 179, "hue_min"), in(hue_max, 179, "hue_max");
  in(saturation_min, 255, "saturation_min"), in(saturation_max, 255, "saturation_max");
  in(value_min, 255, "value_min"), in(value_max, 255, "value_max");
  requireThat(is, saturation_min <= saturation_max, "saturation_max",
              "expected >= saturation_min (" + std::to_string(saturation_min) + "), got " + std::to_string(saturation_max));
  requireThat(is, value_min <= value_max, "value_max",
              "expected >= value_min (" + std::to_string(value_min) + "), got " + std::to_string(value_max));
  requireThat(is, min_area_px >= 1, "min_area_px", "expected >= 1, got " + std::to_string(min_area_px));
  requireThat(is, radius_margin_mm >= 0, "radius_margin_mm", "expected >= 0, got " + formatNumber(radius_margin_mm));
  return is;
}

template <class A>
void MatchParams::fields(A& a) {
  a.optional("max_row_difference_px", max_row_difference_px);
  a.optional("max_area_ratio", max_area_ratio);
  a.optional("min_depth_mm", min_depth_mm);
  a.optional("max_depth_mm", max_depth_mm);
  a.optional("long_ratio", long_ratio);
}
PHRI_CONFIG_FIELDS(MatchParams)

config::Issues MatchParams::validate() const {
  using config::formatNumber;
  using config::requireThat;
  config::Issues is;
  requireThat(is, max_row_difference_px > 0, "max_row_difference_px", "expected > 0, got " + formatNumber(max_row_difference_px));
  requireThat(is, max_area_ratio >= 1, "max_area_ratio", "expected >= 1, got " + formatNumber(max_area_ratio));
  requireThat(is, min_depth_mm > 0 && max_depth_mm > min_depth_mm, "max_depth_mm",
              "expected > min_depth_mm (" + formatNumber(min_depth_mm) + ") > 0, got " + formatNumber(max_depth_mm));
  requireThat(is, long_ratio > 1, "long_ratio", "expected > 1, got " + formatNumber(long_ratio));
  return is;
}

template <class A>
void TrackingParams::fields(A& a) {
  a.optional("gate_mm", gate_mm);
  a.optional("confirm_frames", confirm_frames);
  a.optional("persistence_s", persistence_s);
  a.optional("process_noise_mm_s2", process_noise_mm_s2);
  a.optional("measurement_noise_mm", measurement_noise_mm);
}
PHRI_CONFIG_FIELDS(TrackingParams)

config::Issues TrackingParams::validate() const {
  using config::formatNumber;
  using config::requireThat;
  config::Issues is;
  requireThat(is, gate_mm > 0, "gate_mm", "expected > 0, got " + formatNumber(gate_mm));
  requireThat(is, confirm_frames >= 1, "confirm_frames", "expected >= 1, got " + std::to_string(confirm_frames));
  requireThat(is, persistence_s > 0 && persistence_s <= 2, "persistence_s", "expected in (0, 2], got " + formatNumber(persistence_s));
  requireThat(is, process_noise_mm_s2 > 0, "process_noise_mm_s2", "expected > 0, got " + formatNumber(process_noise_mm_s2));
  requireThat(is, measurement_noise_mm > 0, "measurement_noise_mm", "expected > 0, got " + formatNumber(measurement_noise_mm));
  return is;
}

template <class A>
void SourceParams::fields(A& a) {
  a.optional("kind", kind);
  a.optional("left_device", left_device);
  a.optional("right_device", right_device);
  a.optional("folder", folder);
  a.optional("left_video", left_video);
  a.optional("right_video", right_video);
  a.optional("loop", loop);
  a.optional("robot", robot);
  a.optional("link_radius_mm", link_radius_mm);
}
PHRI_CONFIG_FIELDS(SourceParams)

template <class A>
void PerceptionParams::fields(A& a) {
  a.optional("calibration", calibration);
  a.optional("rate_hz", rate_hz);
  a.optional("morphology_px", morphology_px);
  a.required("classes", classes);
  a.optional("matching", matching);
  a.optional("tracking", tracking);
  a.optional("neck", neck);
  a.optional("look_at", look_at);
  a.optional("rest_gaze_mm", rest_gaze_mm);
  a.optional("source", source);
  a.optional("monitor_images_hz", monitor_images_hz);
}
PHRI_CONFIG_FIELDS(PerceptionParams)

config::Issues PerceptionParams::validate() const {
  using config::formatNumber;
  using config::requireThat;
  config::Issues is;
  requireThat(is, rate_hz > 0 && rate_hz <= 200, "rate_hz", "expected in (0, 200], got " + formatNumber(rate_hz));
  requireThat(is, morphology_px >= 1 && morphology_px <= 15 && morphology_px % 2 == 1, "morphology_px",
              "expected an odd number in 1..15, got " + std::to_string(morphology_px));
  requireThat(is, !classes.empty() && classes.size() <= 8, "classes",
              "expected 1..8 classes, got " + std::to_string(classes.size()));
  for (std::size_t i = 0; i < classes.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      requireThat(is, classes[i].name != classes[j].name, "classes[" + std::to_string(i) + "].name",
                  "expected a unique name, got '" + classes[i].name + "' twice");
  bool found = look_at.empty();
  for (const auto& c : classes) found = found || c.name == look_at;
  requireThat(is, found, "look_at", "expected \"\" or a class name, got '" + look_at + "'");
  requireThat(is, source.kind != SourceKind::Files || !source.folder.empty(), "source.folder", "expected a folder for kind files");
  requireThat(is, source.kind != SourceKind::Video || !source.left_video.empty(), "source.left_video", "expected a video file for kind video");
  requireThat(is, source.kind != SourceKind::Video || !source.right_video.empty(), "source.right_video", "expected a video file for kind video");
  requireThat(is, monitor_images_hz >= 0 && monitor_images_hz <= std::min(10.0, rate_hz), "monitor_images_hz",
              "expected a value in [0, " + formatNumber(std::min(10.0, rate_hz)) + "] (at most rate_hz and 10), got " +
                  formatNumber(monitor_images_hz));
  return is;
}

PerceptionParams loadPerceptionParams(const std::string& file) {
  PerceptionParams p = config::loadFile<PerceptionParams>(file);
  p.file = file;
  // Paths in the file are relative to it.
  for (std::string* v : {&p.calibration, &p.source.left_video, &p.source.right_video, &p.source.robot, &p.source.folder})
    if (!v->empty() && std::filesystem::path(*v).is_relative()) *v = (std::filesystem::path(file).parent_path() / *v).string();
  return p;
}

std::vector<ColorClass> defaultClasses() {
  auto make = [](const char* name, ObjectRole role, int h0, int h1) {
    ColorClass c;
    c.name = name, c.role = role, c.hue_min = h0, c.hue_max = h1;
    return c;
  };
  return {make("target", ObjectRole::Target, 105, 130), make("obstacle", ObjectRole::Obstacle, 22, 35),
          make("person", ObjectRole::Person, 172, 8), make("handle", ObjectRole::Handle, 50, 75)};
}

}  // namespace phri::perception
