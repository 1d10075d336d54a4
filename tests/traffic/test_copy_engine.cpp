// The spare ports' copy engine (models/traffic/copy_engine.h) through its register block's TLM
// target socket, on the real memory controller: R3 reads an SSRAM region into its FIFO, the
// engine copies the words into W3's FIFO, W3 writes them to another region. The stand-ins are
// the board's catch-up (run the controller up to the access) and the firmware's horizon (the
// access time, as the runner publishes it). Reset values, access rights, refused enables, the
// copy itself, its start delay, and the losses when the ports are not served.
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "memctrl/array_backend.h"
#include "memctrl/engine.h"
#include "regmap_gen.h"
#include "tlm_initiator.h"
#include "traffic/copy_engine.h"

namespace {

using namespace stereovp;
using mem::AsyncFifo;
using stereovp::testing::us;
namespace rm = regmap::spare;

constexpr int kW3 = 3, kR3 = 7;
constexpr uint32_t kSrc = 0, kDst = 1000, kWords = 64;

struct Rig : bus::CatchUp {
  mem::Clock cc = mem::Clock::mhz(50.0);
  mem::SramArray sram{true};
  mem::ArrayBackend backend{sram};
  AsyncFifo w3{{"spare_w", 32, 32, cc, cc}}, r3{{"spare_r", 32, 32, cc, cc}};
  mem::Controller engine;
  mem::ps_t horizon = 0;  // the firmware's: where it is (its next access cannot be earlier)
  mem::CopyEngine copy;
  stereovp::testing::TlmInitiator cpu;

