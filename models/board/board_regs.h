#pragma once
// The board block (register map type "board"): what the DE2-70 itself gives the firmware --
// ID and register-map VERSION, the toggle switches SW[17:0], the red LEDs, the scene size and
// frame count the run was configured with, a microsecond timer -- and the simulation-only
// TORN_FRAMES counter.
//
// It lives in models/board/ rather than platform/: like every other block it is a model behind a
// TLM socket that depends only on injected interfaces (the board's catch-up, a torn-frame count),
// so it can be tested alone; platform/ only wires it. The torn-frame check it reports
// (torn_frames.h) sits beside it for the same reason.
#include <cstdint>
#include <functional>

#include "bus/block_context.h"
#include "bus/register.h"

namespace stereovp::board {

class BoardRegs {
 public:
  struct Config {
    std::uint32_t switches = 0;  // SW[17:0]
    int width = 0, height = 0;   // the scene
    std::uint32_t frames = 0;    // frames the run asks for
  };
  // torn_frames: PU frames so far that read a torn camera frame (after catching up).
  BoardRegs(sc_core::sc_module_name name, const Config& cfg, bus::CatchUp& sync,
            std::function<std::uint64_t()> torn_frames);

  bus::RegisterBlock& block() { return block_; }
  const bus::RegisterBlock& block() const { return block_; }
  std::uint32_t leds() const { return block_.reg("LEDS").value(); }
  std::uint32_t switches() const { return block_.reg("SWITCHES").value(); }

 private:
  bus::RegisterBlock block_;
  bus::CatchUp& sync_;
  std::function<std::uint64_t()> torn_frames_;
};

}  // namespace stereovp::board
