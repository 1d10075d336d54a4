// Torn-frame check of the processing unit's input (torn_frames.h).
#include "board/torn_frames.h"

#include <string>

namespace stereovp::board {

TornFrameCheck::TornFrameCheck(const mem::SramArray& sram, std::array<int, 2> cam_port, bus::Logger log)
    : sram_(sram), cam_port_(cam_port), log_(std::move(log)) {}

void TornFrameCheck::word_read(int c, uint32_t addr, uint32_t n) {
  const mem::SramTag tag = addr < mem::SramArray::kWords ? sram_.tag(addr) : mem::SramTag{};
  auto& first = first_tag_[size_t(c)];
  auto it = first.find(n);
  if (it == first.end()) {
    first[n] = tag;
    // Words no camera wrote (power-up contents) or of the other camera are torn from the start.
    if (tag.port != cam_port_[size_t(c)]) note_torn(n, c, tag);
    if (first.size() > 8) first.erase(first.begin());
  } else if (it->second.port != tag.port || it->second.frame != tag.frame) {
    note_torn(n, c, tag);
  }
}

void TornFrameCheck::note_torn(uint32_t n, int c, const mem::SramTag& tag) {
  if (torn_words_[n]++) return;
  ++torn_frames_;
  log_.warning("board", "PU frame " + std::to_string(n) + " reads a torn " + (c == 0 ? "left" : "right") +
                            " frame (a word of " +
                            (tag.port == mem::SramTag::kNoPort
                                 ? std::string("no camera frame")
                                 : "port " + std::to_string(tag.port) + " frame " + std::to_string(tag.frame)) +
                            ")");
}

}  // namespace stereovp::board
