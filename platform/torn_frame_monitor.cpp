#include "torn_frame_monitor.h"

#include <string>

#include "logging.h"
#include "memctrl/config.h"

namespace stereovp::platform {

namespace {
const char* side(int c) { return c == 0 ? "left" : "right"; }
}  // namespace

TornFrameMonitor::TornFrameMonitor(const mem::SramArray& sram, Expected expected)
    : sram_(sram), expected_(std::move(expected)) {}

void TornFrameMonitor::handed_over(int c, const mem::SramTag& tag, uint32_t n) {
  bool is_torn = tag.port != mem::port::kCam[c];
  if (!is_torn) {
    // A map look-up once per frame and camera: the hand-over of frame n is fixed once made.
    if (n != expected_of_[size_t(c)]) want_[size_t(c)] = expected_(c, n), expected_of_[size_t(c)] = n;
    is_torn = tag.frame != want_[size_t(c)];
  }
  if (is_torn && torn(n))
    log_warning("board", "PU frame " + std::to_string(n) + " reads a torn " + side(c) + " frame (word of camera frame " +
                             std::to_string(tag.frame) + ", expected " + std::to_string(expected_(c, n)) + ")");
}

void TornFrameMonitor::first_word(int c, const mem::SramTag& tag, uint32_t n) {
  auto& first = first_tag_[size_t(c)];
  auto it = first.find(n);
  bool is_torn = false;
  if (it == first.end()) {
    first[n] = tag;
    // Words no camera wrote (power-up contents) or of the other camera are torn from the start.
    is_torn = tag.port != mem::port::kCam[c];
    if (first.size() > 8) first.erase(first.begin());
  } else {
    is_torn = it->second.port != tag.port || it->second.frame != tag.frame;
  }
  if (is_torn && torn(n))
    log_warning("board", "PU frame " + std::to_string(n) + " reads a torn " + side(c) + " frame (a word of " +
                             (tag.port == mem::SramTag::kNoPort
                                  ? std::string("no camera frame")
                                  : "port " + std::to_string(tag.port) + " frame " + std::to_string(tag.frame)) +
                             ")");
}

}  // namespace stereovp::platform
