#include "camera/d5m_pins.h"

#include <stdexcept>
#include <string>

namespace stereovp::camera {

D5mPinDriver::D5mPinDriver(D5mSensor& sensor, FrameSource source, uint64_t blank_seed)
    : sensor_(sensor), source_(std::move(source)), blank_state_(blank_seed | 1) {}

void D5mPinDriver::begin_frame(uint64_t start) {
  if (started_) {
    // Rows a caller jumped over are still read: the noise draws stay those of every row.
    const int height = sensor_.frame_geometry().height;
    while (row_ + 1 < height) sensor_.read_row(*image_, ++row_, row_samples_.data());
    ++frame_;
  }
  started_ = true;
  frame_start_ = start;
  sensor_.begin_frame();  // geometry and gain writes take effect here
  image_ = &source_(frame_);
  row_ = -1;
  row_samples_.resize(size_t(sensor_.frame_geometry().width));
}

uint16_t D5mPinDriver::blank_value() {
  // xorshift64: cheap, seeded, reproducible.
  blank_state_ ^= blank_state_ << 13;
  blank_state_ ^= blank_state_ >> 7;
  blank_state_ ^= blank_state_ << 17;
  return uint16_t(blank_state_ & 0xFFF);
}

D5mPins D5mPinDriver::pins(uint64_t k) {
  if (started_ && k < last_edge_)
    throw std::logic_error("D5mPinDriver: edge " + std::to_string(k) + " after edge " + std::to_string(last_edge_));
  last_edge_ = k;
  if (!started_) begin_frame(0);
  while (k >= next_frame_edge()) begin_frame(next_frame_edge());
  const D5mGeometry& g = sensor_.frame_geometry();
  const uint64_t rel = k - frame_start_;
  const uint64_t row = rel / g.row_pixclks, col = rel % g.row_pixclks;
  D5mPins p;
  p.fval = row < uint64_t(g.height);
  p.lval = p.fval && col < uint64_t(g.width);
  if (!p.lval) {
    p.d = blank_value();
    return p;
  }
  // Rows are read once each, in order (the read-noise draws then follow the model's order).
  while (row_ < int(row)) sensor_.read_row(*image_, ++row_, row_samples_.data());
  p.d = row_samples_[size_t(col)];
  return p;
}

}  // namespace stereovp::camera
