// The memory controller's register block (models/memctrl/memctrl_regs.h) through its TLM target
// socket, on the real fast engine over a plain SSRAM array with real async FIFOs fed by queued
// producers; the stand-in is the board's catch-up (run the controller and evaluate the FIFOs up
// to the access time) and the error interrupt line. Reset and power-up values, access rights,
// refused values, the port enable latching the geometry, BASE history, counters and the sticky
// loss flags with their interrupt.
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "fifo/schedule.h"
#include "memctrl/array_backend.h"
#include "memctrl/memctrl_regs.h"
#include "regmap_gen.h"
#include "tlm_initiator.h"

namespace {

using namespace stereovp;
using mem::AsyncFifo;
using stereovp::testing::us;
namespace rm = regmap::memctrl;

struct Rig : bus::CatchUp {
  mem::Clock cc = mem::Clock::mhz(50.0), camclk = mem::Clock::mhz(25.0, 777);
  mem::SramArray sram{true};
  mem::ArrayBackend backend{sram};
  // W0 and W1 are fed by producers; W1's port stays disabled, so its FIFO overflows.
  AsyncFifo f0{{"w0", 32, 32, camclk, cc}}, f1{{"w1", 32, 32, camclk, cc}};
  mem::QueuedSchedule p0, p1;
  mem::Controller engine;
  mem::MemCtrlRegs regs;
  stereovp::testing::TlmInitiator cpu;
  std::vector<uint64_t> irqs;
  std::vector<std::string> warnings;

