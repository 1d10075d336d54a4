// The processing unit's register block (models/pu/pu_regs.h) through its TLM target socket, on a
// real memory controller (fast engine on a plain SSRAM array), real async FIFOs and the PU
// driver with the model core; the only stand-in is the board's catch-up (run the controller and
// the PU up to the access time). Reset values, access rights, the START checks and their error
// bits, BUSY and the frame counters, THRESHOLD sampled at the start, continuous mode.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "memctrl/array_backend.h"
#include "memctrl/engine.h"
#include "pu/pu_regs.h"
#include "pu/pu_start_gate.h"
#include "regmap_gen.h"
#include "tlm_initiator.h"

namespace {

using namespace stereovp;
using mem::AsyncFifo;
using stereovp::testing::us;
namespace rm = regmap::pu;

constexpr int kArch = 1, kW = 16, kH = 8;
constexpr int kLeft = 4, kRight = 5, kDisp = 2;  // the board's PU ports

// One PU with its three ports on a controller, and a CPU on the PU block's socket.
struct Rig : bus::CatchUp {
  mem::Clock cc = mem::Clock::mhz(50.0), pc = mem::Clock::mhz(10.0, 3333);
  mem::SramArray sram;
  mem::ArrayBackend backend{sram};
  AsyncFifo left{{"pu_left", 32, 32, cc, pc}}, right{{"pu_right", 32, 32, cc, pc}}, out{{"pu_out", 32, 32, pc, cc}};
  mem::Controller engine;
  pu::PuFifoDriver drv;
  pu::PuRegs regs;
  stereovp::testing::TlmInitiator cpu;
  std::vector<std::string> warnings;
  uint64_t catch_ups = 0;

  static mem::CtrlConfig ctrl_config(const mem::Clock& cc) {
    mem::CtrlConfig c;
    c.clk = cc;
    for (auto& p : c.ports) p.enable = false;  // reset: the firmware enables the ports
    return c;
  }
  static pu::PuFifoDriver::Config pu_config(const mem::Clock& pc) {
    pu::PuFifoDriver::Config c;
    c.arch = kArch;
    c.clk = pc;
    return c;
  }
  static std::array<AsyncFifo*, mem::kPorts> fifos(Rig* r) {
    std::array<AsyncFifo*, mem::kPorts> f{};
    f[kDisp] = &r->out, f[kLeft] = &r->left, f[kRight] = &r->right;
    return f;
  }
  bus::Logger logger() {
    return bus::Logger{nullptr, [this](const std::string& m, const std::string& s) { warnings.push_back(m + ": " + s); }};
  }

