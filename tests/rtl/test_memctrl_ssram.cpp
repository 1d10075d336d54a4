// The pin-level SSRAM model (models/sram/ssram_pins.h) on its own: the pipelined read latency and
// OE#, byte writes and GW#, chip-enable deselect, ADSP-started reads, ADV bursts (linear, wrapping
// in the 2-bit counter), suspend cycles, and the bus-fight and undriven-write counters.
#include <gtest/gtest.h>

#include "sram/ssram_pins.h"

using namespace stereovp::mem;

namespace {

SsramPinsIn selected() {
  SsramPinsIn in;
  in.ce1_n = false;
  in.ce2 = true;
  in.ce3_n = false;
  return in;
}
SsramPinsIn adsc_read(std::uint32_t a) {
  SsramPinsIn in = selected();
  in.adsc_n = false;
  in.a = a;
  return in;
}
SsramPinsIn adsc_write(std::uint32_t a, std::uint32_t d, std::uint8_t be_n = 0) {
  SsramPinsIn in = adsc_read(a);
  in.we_n = false;
  in.be_n = be_n;
  in.dq = d;
  in.dq_driven = true;
  return in;
}
SsramPinsIn idle() {  // deselect: ADSC# low with CE1# high
  SsramPinsIn in;
  in.adsc_n = false;
  return in;
}

TEST(SsramPins, PipelinedReadDrivesTwoEdgesAfterItsAddress) {
  SramArray mem;
  mem.word(100) = 0x11111111;
  mem.word(101) = 0x22222222;
  SsramPins s(mem);
  EXPECT_EQ(s.edge(adsc_read(100)).kind, SsramPins::Access::kRead);  // address sampled at edge k
  EXPECT_FALSE(s.drives(false));                                      // cycle k..k+1: nothing yet
  s.edge(adsc_read(101));                                             // edge k+1: word of 100 loaded
  EXPECT_TRUE(s.drives(false));
  EXPECT_FALSE(s.drives(true));  // OE# high: outputs off
  EXPECT_EQ(s.dq(), 0x11111111u);
  s.edge(idle());
  EXPECT_EQ(s.dq(), 0x22222222u);
  s.edge(idle());
  EXPECT_FALSE(s.drives(false));  // deselected: high-Z after the pipeline
  EXPECT_EQ(s.reads, 2u);
}

TEST(SsramPins, ByteWritesAndGlobalWrite) {
  SramArray mem;
  mem.word(7) = 0xaabbccdd;
  SsramPins s(mem);
  const auto a = s.edge(adsc_write(7, 0x11223344, 0b1010));  // bytes 0 and 2 written
  EXPECT_EQ(a.kind, SsramPins::Access::kWrite);
  EXPECT_EQ(a.be, 0b0101);
  EXPECT_EQ(mem.word(7), 0xaa22cc44u);
  SsramPinsIn gw = adsc_read(8);
  gw.gw_n = false;  // GW# writes all bytes, whatever BWE#/BW#
  gw.dq = 0x55667788;
  gw.dq_driven = true;
  s.edge(gw);
  EXPECT_EQ(mem.word(8), 0x55667788u);
  SsramPinsIn none = adsc_write(9, 0xffffffff, 0xf);  // BWE# low, no byte enabled: a read
  EXPECT_EQ(s.edge(none).kind, SsramPins::Access::kRead);
  EXPECT_EQ(mem.word(9), 0u);
}

TEST(SsramPins, ChipEnablesDeselect) {
  SramArray mem;
  SsramPins s(mem);
  for (int which = 0; which < 3; ++which) {
    SsramPinsIn in = adsc_write(3, 0x12345678);
    if (which == 0) in.ce1_n = true;
    if (which == 1) in.ce2 = false;
    if (which == 2) in.ce3_n = true;
    EXPECT_EQ(s.edge(in).kind, SsramPins::Access::kDeselect);
  }
  EXPECT_EQ(mem.word(3), 0u);
  // With ADSC# and ADSP# high after a deselect nothing happens.
  SsramPinsIn cont = selected();
  cont.adv_n = false;
  EXPECT_EQ(s.edge(cont).kind, SsramPins::Access::kNone);
}

TEST(SsramPins, AdspReadsAdvBurstsAndSuspends) {
  SramArray mem;
  for (std::uint32_t a = 0; a < 8; ++a) mem.word(a) = 0x100 + a;
  SsramPins s(mem);
  SsramPinsIn adsp = selected();
  adsp.adsp_n = false;
  adsp.a = 6;
  adsp.we_n = false;  // ignored in an ADSP cycle
  adsp.be_n = 0;
  EXPECT_EQ(s.edge(adsp).kind, SsramPins::Access::kRead);
  SsramPinsIn adv = selected();
  adv.adv_n = false;
  EXPECT_EQ(s.edge(adv).addr, 7u);  // linear
  EXPECT_EQ(s.edge(adv).addr, 4u);  // wraps in the 2-bit counter
  SsramPinsIn hold = selected();    // ADV# high: suspend
  EXPECT_EQ(s.edge(hold).addr, 4u);
  SsramPinsIn wr = selected();      // a continue cycle with the write pins writes
  wr.adv_n = false;
  wr.we_n = false;
  wr.be_n = 0;
  wr.dq = 0xbeef;
  wr.dq_driven = true;
  EXPECT_EQ(s.edge(wr).kind, SsramPins::Access::kWrite);
  EXPECT_EQ(mem.word(5), 0xbeefu);
}

TEST(SsramPins, CountsBusFightsAndUndrivenWrites) {
  SramArray mem;
  SsramPins s(mem);
  s.edge(adsc_read(1));
  s.edge(idle());  // the word of 1 is driven in this cycle
  SsramPinsIn fight = adsc_write(2, 5);
  fight.oe_n = false;
  s.edge(fight);
  EXPECT_EQ(s.contention, 1u);
  SsramPinsIn undriven = adsc_write(3, 5);
  undriven.dq_driven = false;
  s.edge(undriven);
  EXPECT_EQ(s.undriven_writes, 1u);
}

}  // namespace
