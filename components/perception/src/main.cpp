// phri-perception: stereo pairs in (two V4L2 cameras, image files, or the simulator's images
// rendered from phri-sim's ground truth), the arm's obstacles, the tracked target, the person and
// the neck's look_at out. A thin adapter over phri_perception: segmentation, matching, tracking.
#include "phri/core/msg_time.hpp"
#include "phri/core/process.hpp"
#include "phri/kinematics/kinematics.hpp"
#include "phri/perception/image_source.hpp"
#include "phri/perception/obstacle_output.hpp"
#include "phri/perception/stereo_pipeline.hpp"
#include "phri/perception/tracker.hpp"
#include "phri/sim/stereo_render.hpp"

#include <phri_msgs/perceptionPubSubTypes.h>
#include <phri_msgs/commonPubSubTypes.h>
#include <phri_msgs/simPubSubTypes.h>

#include <algorithm>
#include <optional>
#include <tuple>

#include <opencv2/imgproc.hpp>

#include <cstring>

namespace {
using namespace phri;
using Clock = std::chrono::steady_clock;

// The simulator's images: phri-sim's true obstacles ({0}) rendered through the same camera model
// from where the neck looks, with pixel noise and the +-1 px jitter (docs/perception.md).
class SimulatorSource : public perception::ImageSource {
 public:
  SimulatorSource(phri::dds::Participant& p, const perception::StereoCalibration& c, cv::Vec3b obstacle_bgr,
                  const perception::SourceParams& sp, std::vector<std::pair<std::string, cv::Vec3b>> class_bgr, Logger logger)
      : logger_(std::move(logger)), joints_(p, "joint_states"), link_radius_mm_(sp.link_radius_mm), truth_(p, "sim/ground_truth"), renderer_(c, 11),
        bgr_(obstacle_bgr), class_bgr_(std::move(class_bgr)) {
    if (!sp.robot.empty()) {
      model_ = std::make_unique<kin::ChainModel>(kin::ChainModel::fromYamlFile(sp.robot));
      data_ = std::make_unique<kin::ChainData>(*model_);
      q_ = kin::JointVector::Zero(model_->nq());
    }
    options_.noise_sd = 3, options_.jitter_px = 1, options_.noise_bank = true;
    cv::Mat l, r;  // the renderer's rays, tiles and noise are built here, not in the first frame
    renderer_.render(scene_, cam_, options_, l, r);
  }
  void setCamera(const Eigen::Isometry3d& cam) { cam_ = cam; }
  perception::GrabStatus grab(cv::Mat& l, cv::Mat& r, double& exposure_s) override {
    Clock::time_point at;
    if (!truth_.latest(gt_, &at) || Clock::now() - at > std::chrono::milliseconds(200)) return perception::GrabStatus::NoFrame;
    scene_.objects.clear();
    for (const auto& o : gt_.arm_obstacles()) {
      sim::RenderCapsule c;
      c.a_mm = c.b_mm = Eigen::Vector3d(o.position_mm().x(), o.position_mm().y(), o.position_mm().z());
      c.radius_mm = o.effective_radius_mm(), c.bgr = bgr_;
      scene_.objects.push_back(c);
    }
    addObject();
    addArm();
    exposure_s = gt_.header().stamp().sec() + 1e-9 * gt_.header().stamp().nanosec();
    renderer_.render(scene_, cam_, options_, l, r);
    return perception::GrabStatus::Ok;
  }
  std::string describe() const override {
    return std::string("the simulator's stereo images (sim/ground_truth") + (model_ ? ", the arm drawn from joint_states)" : ")");
  }

