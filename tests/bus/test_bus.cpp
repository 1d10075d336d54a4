// Register blocks, router and interrupt controller on a TLM initiator: every access the
// firmware can get wrong ends with the error response the register map documents.
#include <gtest/gtest.h>

#include <systemc>
#include <tlm>

#include "bus/register.h"
#include "bus/router.h"
#include "irq/irq_controller.h"
#include "regmap_gen.h"
#include "tlm_initiator.h"

namespace {

using namespace stereovp;
namespace rm = stereovp::regmap;

using Initiator = stereovp::testing::TlmInitiator;

// One elaboration for the whole file (SystemC elaborates once per process).
struct Bench {
  Initiator cpu{"cpu"};
  bus::Router router{"router"};
  bus::RegisterBlock pu{"pu", rm::kType_pu};
  bus::RegisterBlock board{"board", rm::kType_board};
  irq::IrqController irq{"irq"};
  uint32_t last_threshold_write = 0;
  Bench() {
    cpu.socket.bind(router.target);
    router.map(board.socket, rm::kBoardBase, rm::kBlockSize, "board");
    router.map(irq.block().socket, rm::kIrqBase, rm::kBlockSize, "irq");
    router.map(pu.socket, rm::kPuBase, rm::kBlockSize, "pu");
    pu.reg("THRESHOLD").on_write([this](uint32_t v, uint32_t, bus::ps_t) {
      last_threshold_write = v;
      return true;
    });
    pu.reg("CTRL").on_write([](uint32_t v, uint32_t, bus::ps_t) { return v != 0x3; });  // refuses 3
  }
};
// Ending elaboration binds the router's multi-socket.
Bench& bench() {
  return stereovp::testing::elaborate_once<Bench>([] { return new Bench; });
}

TEST(RegisterBlock, ResetValuesComeFromTheRegisterMap) {
  Bench& b = bench();
  uint32_t v = 0;
  ASSERT_EQ(b.cpu.rd(rm::kBoardBase + rm::board::ID, &v), tlm::TLM_OK_RESPONSE);
  EXPECT_EQ(v, 0x53565031u);
  ASSERT_EQ(b.cpu.rd(rm::kBoardBase + rm::board::VERSION, &v), tlm::TLM_OK_RESPONSE);
  EXPECT_EQ(v, rm::kVersion);
}

TEST(RegisterBlock, WritesAreMaskedToTheImplementedBits) {
  Bench& b = bench();
  ASSERT_EQ(b.cpu.wr(rm::kPuBase + rm::pu::THRESHOLD, 0x1234u), tlm::TLM_OK_RESPONSE);
  uint32_t v = 0;
  ASSERT_EQ(b.cpu.rd(rm::kPuBase + rm::pu::THRESHOLD, &v), tlm::TLM_OK_RESPONSE);
  EXPECT_EQ(v, 0x34u);
  EXPECT_EQ(b.last_threshold_write, 0x34u);
}

TEST(RegisterBlock, AccessRightsGiveCommandErrors) {
  Bench& b = bench();
  uint32_t v = 0;
  EXPECT_EQ(b.cpu.wr(rm::kBoardBase + rm::board::ID, 1), tlm::TLM_COMMAND_ERROR_RESPONSE);
  EXPECT_EQ(b.cpu.rd(rm::kPuBase + rm::pu::ERR_CLEAR, &v), tlm::TLM_COMMAND_ERROR_RESPONSE);
  ASSERT_EQ(b.cpu.rd(rm::kBoardBase + rm::board::ID, &v), tlm::TLM_OK_RESPONSE);
  EXPECT_EQ(v, 0x53565031u) << "a refused write must not change the register";
  EXPECT_GE(b.board.stats().command_errors, 1u);
}

TEST(RegisterBlock, UnmappedMisalignedBurstAndByteEnableErrors) {
  Bench& b = bench();
  uint32_t v = 0;
  EXPECT_EQ(b.cpu.rd(rm::kPuBase + 0xFFC, &v), tlm::TLM_ADDRESS_ERROR_RESPONSE);  // hole in the block
  EXPECT_EQ(b.cpu.rd(rm::kPuBase + rm::pu::THRESHOLD + 2, &v), tlm::TLM_ADDRESS_ERROR_RESPONSE);
  EXPECT_EQ(b.cpu.access(tlm::TLM_READ_COMMAND, rm::kPuBase, &v, 8), tlm::TLM_BURST_ERROR_RESPONSE);
  const unsigned char be[4] = {0xFF, 0, 0xFF, 0xFF};
  EXPECT_EQ(b.cpu.access(tlm::TLM_WRITE_COMMAND, rm::kPuBase + rm::pu::THRESHOLD, &v, 4, nullptr, be),
            tlm::TLM_BYTE_ENABLE_ERROR_RESPONSE);
  EXPECT_EQ(b.cpu.rd(0x7F000, &v), tlm::TLM_ADDRESS_ERROR_RESPONSE);  // no block there
  EXPECT_GE(b.router.unmapped(), 1u);
}

TEST(RegisterBlock, RefusedValueIsAGenericErrorAndRestoresTheRegister) {
  Bench& b = bench();
  ASSERT_EQ(b.cpu.wr(rm::kPuBase + rm::pu::CTRL, 0x2), tlm::TLM_OK_RESPONSE);
  EXPECT_EQ(b.cpu.wr(rm::kPuBase + rm::pu::CTRL, 0xFF), tlm::TLM_GENERIC_ERROR_RESPONSE);  // masked to 3
  uint32_t v = 0;
  ASSERT_EQ(b.cpu.rd(rm::kPuBase + rm::pu::CTRL, &v), tlm::TLM_OK_RESPONSE);
  EXPECT_EQ(v, 0x2u);
}

TEST(Router, AddsDecodeAndRegisterLatencyAndRestoresTheAddress) {
  Bench& b = bench();
  uint32_t v = 0;
  sc_core::sc_time d;
  ASSERT_EQ(b.cpu.access(tlm::TLM_READ_COMMAND, rm::kBoardBase + rm::board::ID, &v, 4, &d), tlm::TLM_OK_RESPONSE);
  EXPECT_EQ(d, sc_core::sc_time(40, sc_core::SC_NS));
  EXPECT_THROW(b.router.map(b.pu.socket, rm::kPuBase + 0x10, 0x10, "overlap"), std::logic_error);
}

TEST(Registers, BindingANameTheMapLacksIsAnElaborationError) {
  EXPECT_THROW(bench().pu.reg("NO_SUCH_REGISTER"), std::logic_error);
}

TEST(IrqController, LatchesAtTheEventTimeAndCountsOverrunsOfEnabledLines) {
  Bench& b = bench();
  irq::IrqController& irq = b.irq;
  ASSERT_EQ(b.cpu.wr(rm::kIrqBase + rm::irq::ENABLE, rm::irq_lines::PU_DONE), tlm::TLM_OK_RESPONSE);
  irq.raise(0, 5'000'000);  // PU_DONE at 5 us (ahead of SystemC time 0)
  irq.raise(1, 7'000'000);  // camera line, not enabled
  EXPECT_EQ(irq.pending_at(4'999'999), 0u);
  EXPECT_EQ(irq.pending_at(5'000'000), rm::irq_lines::PU_DONE);
  EXPECT_EQ(irq.status_at(7'000'000), rm::irq_lines::PU_DONE);
  EXPECT_EQ(irq.pending_at(7'000'000), rm::irq_lines::PU_DONE | rm::irq_lines::CAM_LEFT_FRAME_START);
  irq.raise(0, 8'000'000);  // again while pending: overrun (enabled line)
  irq.raise(1, 8'000'000);  // again on a disabled line: not an overrun
  irq.pending_at(8'000'000);
  EXPECT_EQ(irq.stats().overruns[0], 1u);
  EXPECT_EQ(irq.stats().overruns[1], 0u);
  // earliest_possible: a scheduled raise bounds it; a line without predictor is "any time".
  irq.raise(0, 20'000'000);
  irq.set_predictor(0, [] { return irq::kNever; });
  irq.set_predictor(2, [] { return irq::kNever; });
  EXPECT_EQ(irq.earliest_possible(rm::irq_lines::CAM_LEFT_FRAME_END), irq::kNever);
  EXPECT_EQ(irq.earliest_possible(rm::irq_lines::PU_DONE), 20'000'000u);
  EXPECT_EQ(irq.earliest_possible(rm::irq_lines::MEMCTRL_ERROR), 0u);
}

}  // namespace
