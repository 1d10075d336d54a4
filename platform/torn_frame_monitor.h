#pragma once
// Torn processing-unit frames, found through the SSRAM's shadow tags (which write port and which
// of its frames last wrote each word): every word the PU's read ports R0/R1 fetch is checked, and
// a PU frame with one or more words that do not belong to its input frame is torn (counted once,
// however many words and whichever camera).
//
// "Its input frame" has two rules, because the two controls know different things:
//   kHandedOver  the direct configuration hands camera frame expected(c, n) to PU frame n (its
//                frame-buffer bookkeeping), so every word must carry that frame's tag -- a frame
//                overwritten before its first word is read is torn too;
//   kFirstWord   with firmware the buffers are the firmware's, so the board only knows that all
//                of a frame's words must come from the one camera frame its first word came from
//                (and from the camera of that port: power-up contents are torn from the start).
// One rule cannot serve both: under kFirstWord the direct single-buffer runs would count other
// words (and the log would name other frames); kHandedOver needs a hand-over firmware does not
// declare. Both keep the messages the two sides logged before.
#include <array>
#include <cstdint>
#include <functional>
#include <map>

#include "sram/sram_array.h"

namespace stereovp::platform {

class TornFrameMonitor {
 public:
  // Camera frame handed to PU frame n on camera c's port (kHandedOver).
  using Expected = std::function<uint32_t(int c, uint32_t n)>;
  // With `expected`: rule kHandedOver; without: kFirstWord.
  explicit TornFrameMonitor(const mem::SramArray& sram, Expected expected = {});

  // The PU's read port of camera c fetched the word at `addr` for PU frame n.
  void word_read(int c, uint32_t addr, uint32_t n) {
    const mem::SramTag tag = addr < mem::SramArray::kWords ? sram_.tag(addr) : mem::SramTag{};
    if (expected_) handed_over(c, tag, n);
    else first_word(c, tag, n);
  }

  uint64_t torn_frames() const { return torn_frames_; }
  uint64_t torn_words(uint32_t n) const {
    auto it = torn_words_.find(n);
    return it == torn_words_.end() ? 0 : it->second;
  }

 private:
  void handed_over(int c, const mem::SramTag& tag, uint32_t n);
  void first_word(int c, const mem::SramTag& tag, uint32_t n);
  // Counts a torn word of PU frame n; true for the frame's first one (log it then).
  bool torn(uint32_t n) {
    if (torn_words_[n]++ != 0) return false;
    ++torn_frames_;
    return true;
  }

  const mem::SramArray& sram_;
  Expected expected_;
  std::map<uint32_t, uint64_t> torn_words_;  // PU frame -> torn words
  uint64_t torn_frames_ = 0;
  // kHandedOver: the expected tag of the frame last looked up, per camera (fixed once assigned).
  std::array<uint32_t, 2> expected_of_{~uint32_t(0), ~uint32_t(0)}, want_{};
  // kFirstWord: the first word's tag of the last few frames per camera.
  std::array<std::map<uint32_t, mem::SramTag>, 2> first_tag_;
};

}  // namespace stereovp::platform