 private:
  // The object to grasp in its class's colour (a target sphere, a handle capsule), where the truth
  // says; a class this configuration does not have is said once and not drawn.
  void addObject() {
    const std::string cls = gt_.object_class().c_str();
    if (cls.empty()) return;
    const auto it = std::find_if(class_bgr_.begin(), class_bgr_.end(), [&](const auto& c) { return c.first == cls; });
    if (it == class_bgr_.end()) {
      if (!unknown_said_) logger_->warn("sim/ground_truth.object_class '{}': no such class in this configuration, not drawn", cls), unknown_said_ = true;
      return;
    }
    const Eigen::Vector3d c(gt_.object_base_mm().x(), gt_.object_base_mm().y(), gt_.object_base_mm().z());
    const Eigen::Vector3d h(gt_.object_half_axis_mm().x(), gt_.object_half_axis_mm().y(), gt_.object_half_axis_mm().z());
    if (!c.allFinite() || !h.allFinite() || !(gt_.object_radius_mm() > 0)) return;
    sim::RenderCapsule o;
    o.a_mm = c - h, o.b_mm = c + h, o.radius_mm = gt_.object_radius_mm(), o.bgr = it->second;
    o.id = 1000;
    scene_.objects.push_back(o);
  }
  // The arm's links as grey capsules (no colour class takes them): they hide what is behind them.
  void addArm() {
    if (!model_ || !joints_.latest(js_) || static_cast<int>(js_.position().size()) != model_->nq()) return;
    for (int i = 0; i < model_->nq(); ++i) q_[i] = js_.position()[static_cast<std::size_t>(i)];
    kin::forwardKinematics(*model_, *data_, q_);
    const kin::Vec3 pts[] = {kin::shoulder(*model_, *data_), kin::elbow(*model_, *data_), kin::wrist(*model_, *data_),
                             kin::hand(*model_, *data_)};
    for (int k = 0; k < 3; ++k) {
      sim::RenderCapsule c;
      c.a_mm = pts[k], c.b_mm = pts[k + 1], c.radius_mm = link_radius_mm_, c.bgr = {118, 120, 124};
      c.id = -1 - k;
      scene_.objects.push_back(c);
    }
  }
  Logger logger_;
  phri::dds::Reader<sensor_msgs::msg::JointStatePubSubType> joints_;
  sensor_msgs::msg::JointState js_;
  std::unique_ptr<kin::ChainModel> model_;
  std::unique_ptr<kin::ChainData> data_;
  kin::JointVector q_;
  double link_radius_mm_;
  phri::dds::Reader<phri::msg::GroundTruthPubSubType> truth_;
  phri::msg::GroundTruth gt_;
  sim::StereoRenderer renderer_;
  sim::RenderScene scene_;
  sim::RenderOptions options_;
  cv::Vec3b bgr_;
  std::vector<std::pair<std::string, cv::Vec3b>> class_bgr_;  // every class's colour, by name
  bool unknown_said_ = false;
  Eigen::Isometry3d cam_ = Eigen::Isometry3d::Identity();
};

// A class's colour as the simulator paints it: the middle of its hue range, saturated and bright.
cv::Vec3b colourOf(const perception::ColorClass& c) {
  const int h = c.hue_min <= c.hue_max ? (c.hue_min + c.hue_max) / 2 : ((c.hue_min + c.hue_max + 180) / 2) % 180;
  cv::Mat hsv(1, 1, CV_8UC3, cv::Scalar(h, std::max(200, c.saturation_min), 220)), bgr;
  cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
  return bgr.at<cv::Vec3b>(0, 0);
}

// The cameras' raw images and calibrations as ROS 2's sensor_msgs for monitoring, at a low rate
// (monitor_images_hz; none by default): one copy of each image per publication, off the obstacles'
// path (written after them).
class ImageMonitor {
 public:
  ImageMonitor(phri::dds::Participant& p, const perception::StereoCalibration& c, double rate_hz)
      : period_(1.0 / rate_hz),
        image_l_(p, "phri/perception/left/image_raw"),
        image_r_(p, "phri/perception/right/image_raw"),
        info_l_(p, "phri/perception/left/camera_info"),
        info_r_(p, "phri/perception/right/camera_info") {
    const perception::Rectification rect = perception::rectify(c);
    fill(info_lm_, perception::cameraInfo(c, rect, false), "left_camera_optical");
    fill(info_rm_, perception::cameraInfo(c, rect, true), "right_camera_optical");
    img_lm_.header().frame_id("left_camera_optical"), img_rm_.header().frame_id("right_camera_optical");
  }
  // Publishes the pair when due; false for an image that is not 8-bit BGR (skipped, said by the caller).
  bool offer(const cv::Mat& l, const cv::Mat& r, double exposure_s, double now_s) {
    if (now_s < next_s_) return true;
    next_s_ = std::max(next_s_ + period_, now_s);
    if (l.type() != CV_8UC3 || r.type() != CV_8UC3) return false;
    for (auto [img, m, info, w, wi] : {std::tuple{&l, &img_lm_, &info_lm_, &image_l_, &info_l_}, std::tuple{&r, &img_rm_, &info_rm_, &image_r_, &info_r_}}) {
      copy(*img, *m);
      setTime(m->header().stamp(), exposure_s), setTime(info->header().stamp(), exposure_s);
      w->write(*m), wi->write(*info);
    }
    return true;
  }