  explicit Rig(const std::string& name)
      : engine(ctrl_config(cc), fifos(this), &backend), drv(pu_config(pc), &left, &right, &out),
        regs((name + "_regs").c_str(), drv, engine, {kLeft, kRight, kDisp}, pc, golden::arch_spec(kArch), *this,
             logger()),
        cpu((name + "_cpu").c_str()) {
    cpu.socket.bind(regs.block().socket);
    drv.set_controller_final([this] {
      return std::max({cc.edge(engine.cycle()), left.last_direct_ps(AsyncFifo::kWrite),
                       right.last_direct_ps(AsyncFifo::kWrite), out.last_direct_ps(AsyncFifo::kRead)});
    });
    // As the board wires it: the PU starts, and its read ports fetch, a frame once it is released.
    drv.set_start_gate(pu::start_gate(pc, [this](uint64_t n) { return regs.release_time(uint32_t(n)); }));
    for (int q : {kLeft, kRight}) {
      mem::PortHooks h;
      h.frame_ready = [this](uint32_t n) { return regs.release_time(n); };
      engine.set_hooks(q, h);
    }
  }
  // As the board's step limit does: the controller never decides past what the lazily clocked
  // PU has declared (its next unsimulated edge, a few controller cycles of margin).
  void catch_up(uint64_t t) override {
    ++catch_ups;
    const uint64_t target = cc.at_or_after(t);
    while (engine.cycle() < target) {
      drv.advance();
      const uint64_t h = drv.next_edge() ? drv.next_edge() - 1 : 0;
      const uint64_t k = cc.at_or_after(pc.edge(h + 1) + 1);
      const uint64_t limit = std::min(target, k > 4 ? k - 4 : 0);
      if (limit <= engine.cycle()) throw std::logic_error("test rig: the PU does not move on");
      engine.step(limit);
    }
    drv.advance();
  }
  // The three ports enabled with the PU's line geometry (what the firmware's memctrl writes do).
  void enable_ports(uint32_t wpl = (kW + 3) / 4, uint32_t lines = kH) {
    uint32_t base = 0;
    for (int q : {kLeft, kRight, kDisp}) {
      engine.enable_port(q, mem::AddrGenConfig{base, wpl, wpl, lines, true});
      base += 4096;
    }
  }
  uint32_t rd(uint32_t off, uint64_t t) { return cpu.read(off, t); }
  tlm::tlm_response_status wr(uint32_t off, uint32_t v, uint64_t t) { return cpu.wr(off, v, t); }
  void set_geometry(uint32_t w, uint32_t h, uint64_t t) {
    ASSERT_EQ(wr(rm::WIDTH, w, t), tlm::TLM_OK_RESPONSE);
    ASSERT_EQ(wr(rm::HEIGHT, h, t), tlm::TLM_OK_RESPONSE);
  }
};

// SystemC elaborates once per process: every test's rig exists before the first access.
constexpr int kRigs = 5;
using Rigs = std::vector<std::unique_ptr<Rig>>;
Rig& rig(int i) {
  return *stereovp::testing::elaborate_once<Rigs>([] {
            auto* v = new Rigs;
            for (int k = 0; k < kRigs; ++k) v->push_back(std::make_unique<Rig>("pu" + std::to_string(k)));
            return v;
          }).at(size_t(i));
}

TEST(PuRegs, ResetValuesAndAccessRights) {
  Rig& r = rig(0);
  for (uint32_t off : {rm::CTRL, rm::THRESHOLD, rm::WIDTH, rm::HEIGHT, rm::STATUS, rm::FRAME_COUNT, rm::LAST_CYCLES,
                       rm::LAST_STALLS})
    EXPECT_EQ(r.rd(off, us(1)), 0u) << "offset " << off;
  const auto& spec = golden::arch_spec(kArch);
  EXPECT_EQ(r.rd(rm::CAPS, us(1)), uint32_t(spec.window) | uint32_t(spec.range) << 8 | uint32_t(kArch) << 16);
  uint32_t v = 0;
  EXPECT_EQ(r.cpu.rd(rm::ERR_CLEAR, &v, us(1)), tlm::TLM_COMMAND_ERROR_RESPONSE);  // write-only
  for (uint32_t off : {rm::STATUS, rm::FRAME_COUNT, rm::LAST_CYCLES, rm::LAST_STALLS, rm::CAPS})
    EXPECT_EQ(r.wr(off, 1, us(1)), tlm::TLM_COMMAND_ERROR_RESPONSE) << "offset " << off;  // read-only
  EXPECT_EQ(r.cpu.rd(rm::CAPS + 4, &v, us(1)), tlm::TLM_ADDRESS_ERROR_RESPONSE);
  EXPECT_EQ(r.regs.block().stats().command_errors, 6u);
  // Read/write registers keep what was written (THRESHOLD takes 8 bits).
  ASSERT_EQ(r.wr(rm::THRESHOLD, 0x1FF, us(2)), tlm::TLM_OK_RESPONSE);
  EXPECT_EQ(r.rd(rm::THRESHOLD, us(2)), 0xFFu);
  EXPECT_EQ(r.regs.frames_released(), 0u);
  EXPECT_TRUE(r.regs.quiescent());
}

TEST(PuRegs, StartChecksSetTheirErrorBitsAndReleaseNothing) {
  Rig& r = rig(1);
  r.set_geometry(kW, kH, us(1));
  // No buffers: the three ports are disabled.
  ASSERT_EQ(r.wr(rm::CTRL, rm::CTRL_START_MASK, us(2)), tlm::TLM_OK_RESPONSE);
  EXPECT_EQ(r.rd(rm::STATUS, us(2)), rm::STATUS_ERR_NO_BUFFERS_MASK);
  EXPECT_EQ(r.regs.frames_released(), 0u);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("R0 has no buffer"), std::string::npos) << r.warnings[0];
  ASSERT_EQ(r.wr(rm::ERR_CLEAR, rm::STATUS_ERR_NO_BUFFERS_MASK, us(3)), tlm::TLM_OK_RESPONSE);
  EXPECT_EQ(r.rd(rm::STATUS, us(3)), 0u);
  // Buffers, but WIDTH is not the ports' line geometry (5 words per line, the ports have 4).
  r.enable_ports();
  r.set_geometry(20, kH, us(4));
  ASSERT_EQ(r.wr(rm::CTRL, rm::CTRL_START_MASK, us(5)), tlm::TLM_OK_RESPONSE);
  EXPECT_EQ(r.rd(rm::STATUS, us(5)), rm::STATUS_ERR_GEOMETRY_MASK);
  // Narrower than the window.
  r.enable_ports(1, kH);
  r.set_geometry(2, kH, us(6));
  ASSERT_EQ(r.wr(rm::CTRL, rm::CTRL_START_MASK, us(6)), tlm::TLM_OK_RESPONSE);
  EXPECT_EQ(r.rd(rm::STATUS, us(6)), rm::STATUS_ERR_GEOMETRY_MASK);
  EXPECT_EQ(r.regs.frames_released(), 0u);
  EXPECT_EQ(r.rd(rm::CTRL, us(6)), 0u);
  // ERR_CLEAR clears only the bits written.
  ASSERT_EQ(r.wr(rm::ERR_CLEAR, rm::STATUS_ERR_NO_BUFFERS_MASK, us(7)), tlm::TLM_OK_RESPONSE);
  EXPECT_EQ(r.rd(rm::STATUS, us(7)), rm::STATUS_ERR_GEOMETRY_MASK);
  EXPECT_TRUE(r.drv.frames().empty());
}

