#pragma once
// The DE2-70's SSRAM (ISSI IS61LPS51236A, pipelined single-cycle-deselect synchronous burst SRAM,
// 512K x 32 used; the parity byte lanes DPA are not modelled) behind its pins, for Verilated RTL
// that drives them (tests/rtl/test_memctrl_rtl.cpp, the whole-board run). Plain C++, no SystemC.
//
// Call edge() at every rising edge of oSRAM_CLK with the pin values the FPGA drove in the cycle
// that edge closes; then ask drives()/dq() what the part puts on DQ in the cycle it opens (OE# is
// asynchronous, so pass the FPGA's OE# of that cycle). The part's rules, per cycle:
//   ADSP# low with CE1# low        start a read at A (ADSP ignores the write pins)
//   else ADSC# low                 CE1# high, CE2 low or CE3# high: deselect; else start at A,
//                                  a write when GW# low or WE# (BWE#) low with a BW# (BE#) low
//   else (both high), if selected  continue the burst: ADV# low advances the 2-bit burst counter
//                                  (linear order), ADV# high suspends at the same address
// Pipelined read: the address sampled at edge k, the word loaded into the output register at edge
// k+1 and driven from then until edge k+2 while OE# is low. A write takes DQ at the edge that
// samples its address (byte writes by BE#).
#include <cstdint>

#include "sram/sram_array.h"

namespace stereovp::mem {

// What the FPGA drives into the SSRAM (active-low pins as on the board: true = high).
struct SsramPinsIn {
  std::uint32_t a = 0;        // oSRAM_A[18:0]
  std::uint32_t dq = 0;       // SRAM_DQ as driven by the FPGA ...
  bool dq_driven = false;     // ... when its output enable is on
  std::uint8_t be_n = 0xf;    // oSRAM_BE_N[3:0]
  bool adsc_n = true, adsp_n = true, adv_n = true;
  bool oe_n = true, we_n = true, gw_n = true;
  bool ce1_n = true, ce2 = false, ce3_n = true;
};

class SsramPins {
 public:
  // What an edge did (for logs and checks).
  struct Access {
    enum Kind { kNone, kRead, kWrite, kDeselect } kind = kNone;
    std::uint32_t addr = 0;
    std::uint32_t data = 0;   // write: the merged word written; read: the word the pipeline will drive
    std::uint8_t be = 0;      // write: byte enables (bit i = byte i)
  };

  explicit SsramPins(SramArray& mem) : mem_(mem) {}

  Access edge(const SsramPinsIn& in);
  // The part drives DQ in the cycle after the last edge (a read's word in its output register, OE#
  // low); oe_n is the FPGA's OE# in that cycle.
  bool drives(bool oe_n) const { return out_valid_ && !oe_n; }
  std::uint32_t dq() const { return out_; }

  std::uint64_t edges = 0, reads = 0, writes = 0;
  // Protocol faults seen: a write sampled while the FPGA did not drive DQ, or both sides driving
  // DQ in one cycle (checked at the edge that closes it).
  std::uint64_t undriven_writes = 0, contention = 0;

 private:
  static constexpr std::uint32_t kAddrMask = SramArray::kWords - 1;
  // The cycle's command from the pins (opening or continuing a burst: selected_, addr_).
  Access::Kind decode(const SsramPinsIn& in);
  SramArray& mem_;
  bool selected_ = false;       // a burst is open (started by ADSP/ADSC with the chip selected)
  std::uint32_t addr_ = 0;      // the burst's current address
  bool read_pending_ = false;   // a read sampled at the last edge: its word loads at the next one
  std::uint32_t read_addr_ = 0;
  bool out_valid_ = false;
  std::uint32_t out_ = 0;
};

}  // namespace stereovp::mem