 private:
  static void fill(sensor_msgs::msg::CameraInfo& m, const perception::CameraInfoData& i, const char* frame) {
    m.header().frame_id(frame);
    m.width(static_cast<std::uint32_t>(i.width_px)), m.height(static_cast<std::uint32_t>(i.height_px));
    m.distortion_model("plumb_bob");
    m.d().assign(i.d.begin(), i.d.end());
    std::copy(i.k.begin(), i.k.end(), m.k().begin());
    std::copy(i.r.begin(), i.r.end(), m.r().begin());
    std::copy(i.p.begin(), i.p.end(), m.p().begin());
  }
  static void copy(const cv::Mat& img, sensor_msgs::msg::Image& m) {
    m.width(static_cast<std::uint32_t>(img.cols)), m.height(static_cast<std::uint32_t>(img.rows));
    m.encoding("bgr8"), m.is_bigendian(0);
    const std::size_t row = static_cast<std::size_t>(img.cols) * 3;
    m.step(static_cast<std::uint32_t>(row));
    m.data().resize(row * static_cast<std::size_t>(img.rows));
    for (int y = 0; y < img.rows; ++y) std::memcpy(m.data().data() + row * static_cast<std::size_t>(y), img.ptr(y), row);
  }
  double period_, next_s_ = 0;
  phri::dds::Writer<sensor_msgs::msg::ImagePubSubType> image_l_, image_r_;
  phri::dds::Writer<sensor_msgs::msg::CameraInfoPubSubType> info_l_, info_r_;
  sensor_msgs::msg::Image img_lm_, img_rm_;
  sensor_msgs::msg::CameraInfo info_lm_, info_rm_;
};

class PerceptionComponent : public Component {
 public:
  explicit PerceptionComponent(ProcessContext& ctx)
      : logger_(ctx.logger),
        params_(perception::loadPerceptionParams(ctx.options.config_file)),
        calib_(params_.calibration.empty() ? sim::simulatorRig() : perception::loadStereoCalibration(params_.calibration)),
        pipe_(params_, calib_),
        tracker_(params_.tracking),
        neck_state_(ctx.participant, "phri/perception/neck_state"),
        obstacles_(ctx.participant, "phri/perception/arm_obstacles", params_.rate_hz),
        object_(ctx.participant, "phri/perception/tracked_object", params_.rate_hz),
        person_(ctx.participant, "phri/perception/person", params_.rate_hz),
        neck_cmd_(ctx.participant, "phri/perception/neck_command", params_.rate_hz),
        status_(ctx.participant, "phri/perception/status") {
    obstacle_cls_ = -1;
    for (std::size_t i = 0; i < params_.classes.size(); ++i) {
      if (params_.classes[i].role == perception::ObjectRole::Obstacle && obstacle_cls_ < 0) obstacle_cls_ = static_cast<int>(i);
      if (params_.classes[i].name == params_.look_at) look_cls_ = static_cast<int>(i);
    }
    switch (params_.source.kind) {
      case perception::SourceKind::Simulator: {
        if (obstacle_cls_ < 0) throw config::Error(params_.file + ": source.kind: simulator needs a class of role obstacle");
        std::vector<std::pair<std::string, cv::Vec3b>> class_bgr;
        for (const auto& c : params_.classes) class_bgr.emplace_back(c.name, colourOf(c));
        auto s = std::make_unique<SimulatorSource>(ctx.participant, calib_, colourOf(params_.classes[static_cast<std::size_t>(obstacle_cls_)]),
                                                   params_.source, std::move(class_bgr), ctx.logger);
        sim_ = s.get();
        source_ = std::move(s);
        break;
      }
      case perception::SourceKind::V4l2:
        source_ = perception::openV4l2(params_.source.left_device, params_.source.right_device, calib_.left.width_px,
                                       calib_.left.height_px);
        break;
      case perception::SourceKind::Files:
        source_ = perception::openFiles(params_.source.folder, params_.source.loop, params_.rate_hz);
        break;
      case perception::SourceKind::Video:
        source_ = perception::openVideo(params_.source.left_video, params_.source.right_video, params_.source.loop, params_.rate_hz);
        break;
    }
    if (source_->size().area() > 0) perception::checkResolution(calib_, source_->size().width, source_->size().height);
    logger_->info("source: {}; calibration: {} ({:.2f} px reprojection error)", source_->describe(), calib_.source,
                  calib_.reprojection_error_px);
    obs_.header().frame_id("arm_base"), obj_.header().frame_id("arm_base"), per_.header().frame_id("arm_base");
    dets_.reserve(64), points_.reserve(128);
    cmd_ = perception::lookAtAngles(params_.neck, restGaze());
    if (params_.monitor_images_hz > 0) {
      monitor_.emplace(ctx.participant, calib_, params_.monitor_images_hz);
      logger_->info("monitoring: both cameras' images and calibrations on phri/perception/{{left,right}}/{{image_raw,camera_info}} at {} Hz",
                    params_.monitor_images_hz);
    }
  }

