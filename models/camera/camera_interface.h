#pragma once
// The camera interface of the thesis (§3.1.1): it keeps the red samples of each G1/R row in a
// line buffer and, while the following B/G2 row streams in, forms gray = (R + G2 + B) >> 2 from
// the 8 MSBs of the 12-bit samples (golden::camera_gray_from_bayer12), packs 4 gray pixels per
// 32-bit word (pixel x at byte x % 4, little-endian, each line starting on a word boundary, the
// last word zero-padded) and writes each word into its async FIFO one PIXCLK after the word's
// last G2 sample was captured.
#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "camera/d5m_sensor.h"

namespace stereovp::camera {

struct GrayLine {
  int line = 0;                  // gray line number in the frame (0 .. height/2 - 1)
  std::vector<uint8_t> gray;     // width/2 pixels
  std::vector<uint32_t> words;   // ceil(width/2 / 4) words
  std::vector<uint64_t> edges;   // PIXCLK edge (absolute) of each word's FIFO write
};

class CameraInterface {
 public:
  // Gray line p of the latched frame whose first row starts at PIXCLK edge frame_start_edge.
  void convert_line(D5mSensor& sensor, const cv::Mat& source, int p, uint64_t frame_start_edge, GrayLine& out);

  // Edge of the FIFO write of word k of gray line p: the line's B/G2 row (output row 2p+1)
  // starts at row_edge; the last quad q of word k has its G2 sample at row_edge + 2q + 1; the
  // interface registers the word and asserts winc on the next edge.
  static uint64_t word_edge(uint64_t row_edge, int k, int gray_width) {
    const int last_quad = std::min(4 * k + 3, gray_width - 1);
    return row_edge + uint64_t(2 * last_quad + 2);
  }
  static int words_per_line(int gray_width) { return (gray_width + 3) / 4; }
  // A line whose LVAL carried only `pixels` of its gray pixels: the rest are written as 0 (the
  // interface always writes a whole line's words, at the same edges).
  static void cut_line(GrayLine& line, int pixels);

 private:
  std::vector<uint16_t> red_row_, blue_row_;  // the line buffer (R of G1/R) and the B/G2 row
};

}  // namespace stereovp::camera
