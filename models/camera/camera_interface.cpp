#include "camera/camera_interface.h"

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
  for (int q = 0; q < gw; ++q)
    out.gray[size_t(q)] = golden::camera_gray_from_bayer12(red_row_[size_t(2 * q + 1)], blue_row_[size_t(2 * q + 1)],
                                                           blue_row_[size_t(2 * q)]);
  const int nw = words_per_line(gw);
  out.words.assign(size_t(nw), 0);
  out.edges.resize(size_t(nw));
  for (int q = 0; q < gw; ++q) out.words[size_t(q / 4)] |= uint32_t(out.gray[size_t(q)]) << (8 * (q % 4));
  const uint64_t row_edge = frame_start_edge + uint64_t(2 * p + 1) * g.row_pixclks;
  for (int k = 0; k < nw; ++k) out.edges[size_t(k)] = word_edge(row_edge, k, gw);
}

}  // namespace stereovp::camera