  double rateHz() const override { return params_.rate_hz; }
  std::uint32_t rejectedInputs() const override { return bad_frames_; }

  Step step() override {
    const auto t0 = Clock::now();
    const double now_s = std::chrono::duration<double>(t0.time_since_epoch()).count();
    // Where the cameras look: the neck's report when fresh, else what was commanded (said once).
    Clock::time_point at;
    perception::NeckState q = cmd_;
    if (neck_state_.latest(neck_msg_, &at) && t0 - at < std::chrono::milliseconds(200)) {
      q = {neck_msg_.pan_rad(), neck_msg_.tilt_rad()};
      if (!neck_seen_) logger_->info("phri/perception/neck_state: the neck reports its angles");
      neck_seen_ = true;
    } else if (neck_seen_) {
      logger_->warn("phri/perception/neck_state stale: assuming the commanded angles");
      neck_seen_ = false;
    }
    const Eigen::Isometry3d cam = perception::cameraInBase(params_.neck, q);
    if (sim_) sim_->setCamera(cam);
    double exposure_s = now_s;
    const perception::GrabStatus g = source_->grab(left_, right_, exposure_s);
    perception::FrameStatus fs = perception::FrameStatus::Ok;
    if (g == perception::GrabStatus::Ok) fs = pipe_.detect(left_, right_, cam, dets_);
    if (g == perception::GrabStatus::Ok && fs == perception::FrameStatus::Ok) {
      // The tracker's clock never stands still (the simulator stamps every frame before its
      // scenario starts at t = 0).
      if (frames_ > 0 && exposure_s <= last_exposure_) exposure_s = last_exposure_ + 1.0 / params_.rate_hz;
      tracker_.update(dets_, exposure_s);
      ++frames_;
      last_exposure_ = exposure_s;
      last_good_ = t0;
    } else if (g == perception::GrabStatus::EndOfStream) {
      logger_->info("end of the image stream: {} frames, {} bad, {} missed", frames_, bad_frames_, missed_frames_);
      publishStatus();
      return Step::Finished;
    } else {
      // Nothing usable: tracks age (an obstacle unseen past the persistence leaves the output).
      const std::string why = g != perception::GrabStatus::Ok ? perception::toString(g) : perception::toString(fs);
      if (g == perception::GrabStatus::NoFrame) ++missed_frames_;
      else ++bad_frames_;
      if (why != last_bad_ || (bad_frames_ + missed_frames_) % 100 == 1)
        logger_->warn("frame skipped: {} ({} bad, {} missed so far)", why, bad_frames_, missed_frames_);
      last_bad_ = why;
      last_exposure_ += 1.0 / params_.rate_hz;
      tracker_.age(last_exposure_);
    }
    // Nothing is published before the first frame is seen, nor once no usable frame came for the
    // persistence: an empty set would say "no obstacles" while nothing is being looked at. The arm
    // controller holds its hand while perception is silent.
    const bool seeing = frames_ > 0 && t0 - last_good_ <= std::chrono::duration<double>(params_.tracking.persistence_s);
    if (seeing) publish(last_exposure_, t0);
    if (seeing != seeing_) {
      if (!seeing) logger_->warn("no usable frame for {:.2f} s: phri/perception/arm_obstacles silent until one comes", params_.tracking.persistence_s);
      else if (frames_ > 1) logger_->info("frames usable again: publishing");
      seeing_ = seeing;
    }
    if (monitor_ && g == perception::GrabStatus::Ok && fs == perception::FrameStatus::Ok &&
        !monitor_->offer(left_, right_, exposure_s, now_s) && !monitor_said_) {
      logger_->warn("monitoring: images of type {} not sent (expected 8-bit BGR)", left_.type());
      monitor_said_ = true;
    }
    steerNeck(q);
    if (++ticks_ % std::max(1, static_cast<int>(params_.rate_hz / 2)) == 0) publishStatus();
    return Step::Continue;
  }

