#pragma once
// What a camera sees, frame by frame: one still image repeated, a numbered sequence given as a
// printf pattern (left_%04d.png), a directory of images (sorted by name), or a video file read
// through cv::VideoCapture. Sequences and videos loop when they run out (counted in loops()).
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace stereovp::camera {

class ImageSource {
 public:
  virtual ~ImageSource() = default;
  // The BGR (or gray) 8-bit image of frame n; frames are asked for in increasing order.
  virtual const cv::Mat& frame(uint64_t n) = 0;
  virtual cv::Size size() const = 0;
  virtual std::string describe() const = 0;
  uint64_t loops() const { return loops_; }

 protected:
  uint64_t loops_ = 0;
};

// Picks the kind from the argument: an existing directory, a pattern containing '%', a file
// OpenCV reads as an image, else a video. Throws InputError with the path on any failure, and
// when frames of a sequence differ in size.
std::unique_ptr<ImageSource> open_image_source(const std::string& spec, const std::string& role);

// A fixed image (the built-in scene).
std::unique_ptr<ImageSource> still_image_source(const cv::Mat& image, const std::string& name);

}  // namespace stereovp::camera