  static mem::CtrlConfig ctrl_config(const mem::Clock& cc, bool serve) {
    mem::CtrlConfig c;
    c.clk = cc;
    for (auto& p : c.ports) p.enable = false;
    c.ports[kR3] = mem::AddrGenConfig{kSrc, kWords, kWords, 1, serve};
    c.ports[kW3] = mem::AddrGenConfig{kDst, kWords, kWords, 1, serve};
    return c;
  }
  static std::array<AsyncFifo*, mem::kPorts> fifos(Rig* r) {
    std::array<AsyncFifo*, mem::kPorts> f{};
    f[kW3] = &r->w3, f[kR3] = &r->r3;
    return f;
  }
  // serve: the controller serves both spare ports (else their FIFOs only fill or stay empty).
  Rig(const std::string& name, bool serve)
      : engine(ctrl_config(cc, serve), fifos(this), &backend),
        copy((name + "_regs").c_str(), w3, r3, cc, *this, [this] { return horizon; }),
        cpu((name + "_cpu").c_str()) {
    cpu.socket.bind(copy.block().socket);
    for (uint32_t i = 0; i < kWords; ++i) sram.write(kSrc + i, 0xC0DE0000u + i);
  }
  void catch_up(uint64_t t) override {
    horizon = std::max(horizon, t);
    engine.run(cc.at_or_after(t));
  }
  uint32_t rd(uint32_t off, uint64_t t) {
    horizon = std::max(horizon, t);
    return cpu.read(off, t);
  }
  tlm::tlm_response_status wr(uint32_t off, uint32_t v, uint64_t t) {
    horizon = std::max(horizon, t);
    return cpu.wr(off, v, t);
  }
};

using Rigs = std::vector<std::unique_ptr<Rig>>;
Rig& rig(int i) {
  return *stereovp::testing::elaborate_once<Rigs>([] {
            auto* v = new Rigs;
            v->push_back(std::make_unique<Rig>("served", true));
            v->push_back(std::make_unique<Rig>("unserved", false));
            return v;
          }).at(size_t(i));
}

TEST(CopyEngine, CopiesR3ToW3AtItsPeriodFromItsStartDelayOn) {
  Rig& r = rig(0);
  EXPECT_EQ(r.rd(rm::CTRL, 0), 0u);
  EXPECT_EQ(r.rd(rm::PERIOD, 0), 16u);
  for (uint32_t off : {rm::WORDS, rm::UNDERRUNS, rm::OVERRUNS}) {
    EXPECT_EQ(r.rd(off, 0), 0u);
    EXPECT_EQ(r.wr(off, 1, 0), tlm::TLM_COMMAND_ERROR_RESPONSE);  // read-only
  }
  // A period below 2 cycles cannot run: the enable is refused.
  ASSERT_EQ(r.wr(rm::PERIOD, 1, us(1)), tlm::TLM_OK_RESPONSE);
  EXPECT_EQ(r.wr(rm::CTRL, rm::CTRL_ENABLE_MASK, us(1)), tlm::TLM_GENERIC_ERROR_RESPONSE);
  EXPECT_EQ(r.rd(rm::CTRL, us(1)), 0u);
  EXPECT_TRUE(r.copy.segments().empty());
  // PERIOD 4 from 2 us on, off again at 10 us.
  ASSERT_EQ(r.wr(rm::PERIOD, 4, us(2)), tlm::TLM_OK_RESPONSE);
  ASSERT_EQ(r.wr(rm::CTRL, rm::CTRL_ENABLE_MASK, us(2)), tlm::TLM_OK_RESPONSE);
  ASSERT_EQ(r.copy.segments().size(), 1u);
  const uint64_t start = r.cc.at_or_after(us(2)) + mem::CopyEngine::kStartCycles;
  EXPECT_EQ(r.copy.segments()[0].start, start);
  // Nothing moves before the start delay has passed.
  EXPECT_EQ(r.rd(rm::WORDS, r.cc.edge(start + mem::CopyEngine::kLatencyCycles) - 1), 0u);
  ASSERT_EQ(r.wr(rm::CTRL, 0, us(10)), tlm::TLM_OK_RESPONSE);
  const uint64_t stop = r.cc.at_or_after(us(10)) + mem::CopyEngine::kStartCycles;
  EXPECT_EQ(r.copy.segments()[0].stop, stop);
  const uint32_t want = uint32_t((stop - start + 3) / 4);
  EXPECT_EQ(r.rd(rm::WORDS, us(30)), want);
  EXPECT_EQ(r.rd(rm::UNDERRUNS, us(30)), 0u);
  EXPECT_EQ(r.rd(rm::OVERRUNS, us(30)), 0u);
  EXPECT_EQ(r.rd(rm::WORDS, us(40)), want);  // stopped
  EXPECT_TRUE(r.copy.losses().empty());
  // The words arrived in W3's region in order (the source frame repeats: 64 words per frame).
  ASSERT_GT(want, kWords);
  for (uint32_t i = 0; i < kWords; ++i) EXPECT_EQ(r.sram.word(kDst + i), 0xC0DE0000u + i) << i;
  EXPECT_EQ(r.sram.tag(kDst).port, kW3);
}

TEST(CopyEngine, UnservedPortsUnderrunAndOverrun) {
  Rig& r = rig(1);
  ASSERT_EQ(r.wr(rm::PERIOD, 2, us(1)), tlm::TLM_OK_RESPONSE);
  ASSERT_EQ(r.wr(rm::CTRL, rm::CTRL_ENABLE_MASK, us(1)), tlm::TLM_OK_RESPONSE);
  const uint64_t start = r.cc.at_or_after(us(1)) + mem::CopyEngine::kStartCycles;
  const uint64_t t = us(5);
  const uint32_t due = uint32_t((r.cc.at_or_after(t) - start + 1) / 2);  // read edges start + 2k <= cycle at t
  const uint32_t underruns = r.rd(rm::UNDERRUNS, t);
  EXPECT_GE(underruns + 1, due);  // R3's FIFO never gets a word: every read underruns
  EXPECT_LE(underruns, due);
  EXPECT_EQ(r.rd(rm::WORDS, t), 32u);  // W3's FIFO takes 32 words, then it is full
  EXPECT_GT(r.rd(rm::OVERRUNS, t), 0u);
  EXPECT_EQ(r.copy.overruns() + 32u, r.copy.writes());
  ASSERT_EQ(r.copy.losses().size(), 2u);
  EXPECT_NE(r.copy.losses()[0].find("R3's FIFO was empty"), std::string::npos);
  EXPECT_NE(r.copy.losses()[1].find("W3's full FIFO"), std::string::npos);
}

}  // namespace