  void safeStop() noexcept override {
    try {  // an empty obstacle set would tell the arm the way is clear: send nothing more instead
      publishStatus();
    } catch (...) {
    }
  }

 private:
  Eigen::Vector3d restGaze() const { return {params_.rest_gaze_mm[0], params_.rest_gaze_mm[1], params_.rest_gaze_mm[2]}; }

  void publish(double t, Clock::time_point t0) {
    points_.clear();
    int dropped = 0;
    std::optional<perception::Track> best_target, best_person;
    tracker_.forEachPublished(t, [&](const perception::Track& k) {
      const auto& c = params_.classes[static_cast<std::size_t>(k.cls)];
      switch (c.role) {
        case perception::ObjectRole::Obstacle:
        case perception::ObjectRole::Person:
          perception::appendObstaclePoints(k, c, points_, 128, &dropped);
          if (c.role == perception::ObjectRole::Person && (!best_person || k.last_seen_s > best_person->last_seen_s)) best_person = k;
          break;
        case perception::ObjectRole::Target:
        case perception::ObjectRole::Handle:
          if (!best_target || k.position_mm.norm() < best_target->position_mm.norm()) best_target = k;
          break;
      }
      if (k.cls == look_cls_ && (!look_ || k.last_seen_s > look_->last_seen_s)) look_ = k;
    });
    if (dropped && ++dropped_logs_ < 10) logger_->warn("phri/perception/arm_obstacles.points: {} points over 128 not sent", dropped);
    const double latency_ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    obs_.points().clear();
    for (const auto& p : points_) {
      if (!p.position_mm.allFinite() || !std::isfinite(p.effective_radius_mm)) continue;  // never sent
      phri::msg::ObstaclePoint m;
      m.id(p.id);
      m.position_mm().x(p.position_mm.x()), m.position_mm().y(p.position_mm.y()), m.position_mm().z(p.position_mm.z());
      m.effective_radius_mm(p.effective_radius_mm);
      obs_.points().push_back(m);
    }
    setTime(obs_.header().stamp(), t);
    obs_.latency_ms(latency_ms);
    obstacles_.write(obs_);
    writeTrack(object_, obj_, best_target, t, latency_ms);
    writeTrack(person_, per_, best_person, t, latency_ms);
    last_latency_ms_ = latency_ms;
    last_points_ = static_cast<std::uint32_t>(obs_.points().size());
  }

