#pragma once
// Torn-frame check of the processing unit's input (simulation only, behind BOARD.TORN_FRAMES):
// every word a PU read port fetches carries the SSRAM's tag of the camera port and frame that
// wrote it. A PU frame is torn when its words of one camera do not all come from one frame of
// that camera -- a word of another frame or camera, or one no camera wrote (power-up contents).
// word_read() is the PU read ports' PortHooks::word_read; the first torn word of each PU frame
// is logged.
#include <array>
#include <cstdint>
#include <map>

#include "bus/block_context.h"
#include "sram/sram_array.h"

namespace stereovp::board {

class TornFrameCheck {
 public:
  // cam_port[c]: the controller write port of camera c, whose frames PU read port c must read.
  TornFrameCheck(const mem::SramArray& sram, std::array<int, 2> cam_port, bus::Logger log = {});

  // PU read port of camera c read the word at addr for PU frame n.
  void word_read(int c, std::uint32_t addr, std::uint32_t n);
  std::uint64_t torn_frames() const { return torn_frames_; }
  // Torn words per PU frame (frames without any are absent).
  const std::map<std::uint32_t, std::uint64_t>& torn_words() const { return torn_words_; }

 private:
  void note_torn(std::uint32_t n, int c, const mem::SramTag& tag);

  const mem::SramArray& sram_;
  std::array<int, 2> cam_port_;
  bus::Logger log_;
  // Tag of the first word of each (camera, PU frame): the last few frames only.
  std::array<std::map<std::uint32_t, mem::SramTag>, 2> first_tag_;
  std::map<std::uint32_t, std::uint64_t> torn_words_;
  std::uint64_t torn_frames_ = 0;
};

}  // namespace stereovp::board
