// The firmware runner's watchdog (models/cpu/firmware_runner.h): host code that never makes a
// HAL call that moves its time on cannot be preempted, so the process reports it and exits with
// status 5 instead of hanging; firmware that computes for long stretches but keeps calling the
// HAL is left alone. Each case runs in a death-test child: SystemC elaborates once per process,
// and the parent never elaborates.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <memory>

#include <systemc>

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

volatile bool g_spin = true;  // never cleared: the loops below only end through the watchdog

int spin_without_hal() {
  hal_delay_us(5);
  while (g_spin) {
  }
  return 0;
}

int spin_on_time_and_log() {
  hal_delay_us(5);
  // HAL calls that do not move the firmware's time on: still a hang.
  while (g_spin && hal_time_us() < 1000) hal_log(0, "polling the time");
  return 0;
}

void busy_wall(double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
  }
}

int slow_but_calling() {
  // 1.2 s of host computation in total, never more than 0.1 s between two delays.
  for (int i = 0; i < 12; ++i) {
    busy_wall(0.1);
    hal_delay_us(1);
  }
  return 7;
}

int compute_then_wait_while_the_board_works() {
  // Firmware code just under the limit, then one long HAL call: the two never add up.
  hal_delay_us(5);
  busy_wall(0.42);
  hal_wait_irq(1u, 100);
  return 7;
}

int wait_while_the_board_works() {
  // One HAL call during which the rest of the simulation takes 1.2 s of wall time.
  hal_wait_irq(1u, 100);
  return 7;
}

// A model that burns wall time at 10 us of simulated time.
struct SlowModel : sc_core::sc_module {
  SC_HAS_PROCESS(SlowModel);
  explicit SlowModel(sc_core::sc_module_name n) : sc_module(n) { SC_THREAD(run); }
  void run() {
    wait(sc_core::sc_time(10, sc_core::SC_US));
    busy_wall(1.2);
  }
};

// Builds the runner in this (child) process, runs 1 ms of simulated time and returns whether the
// firmware returned `expect`.
bool run_firmware(cpu::FirmwareRunner::Entry entry, double watchdog_s, int expect, bool slow_model = false) {
  std::unique_ptr<SlowModel> slow;
  if (slow_model) slow = std::make_unique<SlowModel>("slow");
  bus::Router router("router");
  irq::IrqController irq("irq");
  cpu::FirmwareRunner::Config c;
  c.program = "watchdog_test";
  c.irq_status_addr = rm::kIrqBase + rm::irq::STATUS;
  c.watchdog_s = watchdog_s;
  cpu::FirmwareRunner runner("cpu", entry, c, irq);
  runner.socket.bind(router.target);
  router.map(irq.block().socket, rm::kIrqBase, rm::kBlockSize, "irq");
  sc_core::sc_start(sc_core::sc_time(1, sc_core::SC_MS));
  return runner.finished() && runner.exit_code() == expect;
}

TEST(FirmwareWatchdog, LoopWithoutHalCallsExitsWithStatus5) {
  EXPECT_EXIT(run_firmware(spin_without_hal, 0.5, 0), ::testing::ExitedWithCode(5),
              "firmware watchdog_test ran [0-9.]+ s of wall time in its own code without a HAL call");
}

TEST(FirmwareWatchdog, HalCallsThatDoNotMoveTimeDoNotCount) {
  EXPECT_EXIT(run_firmware(spin_on_time_and_log, 0.5, 0), ::testing::ExitedWithCode(5),
              "without a HAL call that moves its time on");
}

TEST(FirmwareWatchdog, LongComputationWithHalCallsIsNotStopped) {
  EXPECT_EXIT(std::_Exit(run_firmware(slow_but_calling, 0.5, 7) ? 0 : 1), ::testing::ExitedWithCode(0), "");
}

TEST(FirmwareWatchdog, LongHalCallIsNotStopped) {
  EXPECT_EXIT(std::_Exit(run_firmware(wait_while_the_board_works, 0.5, 7, true) ? 0 : 1),
              ::testing::ExitedWithCode(0), "");
}

TEST(FirmwareWatchdog, CodeBeforeALongHalCallDoesNotAddUp) {
  EXPECT_EXIT(std::_Exit(run_firmware(compute_then_wait_while_the_board_works, 0.5, 7, true) ? 0 : 1),
              ::testing::ExitedWithCode(0), "");
}

}  // namespace