  void writeTrack(phri::dds::Writer<phri::msg::TrackedObjectPubSubType>& w, phri::msg::TrackedObject& m,
                  const std::optional<perception::Track>& k, double t, double latency_ms) {
    m.visible(k.has_value());
    if (k) {
      m.id(k->id);
      m.handle_mm().x(k->position_mm.x()), m.handle_mm().y(k->position_mm.y()), m.handle_mm().z(k->position_mm.z());
    }
    setTime(m.header().stamp(), t);
    m.latency_ms(latency_ms);
    w.write(m);
  }

  void steerNeck(const perception::NeckState& now) {
    const Eigen::Vector3d goal_point = look_ ? look_->position_mm : restGaze();
    look_.reset();
    cmd_ = perception::stepToward(params_.neck, now, perception::lookAtAngles(params_.neck, goal_point), 1.0 / params_.rate_hz);
    neck_out_.pan_rad(cmd_.pan_rad), neck_out_.tilt_rad(cmd_.tilt_rad);
    setTimeNow(neck_out_.header().stamp());
    neck_cmd_.write(neck_out_);
  }

  void publishStatus() {
    st_.frames(frames_), st_.bad_frames(bad_frames_), st_.missed_frames(missed_frames_);
    st_.last_bad(last_bad_.substr(0, 63));
    st_.detections(static_cast<std::uint32_t>(dets_.size())), st_.tracks(last_points_);
    st_.latency_ms(last_latency_ms_);
    st_.camera_ok(last_bad_.empty() || frames_ > 0);
    setTimeNow(st_.header().stamp());
    status_.write(st_);
  }

  Logger logger_;
  perception::PerceptionParams params_;
  perception::StereoCalibration calib_;
  perception::StereoPipeline pipe_;
  perception::Tracker tracker_;
  std::unique_ptr<perception::ImageSource> source_;
  SimulatorSource* sim_ = nullptr;
  std::optional<ImageMonitor> monitor_;
  bool monitor_said_ = false;
  int obstacle_cls_ = -1, look_cls_ = -1;
  std::optional<perception::Track> look_;
  phri::dds::Reader<phri::msg::NeckJointsPubSubType> neck_state_;
  phri::dds::Writer<phri::msg::ObstacleArrayPubSubType> obstacles_;
  phri::dds::Writer<phri::msg::TrackedObjectPubSubType> object_, person_;
  phri::dds::Writer<phri::msg::NeckJointsPubSubType> neck_cmd_;
  phri::dds::Writer<phri::msg::PerceptionStatusPubSubType> status_;
  phri::msg::NeckJoints neck_msg_, neck_out_;
  phri::msg::ObstacleArray obs_;
  phri::msg::TrackedObject obj_, per_;
  phri::msg::PerceptionStatus st_;
  cv::Mat left_, right_;
  std::vector<perception::Detection> dets_;
  std::vector<perception::OutputPoint> points_;
  perception::NeckState cmd_;
  bool neck_seen_ = false, seeing_ = false;
  Clock::time_point last_good_{};
  std::uint32_t frames_ = 0, bad_frames_ = 0, missed_frames_ = 0, last_points_ = 0;
  int dropped_logs_ = 0;
  std::string last_bad_;
  double last_exposure_ = 0, last_latency_ms_ = 0;
  std::uint64_t ticks_ = 0;
};
}  // namespace

int main(int argc, char** argv) {
  return phri::runComponent(argc, argv, "perception",
                            [](phri::ProcessContext& ctx) { return std::make_unique<PerceptionComponent>(ctx); });
}
