#pragma once
// Camera gray: what the disparity core sees when an image goes through the camera path.
// A source RGB pixel becomes a 2x2 Bayer quad of 12-bit samples (v8 << 4); the camera interface
// keeps the 8 MSBs of R, G2 and B and forms gray = (R + G2 + B) >> 2 (thesis eq. 3.4): adding
// before the shift keeps the low bits that dividing each term first would lose.
#include <cstdint>
#include <string>

#include <opencv2/core.hpp>

namespace stereovp::golden {

// From the three 12-bit Bayer samples of one quad (G1 is not used by the interface).
inline uint8_t camera_gray_from_bayer12(uint16_t r12, uint16_t g2_12, uint16_t b12) {
  return uint8_t(((r12 >> 4) + (g2_12 >> 4) + (b12 >> 4)) >> 2);
}

// From an 8-bit source pixel: the sensor's v8 << 4 sample keeps v8 as its 8 MSBs.
inline uint8_t camera_gray_from_rgb8(uint8_t r, uint8_t g, uint8_t b) {
  return camera_gray_from_bayer12(uint16_t(r << 4), uint16_t(g << 4), uint16_t(b << 4));
}

// CV_8UC1 (R = G = B), CV_8UC3 (BGR, OpenCV's order) or CV_8UC4 (BGRA) -> CV_8UC1.
// Throws InputError for any other type.
cv::Mat camera_gray(const cv::Mat& source);

}  // namespace stereovp::golden
