// The firmware runner's timing contract (models/cpu/firmware_runner.h): loosely timed accesses
// through the router, synchronisation before writes and volatile reads, interrupts seen at their
// exact time even when several are scheduled ahead (an sc_event keeps only its earliest
// notification), timeouts in simulated time, and the horizon it publishes.
#include <gtest/gtest.h>

#include <systemc>

#include "bus/register.h"
#include "bus/router.h"
#include "cpu/firmware_runner.h"
#include "irq/irq_controller.h"
#include "regmap_gen.h"

extern "C" {
#include "hal.h"
}

namespace {

using namespace stereovp;
namespace rm = stereovp::regmap;

uint64_t now_ps() { return sc_core::sc_time_stamp().value(); }

struct Seen {
  uint64_t wake_ps[3] = {};
  uint32_t lines[3] = {};
  uint64_t timeout_wake_ps = 0;
  uint32_t timeout_lines = 99;
  uint64_t read_time_ps[2] = {};   // access times the block saw
  uint64_t write_time_ps = 0, write_sc_ps = 0;
  uint64_t horizon_while_waiting = 0;
  int bus_error = 0;
  int reads = 0;
  uint64_t race_event_ps = 0, race_wake_ps = 0;
  uint32_t race_lines = 0;
};
Seen seen;
irq::IrqController* g_irq = nullptr;
cpu::FirmwareRunner* g_cpu = nullptr;

// The firmware under test: plain C-style code against the HAL.
int program() {
  uint32_t v = 0;
  // Two reads of a configuration register: no sync, the second one 40 ns (router + block) later.
  hal_read32(rm::kPuBase + rm::pu::THRESHOLD, &v);
  hal_read32(rm::kPuBase + rm::pu::THRESHOLD, &v);
  // A write syncs first: the block sees it at SystemC time.
  hal_write32(rm::kPuBase + rm::pu::WIDTH, 640);
  hal_write32(rm::kIrqBase + rm::irq::ENABLE, rm::irq_lines::PU_DONE | rm::irq_lines::CAM_LEFT_FRAME_END);
  // Three events scheduled ahead, the later ones while an earlier notification is pending.
  g_irq->raise(0, 10'000'000);   // PU_DONE at 10 us
  g_irq->raise(2, 25'000'000);   // CAM_LEFT_FRAME_END at 25 us
  g_irq->raise(0, 40'000'000);   // PU_DONE at 40 us
  for (int i = 0; i < 3; ++i) {
    seen.lines[i] = hal_wait_irq(rm::irq_lines::PU_DONE | rm::irq_lines::CAM_LEFT_FRAME_END, 1000);
    seen.wake_ps[i] = now_ps();
    hal_write32(rm::kIrqBase + rm::irq::ACK, seen.lines[i]);
  }
  // Nothing more: the wait ends at its timeout, in simulated time.
  seen.timeout_lines = hal_wait_irq(rm::irq_lines::PU_DONE, 50);
  seen.timeout_wake_ps = now_ps();
  seen.bus_error = hal_read32(0x7F000u, &v) == HAL_BUS_ERROR;
  // An event that lands between the wait's status read and the end of its synchronisation.
  hal_write32(rm::kIrqBase + rm::irq::ACK, ~0u);  // synchronised: SystemC time is the write's
  seen.race_event_ps = now_ps() + 70'000;         // +40 ns sync, +20 ns status read, +10 ns
  g_irq->raise(0, seen.race_event_ps);
  seen.race_lines = hal_wait_irq(rm::irq_lines::PU_DONE, 1000);
  seen.race_wake_ps = now_ps();
  return 7;
}

struct Bench {
  bus::Router router{"router"};
  bus::RegisterBlock pu{"pu", rm::kType_pu};
  irq::IrqController irq{"irq"};
  cpu::FirmwareRunner runner;
  static cpu::FirmwareRunner::Config cfg() {
    cpu::FirmwareRunner::Config c;
    c.program = "test";
    c.quantum = sc_core::sc_time(1, sc_core::SC_US);
    c.irq_status_addr = rm::kIrqBase + rm::irq::STATUS;
    c.volatile_read = [](uint32_t addr) { return addr >= rm::kIrqBase && addr < rm::kIrqBase + rm::kBlockSize; };
    return c;
  }
  Bench() : runner("cpu", program, cfg(), irq) {
    g_irq = &irq;
    g_cpu = &runner;
    runner.socket.bind(router.target);
    router.map(irq.block().socket, rm::kIrqBase, rm::kBlockSize, "irq");
    router.map(pu.socket, rm::kPuBase, rm::kBlockSize, "pu");
    pu.reg("THRESHOLD").on_read([](bus::ps_t t) {
      if (seen.reads < 2) seen.read_time_ps[seen.reads++] = t;
      return 0u;
    });
    pu.reg("WIDTH").on_write([](uint32_t, uint32_t, bus::ps_t t) {
      seen.write_time_ps = t;
      seen.write_sc_ps = now_ps();
      return true;
    });
    irq.set_predictor(0, [] { return irq::kNever; });
    irq.set_predictor(2, [] { return irq::kNever; });
  }
};

TEST(FirmwareRunner, TimingContract) {
  Bench b;
  sc_core::sc_start(sc_core::sc_time(5, sc_core::SC_US));
  // While waiting for the first interrupt the firmware cannot act before 10 us.
  seen.horizon_while_waiting = b.runner.horizon();
  sc_core::sc_start(sc_core::sc_time(1, sc_core::SC_MS));
  ASSERT_TRUE(b.runner.finished());
  EXPECT_EQ(b.runner.exit_code(), 7);
  EXPECT_EQ(seen.read_time_ps[1] - seen.read_time_ps[0], 40'000u) << "config reads run ahead, loosely timed";
  EXPECT_EQ(seen.write_time_ps, seen.write_sc_ps + 20'000u) << "a write is synchronised (router latency only)";
  EXPECT_EQ(seen.horizon_while_waiting, 10'000'000u);
  // Each wake-up at its event time (plus the status read that follows the wake-up).
  const uint64_t expect[3] = {10'000'000, 25'000'000, 40'000'000};
  const uint32_t lines[3] = {rm::irq_lines::PU_DONE, rm::irq_lines::CAM_LEFT_FRAME_END, rm::irq_lines::PU_DONE};
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(seen.lines[i], lines[i]) << i;
    EXPECT_GE(seen.wake_ps[i], expect[i]) << i;
    EXPECT_LE(seen.wake_ps[i], expect[i] + 100'000u) << i << ": woke late";
  }
  EXPECT_EQ(seen.timeout_lines, 0u);
  EXPECT_GE(seen.timeout_wake_ps, seen.wake_ps[2] + 50'000'000u);
  EXPECT_LE(seen.timeout_wake_ps, seen.wake_ps[2] + 50'200'000u);
  EXPECT_EQ(seen.bus_error, 1);
  EXPECT_EQ(seen.race_lines, rm::irq_lines::PU_DONE);
  EXPECT_LE(seen.race_wake_ps, seen.race_event_ps + 100'000u) << "an event inside the status read's window was missed";
  EXPECT_EQ(b.runner.stats().bus_errors, 1u);
  EXPECT_EQ(b.runner.stats().irq_timeouts, 1u);
  EXPECT_EQ(b.runner.horizon(), cpu::kNever);
}

}  // namespace
