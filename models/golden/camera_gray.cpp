#include "camera_gray.h"

#include "errors.h"

namespace stereovp::golden {

cv::Mat camera_gray(const cv::Mat& source) {
  if (source.depth() != CV_8U || (source.channels() != 1 && source.channels() != 3 && source.channels() != 4))
    throw InputError("camera gray needs an 8-bit image with 1, 3 or 4 channels");
  cv::Mat gray(source.rows, source.cols, CV_8UC1);
  const int ch = source.channels();
  for (int y = 0; y < source.rows; ++y) {
    const uint8_t* s = source.ptr<uint8_t>(y);
    uint8_t* g = gray.ptr<uint8_t>(y);
    if (ch == 1) {
      for (int x = 0; x < source.cols; ++x) g[x] = camera_gray_from_rgb8(s[x], s[x], s[x]);
    } else {
      for (int x = 0; x < source.cols; ++x, s += ch) g[x] = camera_gray_from_rgb8(s[2], s[1], s[0]);
    }
  }
  return gray;
}

}  // namespace stereovp::golden