TEST(PuRegs, StartRunsOneFrameWithTheThresholdOfItsStart) {
  Rig& r = rig(2);
  r.enable_ports();
  r.set_geometry(kW, kH, us(1));
  ASSERT_EQ(r.wr(rm::THRESHOLD, 37, us(1)), tlm::TLM_OK_RESPONSE);
  ASSERT_EQ(r.wr(rm::CTRL, rm::CTRL_START_MASK, us(2)), tlm::TLM_OK_RESPONSE);
  ASSERT_EQ(r.wr(rm::THRESHOLD, 99, us(10)), tlm::TLM_OK_RESPONSE);  // after the start edge: the next frame's
  EXPECT_EQ(r.rd(rm::CTRL, us(2)), 0u);                           // START reads 0
  EXPECT_EQ(r.rd(rm::STATUS, us(3)), rm::STATUS_BUSY_MASK);
  EXPECT_EQ(r.regs.frames_released(), 1u);
  // START while the frame runs: refused, the frame goes on.
  ASSERT_EQ(r.wr(rm::CTRL, rm::CTRL_START_MASK, us(4)), tlm::TLM_OK_RESPONSE);
  EXPECT_EQ(r.rd(rm::STATUS, us(4)), rm::STATUS_BUSY_MASK | rm::STATUS_ERR_START_BUSY_MASK);
  EXPECT_EQ(r.regs.frames_released(), 1u);
  const uint64_t before = r.catch_ups;
  EXPECT_EQ(r.rd(rm::FRAME_COUNT, us(400)), 1u);
  EXPECT_GT(r.catch_ups, before);  // a volatile read brings the hardware up to its time
  ASSERT_EQ(r.drv.frames().size(), 1u);
  const pu::PuFrameRecord& f = r.drv.frames()[0];
  EXPECT_EQ(f.threshold, 37);
  EXPECT_EQ(f.width, kW);
  EXPECT_EQ(f.height, kH);
  // The frame's start is the release seen through the 3-cycle synchronizer.
  EXPECT_GE(r.pc.edge(f.start_edge), us(2) + 3 * (r.pc.edge(1) - r.pc.edge(0)));
  EXPECT_EQ(r.rd(rm::LAST_CYCLES, us(400)), uint32_t(f.done_edge - f.start_edge + 1));
  EXPECT_EQ(r.rd(rm::LAST_CYCLES, us(400)), uint32_t(pu::pu_frame_cycles(kArch, kW, kH) + f.stall_cycles));
  EXPECT_EQ(r.rd(rm::LAST_STALLS, us(400)), uint32_t(f.stall_cycles));
  // Counters answer for their instant: just before the done edge, no frame was done yet.
  const uint64_t done = r.pc.edge(f.done_edge);
  EXPECT_EQ(r.rd(rm::FRAME_COUNT, done), 1u);
  EXPECT_EQ(r.rd(rm::STATUS, us(400)), rm::STATUS_ERR_START_BUSY_MASK);  // idle now
  EXPECT_TRUE(r.regs.quiescent());
  EXPECT_EQ(r.regs.next_done_possible(), mem::kNever);
}

