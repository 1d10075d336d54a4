// The controller's RTL register block (rtl/memctrl/memctrl_regs.v) on its Avalon-MM bus: reset
// values (the VGA port enabled with its power-up frame), the refusals of the C++ block
// (models/memctrl/memctrl_regs.cpp: policy 3, an empty geometry or a frame leaving the SSRAM,
// a BASE moving an enabled port's frame out), geometry latched at enable with the address
// generator's restart, sticky loss flags with write-1-to-clear, and the hardware counters.
#include "Vmemctrl_regs.h"
#include "verilated.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <memory>

namespace {

constexpr std::uint32_t kOkay = 0, kSlvErr = 2;
// Byte offsets of platform/regmap.rdl's memctrl block.
constexpr std::uint32_t kCtrl = 0x00, kErrStatus = 0x04, kErrClear = 0x08, kCycles = 0x0C, kBusy = 0x10;
constexpr std::uint32_t port_reg(int p, std::uint32_t off) { return 0x100 + 0x20 * p + off; }
constexpr std::uint32_t kBase = 0x00, kWpl = 0x04, kStride = 0x08, kLines = 0x0C, kPortCtrl = 0x10, kWords = 0x14,
                        kFrames = 0x18, kHighWater = 0x1C;

class Regs {
 public:
  Regs() : top_(std::make_unique<Vmemctrl_regs>(&ctx_)) {
    top_->rst_n = 0;
    cycle();
    top_->rst_n = 1;
  }
  void cycle() {
    top_->clk = 0;
    top_->eval();
    top_->clk = 1;
    top_->eval();
    top_->avs_read = 0;
    top_->avs_write = 0;
    top_->loss = 0;
    top_->st_acc = 0;
    top_->st_busy = 0;
    top_->clk = 0;
    top_->eval();
  }
  std::uint32_t write(std::uint32_t byte_addr, std::uint32_t v) {
    top_->avs_address = byte_addr >> 2;
    top_->avs_write = 1;
    top_->avs_writedata = v;
    cycle();
    EXPECT_TRUE(top_->avs_writeresponsevalid);
    return top_->avs_response;
  }
  std::uint32_t read(std::uint32_t byte_addr, std::uint32_t* resp = nullptr) {
    top_->avs_address = byte_addr >> 2;
    top_->avs_read = 1;
    cycle();
    EXPECT_TRUE(top_->avs_readdatavalid);
    if (resp) *resp = top_->avs_response;
    return top_->avs_readdata;
  }
  std::uint32_t cfg(const VlWide<5>& v, int p) const {  // a 19-bit per-port field
    std::uint32_t x = 0;
    for (int b = 0; b < 19; ++b) {
      const int bit = 19 * p + b;
      x |= ((v[bit / 32] >> (bit % 32)) & 1u) << b;
    }
    return x;
  }
  Vmemctrl_regs& top() { return *top_; }

