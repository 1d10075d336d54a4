// Torn-frame check of the processing unit's input (torn_frames.h).
#include "board/torn_frames.h"

#include <string>

namespace stereovp::board {

namespace {
const char* side(int c) { return c == 0 ? "left" : "right"; }
}  // namespace

TornFrameCheck::TornFrameCheck(const mem::SramArray& sram, std::array<int, 2> cam_port, bus::Logger log,
                               Expected expected)
    : sram_(sram), cam_port_(cam_port), log_(std::move(log)), expected_(std::move(expected)) {}

void TornFrameCheck::handed_over(int c, const mem::SramTag& tag, uint32_t n) {
  bool torn = tag.port != cam_port_[size_t(c)];
  if (!torn) {
    if (n != expected_of_[size_t(c)]) want_[size_t(c)] = expected_(c, n), expected_of_[size_t(c)] = n;
    torn = tag.frame != want_[size_t(c)];
  }
  if (torn && note_torn(n))
    log_.warning("board", "PU frame " + std::to_string(n) + " reads a torn " + side(c) + " frame (word of camera frame " +
                              std::to_string(tag.frame) + ", expected " + std::to_string(expected_(c, n)) + ")");
}

void TornFrameCheck::first_word(int c, const mem::SramTag& tag, uint32_t n) {
  auto& first = first_tag_[size_t(c)];
  auto it = first.find(n);
  bool torn = false;
  if (it == first.end()) {
    first[n] = tag;
    // Words no camera wrote (power-up contents) or of the other camera are torn from the start.
    torn = tag.port != cam_port_[size_t(c)];
    if (first.size() > 8) first.erase(first.begin());
  } else {
    torn = it->second.port != tag.port || it->second.frame != tag.frame;
  }
  if (torn && note_torn(n))
    log_.warning("board", "PU frame " + std::to_string(n) + " reads a torn " + side(c) + " frame (a word of " +
                              (tag.port == mem::SramTag::kNoPort
                                   ? std::string("no camera frame")
                                   : "port " + std::to_string(tag.port) + " frame " + std::to_string(tag.frame)) +
                              ")");
}

}  // namespace stereovp::board
