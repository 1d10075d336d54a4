#pragma once
// The TRDB-D5M's parallel output at pin level: the sensor model's Bayer stream on FVAL, LVAL and
// D[11:0], edge by edge, for RTL that captures it (rtl/camif, the board top in Verilator).
//
// Timing is the sensor model's (d5m_sensor.h), in PIXCLK rising edges counted from the first
// frame's start: FVAL is high at the edges [start, start + height * row_pixclks), LVAL at
// [row start, row start + width) of each row, and sample j of a row is on D at row start + j.
// The MT9P001 launches D, FVAL and LVAL on PIXCLK's falling edge (R0x0A[15] Invert_Pixel_Clock
// clear, its reset value), so pins(k) are the values a capture flop sees at rising edge k; a
// simulation drives them at the falling edge before it.
//
// Each frame latches the sensor registers (D5mSensor::begin_frame) at its first edge and reads
// its source image through the callback, in increasing frame order, like CameraModule. Outside
// LVAL the data sheet leaves D undefined: the driver puts a seeded pseudo-random value on it, so
// a capture that samples D outside LVAL shows.
#include <cstdint>
#include <functional>
#include <vector>

#include <opencv2/core.hpp>

#include "camera/d5m_sensor.h"

namespace stereovp::camera {

struct D5mPins {
  bool fval = false, lval = false;
  uint16_t d = 0;  // 12 bits
};

class D5mPinDriver {
 public:
  using FrameSource = std::function<const cv::Mat&(uint64_t frame)>;
  D5mPinDriver(D5mSensor& sensor, FrameSource source, uint64_t blank_seed = 1);

  // The pins at rising edge k. Edges must not decrease from one call to the next.
  D5mPins pins(uint64_t k);

  // Of the frame the last pins() call is in: its index, first edge and latched geometry.
  uint64_t frame() const { return frame_; }
  uint64_t frame_start_edge() const { return frame_start_; }
  const D5mGeometry& geometry() const { return sensor_.frame_geometry(); }
  // First edge of the next frame (the current frame's start + its frame_pixclks).
  uint64_t next_frame_edge() const { return frame_start_ + sensor_.frame_geometry().frame_pixclks; }

 private:
  void begin_frame(uint64_t start);
  uint16_t blank_value();
  D5mSensor& sensor_;
  FrameSource source_;
  const cv::Mat* image_ = nullptr;
  bool started_ = false;
  uint64_t frame_ = 0, frame_start_ = 0, last_edge_ = 0;
  int row_ = -1;  // row whose samples are in row_samples_
  std::vector<uint16_t> row_samples_;
  uint64_t blank_state_;
};

}  // namespace stereovp::camera