 private:
  VerilatedContext ctx_;
  std::unique_ptr<Vmemctrl_regs> top_;
};

TEST(MemctrlRegsRtl, ResetValuesVgaPortEnabled) {
  Regs r;
  EXPECT_EQ(r.read(kCtrl), 0u);
  EXPECT_EQ(r.top().cfg_enable, 0x40u);
  EXPECT_EQ(r.read(port_reg(6, kWpl)), 160u);
  EXPECT_EQ(r.read(port_reg(6, kStride)), 160u);
  EXPECT_EQ(r.read(port_reg(6, kLines)), 480u);
  EXPECT_EQ(r.read(port_reg(6, kPortCtrl)), 1u);
  EXPECT_EQ(r.cfg(r.top().cfg_words_per_line, 6), 160u);
  EXPECT_EQ(r.cfg(r.top().cfg_lines_per_frame, 6), 480u);
  EXPECT_EQ(r.read(port_reg(0, kWpl)), 0u);
  EXPECT_EQ(r.read(port_reg(0, kPortCtrl)), 0u);
}

TEST(MemctrlRegsRtl, PolicyThreeRefused) {
  Regs r;
  EXPECT_EQ(r.write(kCtrl, 2), kOkay);
  EXPECT_EQ(r.top().cfg_policy, 2u);
  EXPECT_EQ(r.write(kCtrl, 3), kSlvErr);
  EXPECT_EQ(r.top().cfg_policy, 2u);
  EXPECT_EQ(r.read(kCtrl), 2u);
}

TEST(MemctrlRegsRtl, EnableLatchesGeometryAndRestarts) {
  Regs r;
  EXPECT_EQ(r.write(port_reg(0, kBase), 1000), kOkay);
  EXPECT_EQ(r.write(port_reg(0, kWpl), 160), kOkay);
  EXPECT_EQ(r.write(port_reg(0, kStride), 200), kOkay);
  EXPECT_EQ(r.write(port_reg(0, kLines), 480), kOkay);
  EXPECT_EQ(r.top().port_restart, 0u);
  EXPECT_EQ(r.write(port_reg(0, kPortCtrl), 1), kOkay);
  EXPECT_EQ(r.top().port_restart, 1u);  // one pulse
  EXPECT_EQ(r.top().cfg_enable & 1u, 1u);
  EXPECT_EQ(r.cfg(r.top().cfg_base, 0), 1000u);
  EXPECT_EQ(r.cfg(r.top().cfg_words_per_line, 0), 160u);
  EXPECT_EQ(r.cfg(r.top().cfg_line_stride, 0), 200u);
  EXPECT_EQ(r.cfg(r.top().cfg_lines_per_frame, 0), 480u);
  r.cycle();
  EXPECT_EQ(r.top().port_restart, 0u);
  // A later geometry write waits for the next enable; the base moves at once (the address
  // generator takes it at the next frame start).
  EXPECT_EQ(r.write(port_reg(0, kWpl), 80), kOkay);
  EXPECT_EQ(r.cfg(r.top().cfg_words_per_line, 0), 160u);
  EXPECT_EQ(r.write(port_reg(0, kBase), 2000), kOkay);
  EXPECT_EQ(r.cfg(r.top().cfg_base, 0), 2000u);
  // Enabling an enabled port latches nothing and restarts nothing.
  EXPECT_EQ(r.write(port_reg(0, kPortCtrl), 1), kOkay);
  EXPECT_EQ(r.top().port_restart, 0u);
  EXPECT_EQ(r.write(port_reg(0, kPortCtrl), 0), kOkay);
  EXPECT_EQ(r.top().cfg_enable & 1u, 0u);
  EXPECT_EQ(r.write(port_reg(0, kPortCtrl), 1), kOkay);
  EXPECT_EQ(r.cfg(r.top().cfg_words_per_line, 0), 80u);
}

TEST(MemctrlRegsRtl, BadGeometriesRefused) {
  Regs r;
  // Empty: no lines.
  r.write(port_reg(1, kWpl), 160);
  r.write(port_reg(1, kStride), 160);
  EXPECT_EQ(r.write(port_reg(1, kPortCtrl), 1), kSlvErr);
  EXPECT_EQ(r.top().cfg_enable & 2u, 0u);
  EXPECT_EQ(r.read(port_reg(1, kPortCtrl)), 0u);
  // Overlapping lines.
  r.write(port_reg(1, kLines), 480);
  r.write(port_reg(1, kStride), 100);
  EXPECT_EQ(r.write(port_reg(1, kPortCtrl), 1), kSlvErr);
  // The frame leaves the SSRAM: 524288 - 76800 + 1 is one word too far.
  r.write(port_reg(1, kStride), 160);
  r.write(port_reg(1, kBase), 524288 - 76800 + 1);
  EXPECT_EQ(r.write(port_reg(1, kPortCtrl), 1), kSlvErr);
  // The last frame that fits.
  r.write(port_reg(1, kBase), 524288 - 76800);
  EXPECT_EQ(r.write(port_reg(1, kPortCtrl), 1), kOkay);
  EXPECT_EQ(r.top().cfg_enable & 2u, 2u);
  // An enabled port's BASE may not move its frame out; a disabled port's may.
  EXPECT_EQ(r.write(port_reg(1, kBase), 524288 - 76800 + 1), kSlvErr);
  EXPECT_EQ(r.cfg(r.top().cfg_base, 1), 524288u - 76800u);
  EXPECT_EQ(r.write(port_reg(2, kBase), 524287), kOkay);
  // A huge stride on a multi-line frame is refused, not wrapped.
  r.write(port_reg(3, kWpl), 1);
  r.write(port_reg(3, kLines), 2);
  r.write(port_reg(3, kStride), 0x80000001u);
  EXPECT_EQ(r.write(port_reg(3, kPortCtrl), 1), kSlvErr);
}

TEST(MemctrlRegsRtl, LossFlagsStickyAndCleared) {
  Regs r;
  r.top().loss = 0x21;  // W0 overflow, R1 (port 5) underflow
  r.top().eval();
  EXPECT_TRUE(r.top().err_irq);
  r.cycle();
  EXPECT_EQ(r.read(kErrStatus), (1u << 0) | (1u << 13));
  EXPECT_EQ(r.write(kErrClear, 1u << 0), kOkay);
  EXPECT_EQ(r.read(kErrStatus), 1u << 13);
  EXPECT_EQ(r.write(kErrClear, 0xffff), kOkay);
  EXPECT_EQ(r.read(kErrStatus), 0u);
  std::uint32_t resp = 0;
  r.read(kErrClear, &resp);
  EXPECT_EQ(resp, kSlvErr);  // write-only
  EXPECT_EQ(r.write(kErrStatus, 0), kSlvErr);  // read-only
}

TEST(MemctrlRegsRtl, CountersWordsHighWater) {
  Regs r;
  const std::uint32_t c0 = r.read(kCycles);
  for (int i = 0; i < 5; ++i) {
    r.top().st_acc = 1;
    r.top().st_acc_port = 3;
    r.top().st_busy = 1;
    r.cycle();
  }
  EXPECT_EQ(r.read(kCycles) - c0, 6u);  // the first read's cycle and five more
  EXPECT_EQ(r.read(port_reg(3, kWords)), 5u);
  EXPECT_EQ(r.read(port_reg(2, kWords)), 0u);
  EXPECT_EQ(r.read(kBusy), 5u);
  EXPECT_EQ(r.write(kCycles, 0), kSlvErr);
  r.top().fifo_level = 7u << (6 * 2);  // port 2 at level 7
  r.cycle();
  r.top().fifo_level = 3u << (6 * 2);
  r.cycle();
  EXPECT_EQ(r.read(port_reg(2, kHighWater)), 7u);
  r.top().st_frames[1] = 9u << 16;  // port 3 (bits 48..63): 9 frames
  EXPECT_EQ(r.read(port_reg(3, kFrames)), 9u);
  std::uint32_t resp = 0;
  r.read(0x20, &resp);
  EXPECT_EQ(resp, kSlvErr);  // unmapped
}

}  // namespace
