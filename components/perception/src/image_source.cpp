#include "phri/perception/image_source.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <tuple>

namespace phri::perception {

const char* toString(GrabStatus s) {
  switch (s) {
    case GrabStatus::Ok: return "ok";
    case GrabStatus::NoFrame: return "no frame";
    case GrabStatus::Corrupt: return "corrupt frame";
    case GrabStatus::EndOfStream: return "end of stream";
    case GrabStatus::DeviceLost: return "device lost";
  }
  return "?";
}

namespace {

double wallSeconds() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

class V4l2Source : public ImageSource {
 public:
  V4l2Source(int l, int r, int w, int h) : ld_(l), rd_(r) {
    for (auto [cap, dev, side] : {std::tuple{&left_, l, "left"}, std::tuple{&right_, r, "right"}}) {
      if (!cap->open(dev, cv::CAP_V4L2)) throw CameraError("camera device /dev/video" + std::to_string(dev) + " (" + side + ") cannot be opened");
      cap->set(cv::CAP_PROP_FRAME_WIDTH, w), cap->set(cv::CAP_PROP_FRAME_HEIGHT, h);
    }
    size_ = cv::Size(static_cast<int>(left_.get(cv::CAP_PROP_FRAME_WIDTH)), static_cast<int>(left_.get(cv::CAP_PROP_FRAME_HEIGHT)));
  }
  cv::Size size() const override { return size_; }
  GrabStatus grab(cv::Mat& l, cv::Mat& r, double& exposure_s) override {
    // Grab both first, then decode: the two exposures as close as the driver allows.
    const bool gl = left_.grab(), gr = right_.grab();
    exposure_s = wallSeconds();
    if (!gl || !gr) return left_.isOpened() && right_.isOpened() ? GrabStatus::NoFrame : GrabStatus::DeviceLost;
    if (!left_.retrieve(l) || !right_.retrieve(r) || l.empty() || r.empty()) return GrabStatus::Corrupt;
    return GrabStatus::Ok;
  }
  std::string describe() const override {
    return "V4L2 /dev/video" + std::to_string(ld_) + " + /dev/video" + std::to_string(rd_);
  }

 private:
  int ld_, rd_;
  cv::VideoCapture left_, right_;
  cv::Size size_;
};

class FileSource : public ImageSource {
 public:
  FileSource(const std::string& folder, bool loop, double rate_hz) : folder_(folder), loop_(loop), period_(1.0 / rate_hz) {
    if (!std::filesystem::is_directory(folder)) throw CameraError(folder + ": no such image folder");
    for (const auto& e : std::filesystem::directory_iterator(folder)) {
      const std::string n = e.path().filename().string();
      if (n.rfind("left_", 0) == 0) names_.push_back(n.substr(5));
    }
    std::sort(names_.begin(), names_.end());
    if (names_.empty()) throw CameraError(folder + ": no left_*.png image pairs");
    const cv::Mat first = cv::imread((std::filesystem::path(folder_) / ("left_" + names_[0])).string(), cv::IMREAD_COLOR);
    size_ = first.size();
  }
  cv::Size size() const override { return size_; }
  GrabStatus grab(cv::Mat& l, cv::Mat& r, double& exposure_s) override {
    if (next_ >= names_.size()) {
      if (!loop_) return GrabStatus::EndOfStream;
      next_ = 0;
    }
    const std::string n = names_[next_++];
    exposure_s = static_cast<double>(frame_++) * period_;
    l = cv::imread((std::filesystem::path(folder_) / ("left_" + n)).string(), cv::IMREAD_COLOR);
    r = cv::imread((std::filesystem::path(folder_) / ("right_" + n)).string(), cv::IMREAD_COLOR);
    return l.empty() || r.empty() ? GrabStatus::Corrupt : GrabStatus::Ok;
  }
  std::string describe() const override { return "image pairs in " + folder_ + " (" + std::to_string(names_.size()) + ")"; }

 private:
  std::string folder_;
  bool loop_;
  double period_;
  std::vector<std::string> names_;
  cv::Size size_;
  std::size_t next_ = 0;
  long frame_ = 0;
};

class VideoSource : public ImageSource {
 public:
  VideoSource(const std::string& lf, const std::string& rf, bool loop, double rate_hz) : lf_(lf), rf_(rf), loop_(loop), period_(1.0 / rate_hz) {
    for (auto [cap, f, side] : {std::tuple{&left_, lf, "left"}, std::tuple{&right_, rf, "right"}}) {
      if (!std::filesystem::is_regular_file(f)) throw CameraError(f + ": no such video file (" + side + ")");
      if (!cap->open(f, cv::CAP_ANY)) throw CameraError(f + ": cannot be opened as a video (" + side + ")");
    }
    auto sizeOf = [](cv::VideoCapture& c) {
      return cv::Size(static_cast<int>(c.get(cv::CAP_PROP_FRAME_WIDTH)), static_cast<int>(c.get(cv::CAP_PROP_FRAME_HEIGHT)));
    };
    size_ = sizeOf(left_);
    if (sizeOf(right_) != size_)
      throw CameraError(rf + ": expected " + std::to_string(size_.width) + "x" + std::to_string(size_.height) + " frames as " + lf +
                        ", got " + std::to_string(sizeOf(right_).width) + "x" + std::to_string(sizeOf(right_).height));
  }
  cv::Size size() const override { return size_; }
  GrabStatus grab(cv::Mat& l, cv::Mat& r, double& exposure_s) override {
    bool gl = left_.grab(), gr = right_.grab();
    if ((!gl || !gr) && loop_ && frame_ > 0) {
      left_.set(cv::CAP_PROP_POS_FRAMES, 0), right_.set(cv::CAP_PROP_POS_FRAMES, 0);
      gl = left_.grab(), gr = right_.grab();
    }
    if (!gl || !gr) return GrabStatus::EndOfStream;
    exposure_s = static_cast<double>(frame_++) * period_;
    if (!left_.retrieve(l) || !right_.retrieve(r) || l.empty() || r.empty()) return GrabStatus::Corrupt;
    return GrabStatus::Ok;
  }
  std::string describe() const override { return "videos " + lf_ + " + " + rf_; }

 private:
  std::string lf_, rf_;
  bool loop_;
  double period_;
  cv::VideoCapture left_, right_;
  cv::Size size_;
  long frame_ = 0;
};

}  // namespace

std::unique_ptr<ImageSource> openVideo(const std::string& left_file, const std::string& right_file, bool loop, double rate_hz) {
  return std::make_unique<VideoSource>(left_file, right_file, loop, rate_hz);
}

std::unique_ptr<ImageSource> openV4l2(int left_device, int right_device, int width_px, int height_px) {
  return std::make_unique<V4l2Source>(left_device, right_device, width_px, height_px);
}

std::unique_ptr<ImageSource> openFiles(const std::string& folder, bool loop, double rate_hz) {
  return std::make_unique<FileSource>(folder, loop, rate_hz);
}

}  // namespace phri::perception
