// The SystemC/TLM wrapper: MemCtrl bound to the SSRAM target runs the same bursts as the plain
// engine, with one wait() per engine step (never per word), the SSRAM's annotated delay equal to
// the engine's cycle count for every burst, shadow tags written, and the same SRAM contents —
// through DMI reads and through one-word read transactions; and the batch engine, writing its
// bursts through DMI and the tag back door, with the same bursts, timing, words and tags.
#include <gtest/gtest.h>

#include <memory>

#include <systemc>
#include <tlm_utils/simple_initiator_socket.h>

#include "fifo/async_fifo.h"
#include "memctrl/array_backend.h"
#include "memctrl/engine.h"
#include "memctrl/memctrl.h"
#include "sram/ssram.h"
#include "traffic/line_schedule.h"

using namespace stereovp::mem;
using namespace sc_core;

namespace {

constexpr std::uint64_t kCycles = 400000;  // 8 ms at 50 MHz

struct Traffic {
  std::array<std::unique_ptr<AsyncFifo>, kPorts> fifo;
  std::array<std::unique_ptr<PatternSchedule>, kPorts> sched;
  std::array<AsyncFifo*, kPorts> ptr{};
  CtrlConfig cfg;
  Traffic() {
    cfg.clk = Clock::mhz(50.0);
    const Clock cam = Clock::mhz(96.0, 1234), pu = Clock::mhz(10.0, 777), vga = Clock::mhz(25.175, 4321);
    LinePattern c = LinePattern::d5m_camera(1, 100);
    c.lines_per_frame = 40;
    c.frame_period = 100 * 2280;
    c.frames = 10;
    LinePattern p = LinePattern::pu(10, 200);
    LinePattern v = LinePattern::vga(10, 300);
    add(0, cam, c);
    add(1, cam, [&] { LinePattern x = c; x.start += 50000; return x; }());
    add(4, pu, p);
    add(6, vga, v);
    cfg.ports[1].base = 76800;
    cfg.ports[4].base = 0;
    cfg.ports[6].base = 153600;
  }
  void add(int port, const Clock& clk, const LinePattern& pat) {
    const bool rd = is_read_port(port);
    AsyncFifo::Config fc;
    fc.wclk = rd ? cfg.clk : clk;
    fc.rclk = rd ? clk : cfg.clk;
    fifo[port] = std::make_unique<AsyncFifo>(fc);
    sched[port] = std::make_unique<PatternSchedule>(pat, port);
    fifo[port]->attach(rd ? AsyncFifo::kRead : AsyncFifo::kWrite, sched[port].get());
    ptr[port] = fifo[port].get();
  }
};

CtrlConfig batch_config(CtrlConfig c) {
  c.engine = Engine::kBatch;
  return c;
}

struct Top : sc_module {
  Traffic t_dmi, t_tlm, t_batch;
  Ssram sram_dmi{"sram_dmi", 50.0, true}, sram_tlm{"sram_tlm", 50.0, true}, sram_batch{"sram_batch", 50.0, true};
  MemCtrl ctrl_dmi{"ctrl_dmi", t_dmi.cfg, t_dmi.ptr, true}, ctrl_tlm{"ctrl_tlm", t_tlm.cfg, t_tlm.ptr, false};
  MemCtrl ctrl_batch{"ctrl_batch", batch_config(t_batch.cfg), t_batch.ptr, true};
  explicit Top(sc_module_name n) : sc_module(n) {
    ctrl_dmi.socket.bind(sram_dmi.socket);
    ctrl_tlm.socket.bind(sram_tlm.socket);
    ctrl_batch.socket.bind(sram_batch.socket);
    ctrl_batch.set_tag_backdoor(&sram_batch.array());
    for (MemCtrl* c : {&ctrl_dmi, &ctrl_tlm, &ctrl_batch}) {
      c->set_end_cycle(kCycles);
      c->engine().record_bursts = true;
    }
  }
};

TEST(MemctrlTlm, SameBurstsAsThePlainEngineOneWaitPerStep) {
  Traffic plain;
  SramArray mem;
  ArrayBackend be(mem);
  Controller ref(plain.cfg, plain.ptr, &be);
  ref.record_bursts = true;
  ref.run(kCycles);

  Top top("top");
  sc_start();
  for (MemCtrl* c : {&top.ctrl_dmi, &top.ctrl_tlm, &top.ctrl_batch}) {
    SCOPED_TRACE(c->name());
    const Controller& e = c->engine();
    ASSERT_EQ(e.bursts.size(), ref.bursts.size());
    for (std::size_t i = 0; i < ref.bursts.size(); ++i) ASSERT_TRUE(e.bursts[i] == ref.bursts[i]) << "burst " << i;
    EXPECT_GT(ref.bursts.size(), 1000u);
    EXPECT_LE(c->waits(), e.decisions() + 1);  // time advances once per step
    EXPECT_EQ(c->bus_errors(), 0u);
    EXPECT_EQ(c->timing_mismatches(), 0u);
  }
  EXPECT_EQ(sc_time_stamp(), sc_time(static_cast<double>(top.t_dmi.cfg.clk.edge(ref.cycle())), SC_PS));
  // Without DMI every read word is a transaction; with DMI only the write segments are; the batch
  // engine's writes go through DMI after its first transaction.
  EXPECT_GT(top.ctrl_tlm.transactions(), top.ctrl_dmi.transactions());
  EXPECT_LE(top.ctrl_batch.transactions(), 4u);
  for (Ssram* s : {&top.sram_dmi, &top.sram_tlm, &top.sram_batch})
    for (std::uint32_t a = 0; a < SramArray::kWords; ++a) {
      if (s->array().word(a) != mem.word(a)) FAIL() << s->name() << " word " << a;
      const SramTag x = s->array().tag(a), y = top.sram_tlm.array().tag(a);
      if (x.port != y.port || x.frame != y.frame) FAIL() << s->name() << " tag " << a;
    }
  // Shadow tags: the left camera's words carry port 0, the right camera's port 1.
  EXPECT_EQ(top.sram_tlm.array().tag(0).port, 0);
  EXPECT_EQ(top.sram_tlm.array().tag(76800).port, 1);
  EXPECT_EQ(top.sram_tlm.array().tag(153600).port, SramTag::kNoPort);
  EXPECT_EQ(top.sram_tlm.stats().errors(), 0u);
  EXPECT_EQ(top.sram_tlm.stats().busy_cycles, ref.busy_cycles());
}

}  // namespace
