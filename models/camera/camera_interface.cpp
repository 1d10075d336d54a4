#include "camera/camera_interface.h"

#include <algorithm>

#include "golden/camera_gray.h"

namespace stereovp::camera {

void CameraInterface::convert_line(D5mSensor& sensor, const cv::Mat& source, int p, uint64_t frame_start_edge,
                                   GrayLine& out) {
  const D5mGeometry& g = sensor.frame_geometry();
  const int gw = g.width / 2;
  red_row_.resize(size_t(g.width));
  blue_row_.resize(size_t(g.width));
  sensor.read_row(source, 2 * p, red_row_.data());
  sensor.read_row(source, 2 * p + 1, blue_row_.data());
  out.line = p;
  out.gray.resize(size_t(gw));
  const uint16_t* red = red_row_.data();
  const uint16_t* blue = blue_row_.data();
  uint8_t* gray = out.gray.data();
  for (int q = 0; q < gw; ++q) gray[q] = golden::camera_gray_from_bayer12(red[2 * q + 1], blue[2 * q + 1], blue[2 * q]);
  // Four pixels a word, pixel x at byte x % 4; the last word's missing bytes stay zero.
  const int nw = words_per_line(gw);
  out.words.resize(size_t(nw));
  out.edges.resize(size_t(nw));
  uint32_t* words = out.words.data();
  const int full = gw / 4;
  const uint8_t* px = gray;
  for (int k = 0; k < full; ++k, px += 4)
    words[k] = uint32_t(px[0]) | uint32_t(px[1]) << 8 | uint32_t(px[2]) << 16 | uint32_t(px[3]) << 24;
  if (full < nw) {
    uint32_t w = 0;
    for (int b = 0; b < gw - 4 * full; ++b) w |= uint32_t(px[b]) << (8 * b);
    words[full] = w;
  }
  const uint64_t row_edge = frame_start_edge + uint64_t(2 * p + 1) * g.row_pixclks;
  for (int k = 0; k < nw; ++k) out.edges[size_t(k)] = word_edge(row_edge, k, gw);
}

void CameraInterface::cut_line(GrayLine& line, int pixels) {
  for (size_t x = size_t(std::max(pixels, 0)); x < line.gray.size(); ++x) {
    line.gray[x] = 0;
    line.words[x / 4] &= ~(0xffu << (8 * (x % 4)));
  }
}

}  // namespace stereovp::camera
