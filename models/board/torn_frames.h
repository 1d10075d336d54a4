#pragma once
// Torn-frame check of the processing unit's input (simulation only; BOARD.TORN_FRAMES with
// firmware, stats.json's pu.torn_frames always): every word a PU read port fetches carries the
// SSRAM's tag of the camera port and frame that wrote it. A PU frame is torn when a word of one
// camera does not belong to the frame it should read -- counted once per PU frame, whichever
// camera, with its first torn word logged. word_read() is the PU read ports' PortHooks::word_read.
//
// "The frame it should read" has two rules, because the two ways of running the board know
// different things:
//   handed over  the platform's direct configuration hands camera frame expected(c, n) to PU
//                frame n (its frame-buffer bookkeeping), so every word must carry that frame's
//                tag: a frame overwritten before its first word is read is torn too;
//   first word   with firmware the buffers are the firmware's business, so all of a frame's words
//                of one camera must come from the frame of that camera their first word came
//                from (a word of another frame or camera, or one no camera wrote, is torn).
// One rule cannot serve both. Measured on the direct single-buffer run (`--frames 3 --set
// memory.layout=single`): the handed-over rule finds 4 torn PU frames, the first-word rule 1 (PU
// frame 0, 147,299 of its words torn) -- PU frames 1 and 2 read, consistently, all 153,600 words
// from a later camera frame than the one handed to them (frame 3 too, still being read at the
// end), which only the hand-over reveals. The handed-over rule in turn needs a hand-over, which
// firmware does not declare.
#include <array>
#include <cstdint>
#include <functional>
#include <map>

#include "bus/block_context.h"
#include "sram/sram_array.h"

namespace stereovp::board {

class TornFrameCheck {
 public:
  // The camera frame handed to PU frame n on camera c's read port.
  using Expected = std::function<std::uint32_t(int c, std::uint32_t n)>;
  // cam_port[c]: the controller write port of camera c, whose frames PU read port c must read.
  // With `expected` the handed-over rule, without it the first-word rule.
  TornFrameCheck(const mem::SramArray& sram, std::array<int, 2> cam_port, bus::Logger log = {},
                 Expected expected = {});

  // PU read port of camera c read the word at addr for PU frame n.
  void word_read(int c, std::uint32_t addr, std::uint32_t n) {
    const mem::SramTag tag = addr < mem::SramArray::kWords ? sram_.tag(addr) : mem::SramTag{};
    if (expected_) handed_over(c, tag, n);
    else first_word(c, tag, n);
  }
  std::uint64_t torn_frames() const { return torn_frames_; }
  // Torn words per PU frame (frames without any are absent).
  const std::map<std::uint32_t, std::uint64_t>& torn_words() const { return torn_words_; }
  std::uint64_t torn_words(std::uint32_t n) const {
    auto it = torn_words_.find(n);
    return it == torn_words_.end() ? 0 : it->second;
  }

 private:
  void handed_over(int c, const mem::SramTag& tag, std::uint32_t n);
  void first_word(int c, const mem::SramTag& tag, std::uint32_t n);
  // Counts a torn word of PU frame n; true for the frame's first one (to be logged).
  bool note_torn(std::uint32_t n) {
    if (torn_words_[n]++) return false;
    ++torn_frames_;
    return true;
  }

  const mem::SramArray& sram_;
  std::array<int, 2> cam_port_;
  bus::Logger log_;
  Expected expected_;
  // Handed over: the expected frame of the PU frame last looked up, per camera (a map look-up
  // once per frame and camera: the hand-over of frame n is fixed once made).
  std::array<std::uint32_t, 2> expected_of_{~std::uint32_t(0), ~std::uint32_t(0)}, want_{};
  // First word: tag of the first word of each (camera, PU frame), the last few frames only.
  std::array<std::map<std::uint32_t, mem::SramTag>, 2> first_tag_;
  std::map<std::uint32_t, std::uint64_t> torn_words_;
  std::uint64_t torn_frames_ = 0;
};

}  // namespace stereovp::board
