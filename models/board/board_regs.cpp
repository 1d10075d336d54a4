// The board block (board_regs.h).
#include "board/board_regs.h"

#include "regmap_gen.h"

namespace stereovp::board {

BoardRegs::BoardRegs(sc_core::sc_module_name name, const Config& cfg, bus::CatchUp& sync,
                     std::function<std::uint64_t()> torn_frames)
    : block_(name, regmap::kType_board), sync_(sync), torn_frames_(std::move(torn_frames)) {
  using bus::ps_t;
  block_.reg("SWITCHES").set(cfg.switches);
  block_.reg("SCENE_SIZE").set(uint32_t(cfg.width) | uint32_t(cfg.height) << 16);
  block_.reg("FRAMES").set(cfg.frames);
  block_.reg("TIME_US").on_read([](ps_t t) { return uint32_t(t / 1000000); });
  block_.reg("TORN_FRAMES").on_read([this](ps_t t) {
    sync_.catch_up(t);
    return uint32_t(torn_frames_ ? torn_frames_() : 0);
  });
}

}  // namespace stereovp::board