TEST(PuRegs, CountersReadBeforeTheDoneEdgeSeeNoFrame) {
  Rig& r = rig(3);
  r.enable_ports();
  r.set_geometry(kW, kH, us(1));
  ASSERT_EQ(r.wr(rm::CTRL, rm::CTRL_START_MASK, us(2)), tlm::TLM_OK_RESPONSE);
  EXPECT_NE(r.regs.next_done_possible(), mem::kNever);  // the done line may fire
  // Walk forward in 1 us steps: FRAME_COUNT turns 1 exactly when BUSY falls.
  uint64_t t = us(3);
  while (r.rd(rm::FRAME_COUNT, t) == 0) {
    EXPECT_EQ(r.rd(rm::STATUS, t) & rm::STATUS_BUSY_MASK, rm::STATUS_BUSY_MASK) << t;
    EXPECT_EQ(r.rd(rm::LAST_CYCLES, t), 0u);
    t += us(1);
    ASSERT_LT(t, us(1000));
  }
  EXPECT_EQ(r.rd(rm::STATUS, t), 0u);
  ASSERT_EQ(r.drv.frames().size(), 1u);
  const uint64_t done = r.pc.edge(r.drv.frames()[0].done_edge);
  EXPECT_LE(done, t);
  EXPECT_GT(done, t - us(1));
}

TEST(PuRegs, ContinuousModeReleasesFramesBackToBackUntilCleared) {
  Rig& r = rig(4);
  r.enable_ports();
  r.set_geometry(kW, kH, us(1));
  ASSERT_EQ(r.wr(rm::CTRL, rm::CTRL_CONTINUOUS_MASK, us(2)), tlm::TLM_OK_RESPONSE);
  EXPECT_EQ(r.rd(rm::CTRL, us(2)), rm::CTRL_CONTINUOUS_MASK);
  EXPECT_EQ(r.rd(rm::STATUS, us(3)), rm::STATUS_BUSY_MASK);
  // START is refused while continuous mode releases the frames itself.
  ASSERT_EQ(r.wr(rm::CTRL, rm::CTRL_CONTINUOUS_MASK | rm::CTRL_START_MASK, us(3)), tlm::TLM_OK_RESPONSE);
  EXPECT_EQ(r.rd(rm::STATUS, us(3)), rm::STATUS_BUSY_MASK | rm::STATUS_ERR_START_BUSY_MASK);
  const uint32_t n = r.rd(rm::FRAME_COUNT, us(300));
  EXPECT_GE(n, 3u);
  const auto& fr = r.drv.frames();
  for (size_t k = 1; k < fr.size(); ++k) EXPECT_LE(fr[k].start_edge - fr[k - 1].done_edge, 8u) << k;  // back to back
  EXPECT_FALSE(r.regs.quiescent());
  ASSERT_EQ(r.wr(rm::CTRL, 0, us(300)), tlm::TLM_OK_RESPONSE);
  // Frames already released still finish (the one running, and the next one if its input was
  // being fetched already); none after them.
  const uint32_t last = r.rd(rm::FRAME_COUNT, us(600));
  EXPECT_GE(last, n);
  EXPECT_LE(last, n + 2);
  EXPECT_EQ(r.rd(rm::FRAME_COUNT, us(900)), last);
  EXPECT_EQ(r.regs.frames_released(), last);
  EXPECT_EQ(r.rd(rm::STATUS, us(900)) & rm::STATUS_BUSY_MASK, 0u);
  EXPECT_TRUE(r.regs.quiescent());
}

}  // namespace
