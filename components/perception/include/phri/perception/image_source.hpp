// Stereo pairs behind one interface: two V4L2 cameras (cv::VideoCapture), a folder of image pairs,
// two video files,
// or (in the process) the simulator. A source never throws in the loop: it says what happened.
#pragma once

#include "phri/perception/params.hpp"

#include <opencv2/core.hpp>

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace phri::perception {

class CameraError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class GrabStatus { Ok, NoFrame, Corrupt, EndOfStream, DeviceLost };
const char* toString(GrabStatus s);

class ImageSource {
 public:
  virtual ~ImageSource() = default;
  // The next pair; exposure_s is when it was taken (the source's clock: wall or scenario time).
  virtual GrabStatus grab(cv::Mat& left, cv::Mat& right, double& exposure_s) = 0;
  virtual std::string describe() const = 0;
  // The image size the source gives, when known before the first grab (0 x 0 otherwise): checked
  // against the calibration at set-up.
  virtual cv::Size size() const { return {}; }
};

// Throws CameraError naming the device that cannot be opened.
std::unique_ptr<ImageSource> openV4l2(int left_device, int right_device, int width_px, int height_px);
// Throws CameraError for a missing folder or one without left_*.png. A file that cannot be read is
// a Corrupt grab (counted and skipped), not an exception.
std::unique_ptr<ImageSource> openFiles(const std::string& folder, bool loop, double rate_hz);
// Two video files (any container and codec OpenCV's videoio reads), one per camera, frame by frame
// (exposure: frame / rate_hz). Throws CameraError for a file that cannot be opened, or videos of
// different sizes. A frame that cannot be decoded is Corrupt; the end of either is the end.
std::unique_ptr<ImageSource> openVideo(const std::string& left_file, const std::string& right_file, bool loop, double rate_hz);

}  // namespace phri::perception