  static mem::CtrlConfig ctrl_config(const mem::Clock& cc) {
    mem::CtrlConfig c;
    c.clk = cc;
    c.policy = mem::Policy::kRequest;
    for (auto& p : c.ports) p.enable = false;
    c.ports[6] = mem::AddrGenConfig{0, 160, 160, 480, true};  // R2 out of reset, as the board has it
    return c;
  }
  static std::array<AsyncFifo*, mem::kPorts> fifos(Rig* r) {
    std::array<AsyncFifo*, mem::kPorts> f{};
    f[0] = &r->f0, f[1] = &r->f1;
    return f;
  }
  explicit Rig(const std::string& name)
      : engine(ctrl_config(cc), fifos(this), &backend),
        regs((name + "_regs").c_str(), engine, fifos(this), *this, [this](uint64_t t) { irqs.push_back(t); },
             bus::Logger{nullptr, [this](const std::string& m, const std::string& s) { warnings.push_back(m + ": " + s); }}),
        cpu((name + "_cpu").c_str()) {
    cpu.socket.bind(regs.block().socket);
    f0.attach(AsyncFifo::kWrite, &p0);
    f1.attach(AsyncFifo::kWrite, &p1);
  }
  void catch_up(uint64_t t) override {
    engine.run(cc.at_or_after(t));
    f1.advance_attached_to(t);  // nobody reads W1's FIFO: evaluate its producer for the loss flags
  }
  // n words at camera edges first, first + 2, ...; then nothing more.
  static void produce(mem::QueuedSchedule& p, uint64_t first, int n) {
    for (int i = 0; i < n; ++i) p.push(first + 2 * uint64_t(i), 0x100u + uint32_t(i));
    p.close();
  }
  uint32_t rd(uint32_t off, uint64_t t) { return cpu.read(off, t); }
  tlm::tlm_response_status wr(uint32_t off, uint32_t v, uint64_t t) { return cpu.wr(off, v, t); }
};

using Rigs = std::vector<std::unique_ptr<Rig>>;
Rig& rig(int i) {
  return *stereovp::testing::elaborate_once<Rigs>([] {
            auto* v = new Rigs;
            for (int k = 0; k < 4; ++k) v->push_back(std::make_unique<Rig>("memctrl" + std::to_string(k)));
            return v;
          }).at(size_t(i));
}

TEST(MemCtrlRegs, ResetPowerUpValuesAndAccessRights) {
  Rig& r = rig(0);
  r.produce(r.p0, 0, 0);
  r.produce(r.p1, 0, 0);
  EXPECT_EQ(r.rd(rm::CTRL, 0), 1u);  // the engine's policy: request
  EXPECT_EQ(r.rd(rm::ERR_STATUS, 0), 0u);
  // R2 shows the geometry it comes out of reset with; the other ports their reset values.
  EXPECT_EQ(r.rd(rm::PORT_WORDS_PER_LINE(6), 0), 160u);
  EXPECT_EQ(r.rd(rm::PORT_STRIDE(6), 0), 160u);
  EXPECT_EQ(r.rd(rm::PORT_LINES(6), 0), 480u);
  EXPECT_EQ(r.rd(rm::PORT_CTRL(6), 0), rm::PORT_CTRL_ENABLE_MASK);
  for (uint32_t q : {0u, 1u, 5u, 7u}) {
    EXPECT_EQ(r.rd(rm::PORT_WORDS_PER_LINE(q), 0), 0u);
    EXPECT_EQ(r.rd(rm::PORT_CTRL(q), 0), 0u);
    EXPECT_EQ(r.rd(rm::PORT_WORDS(q), 0), 0u);
  }
  uint32_t v = 0;
  EXPECT_EQ(r.cpu.rd(rm::ERR_CLEAR, &v, 0), tlm::TLM_COMMAND_ERROR_RESPONSE);
  for (uint32_t off : {rm::ERR_STATUS, rm::CYCLES, rm::BUSY_CYCLES, rm::PORT_WORDS(0), rm::PORT_FRAMES(3),
                       rm::PORT_HIGH_WATER(7)})
    EXPECT_EQ(r.wr(off, 1, 0), tlm::TLM_COMMAND_ERROR_RESPONSE) << off;
  EXPECT_EQ(r.cpu.rd(rm::PORT_BASE(8), &v, 0), tlm::TLM_ADDRESS_ERROR_RESPONSE);  // past the last port
  EXPECT_EQ(r.regs.block().stats().command_errors, 7u);
  // CYCLES is the controller's cycle at the access: the read brings it up to then.
  EXPECT_EQ(r.rd(rm::CYCLES, us(3)), uint32_t(r.cc.at_or_after(us(3))));
  EXPECT_EQ(r.engine.cycle(), r.cc.at_or_after(us(3)));
}

TEST(MemCtrlRegs, PolicyAndPortGeometryRefuseWhatTheHardwareCannotDo) {
  Rig& r = rig(1);
  r.produce(r.p0, 0, 0);
  r.produce(r.p1, 0, 0);
  ASSERT_EQ(r.wr(rm::CTRL, 2, us(1)), tlm::TLM_OK_RESPONSE);
  EXPECT_EQ(r.engine.config().policy, mem::Policy::kFixedPriority);
  EXPECT_EQ(r.wr(rm::CTRL, 3, us(1)), tlm::TLM_GENERIC_ERROR_RESPONSE);  // no policy 3
  EXPECT_EQ(r.rd(rm::CTRL, us(1)), 2u);
  EXPECT_EQ(r.engine.config().policy, mem::Policy::kFixedPriority);
  // Enabling with an empty geometry is refused and leaves the port off.
  EXPECT_EQ(r.wr(rm::PORT_CTRL(0), 1, us(2)), tlm::TLM_GENERIC_ERROR_RESPONSE);
  EXPECT_EQ(r.rd(rm::PORT_CTRL(0), us(2)), 0u);
  EXPECT_FALSE(r.engine.config().ports[0].enable);
  // Stride below the line: refused too.
  ASSERT_EQ(r.wr(rm::PORT_BASE(0), 100, us(3)), tlm::TLM_OK_RESPONSE);
  ASSERT_EQ(r.wr(rm::PORT_WORDS_PER_LINE(0), 4, us(3)), tlm::TLM_OK_RESPONSE);
  ASSERT_EQ(r.wr(rm::PORT_STRIDE(0), 3, us(3)), tlm::TLM_OK_RESPONSE);
  ASSERT_EQ(r.wr(rm::PORT_LINES(0), 2, us(3)), tlm::TLM_OK_RESPONSE);
  EXPECT_EQ(r.wr(rm::PORT_CTRL(0), 1, us(3)), tlm::TLM_GENERIC_ERROR_RESPONSE);
  ASSERT_EQ(r.wr(rm::PORT_STRIDE(0), 8, us(4)), tlm::TLM_OK_RESPONSE);
  ASSERT_EQ(r.wr(rm::PORT_CTRL(0), 1, us(4)), tlm::TLM_OK_RESPONSE);
  const mem::AddrGenConfig& g = r.engine.config().ports[0];
  EXPECT_TRUE(g.enable);
  EXPECT_EQ(g.base, 100u);
  EXPECT_EQ(g.words_per_line, 4u);
  EXPECT_EQ(g.line_stride, 8u);
  EXPECT_EQ(g.lines_per_frame, 2u);
  // An enabled port's next frame must stay inside the SSRAM.
  EXPECT_EQ(r.wr(rm::PORT_BASE(0), mem::SramArray::kWords - 8, us(5)), tlm::TLM_GENERIC_ERROR_RESPONSE);
  EXPECT_EQ(r.rd(rm::PORT_BASE(0), us(5)), 100u);
  EXPECT_EQ(r.regs.block().stats().refused_writes, 4u);
  EXPECT_EQ(r.warnings.size(), 3u);  // the geometry and BASE refusals say why
  // Disabling stops serving the port.
  ASSERT_EQ(r.wr(rm::PORT_CTRL(0), 0, us(6)), tlm::TLM_OK_RESPONSE);
  EXPECT_FALSE(r.engine.config().ports[0].enable);
}

TEST(MemCtrlRegs, BaseKeepsItsHistoryForTheFramesOfThePort) {
  Rig& r = rig(2);
  // W0: 4 words x 2 lines per frame, three frames' words from camera edge 100 on.
  r.produce(r.p0, 100, 24);
  r.produce(r.p1, 0, 0);
  // Self-initiating: the request policy would leave a last part-burst in the FIFO.
  ASSERT_EQ(r.wr(rm::CTRL, 0, us(1)), tlm::TLM_OK_RESPONSE);
  ASSERT_EQ(r.wr(rm::PORT_BASE(0), 1000, us(1)), tlm::TLM_OK_RESPONSE);
  ASSERT_EQ(r.wr(rm::PORT_WORDS_PER_LINE(0), 4, us(1)), tlm::TLM_OK_RESPONSE);
  ASSERT_EQ(r.wr(rm::PORT_STRIDE(0), 4, us(1)), tlm::TLM_OK_RESPONSE);
  ASSERT_EQ(r.wr(rm::PORT_LINES(0), 2, us(1)), tlm::TLM_OK_RESPONSE);
  mem::PortHooks h = r.regs.base_hooks(0);
  h.frame_written = [&r](uint32_t f, uint64_t) {
    // Frame 0 done: point the next frames elsewhere (at the controller's time, as firmware does).
    if (f == 0) r.wr(rm::PORT_BASE(0), 2000, r.cc.edge(r.engine.cycle()));
  };
  r.engine.set_hooks(0, h);
  ASSERT_EQ(r.wr(rm::PORT_CTRL(0), 1, us(1)), tlm::TLM_OK_RESPONSE);
  EXPECT_EQ(r.rd(rm::PORT_WORDS(0), us(10)), 24u);
  EXPECT_EQ(r.rd(rm::PORT_FRAMES(0), us(10)), 3u);
  EXPECT_GT(r.rd(rm::PORT_HIGH_WATER(0), us(10)), 0u);
  EXPECT_GT(r.rd(rm::BUSY_CYCLES, us(10)), 0u);
  EXPECT_EQ(r.regs.base_at(0, us(1) - 1), 0u);
  EXPECT_EQ(r.regs.base_at(0, us(1)), 1000u);
  EXPECT_EQ(r.regs.base_now(0), 2000u);
  // Frame 0 at 1000, frames 1 and 2 at 2000 (first word of each line).
  EXPECT_EQ(r.sram.word(1000), 0x100u);
  EXPECT_EQ(r.sram.word(1004), 0x104u);
  EXPECT_EQ(r.sram.word(2000), 0x100u + 16u);
  EXPECT_EQ(r.sram.tag(2000).frame, 2u);
  EXPECT_EQ(r.sram.word(1008), 0u);  // nothing past frame 0's end
}

TEST(MemCtrlRegs, FifoLossesSetStickyFlagsAndRaiseTheErrorLineOnce) {
  Rig& r = rig(3);
  r.produce(r.p0, 0, 0);
  r.produce(r.p1, 50, 40);  // 40 words into W1's 32-word FIFO that nobody drains: 8 lost
  EXPECT_EQ(r.rd(rm::ERR_STATUS, us(1)), 0u);  // before the first word
  EXPECT_TRUE(r.irqs.empty());
  const uint32_t w1 = rm::ERR_STATUS_OVERFLOW_MASK & (1u << 1);
  EXPECT_EQ(r.rd(rm::ERR_STATUS, us(10)), w1);
  ASSERT_EQ(r.irqs.size(), 1u);
  EXPECT_EQ(r.f1.stats().overflow.count, 8u);
  EXPECT_GE(r.irqs[0], r.f1.stats().overflow.last_ps);
  r.regs.poll_losses();  // nothing new: no second interrupt
  EXPECT_EQ(r.rd(rm::ERR_STATUS, us(11)), w1);
  EXPECT_EQ(r.irqs.size(), 1u);
  ASSERT_EQ(r.wr(rm::ERR_CLEAR, rm::ERR_STATUS_UNDERFLOW_MASK, us(12)), tlm::TLM_OK_RESPONSE);
  EXPECT_EQ(r.rd(rm::ERR_STATUS, us(12)), w1);  // only the bits written are cleared
  ASSERT_EQ(r.wr(rm::ERR_CLEAR, w1, us(12)), tlm::TLM_OK_RESPONSE);
  EXPECT_EQ(r.rd(rm::ERR_STATUS, us(13)), 0u);
}

}  // namespace
