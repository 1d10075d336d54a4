#include "sram/ssram_pins.h"

namespace stereovp::mem {

SsramPins::Access SsramPins::edge(const SsramPinsIn& in) {
  ++edges;
  // The cycle this edge closes: both sides on DQ is a bus fight.
  if (in.dq_driven && drives(in.oe_n)) ++contention;
  // The pipeline's output register takes the word read at the previous edge.
  out_valid_ = read_pending_;
  if (read_pending_) out_ = mem_.word(read_addr_);
  read_pending_ = false;

  const bool chip = !in.ce1_n && in.ce2 && !in.ce3_n;
  const bool write_pins = !in.gw_n || (!in.we_n && (in.be_n & 0xf) != 0xf);
  Access acc;
  bool access = false, write = false;
  if (!in.adsp_n && !in.ce1_n) {
    selected_ = chip;
    addr_ = in.a & kAddrMask;
    access = chip;
    if (!chip) acc.kind = Access::kDeselect;
  } else if (!in.adsc_n) {
    selected_ = chip;
    addr_ = in.a & kAddrMask;
    access = chip;
    write = write_pins;
    if (!chip) acc.kind = Access::kDeselect;
  } else if (selected_) {
    if (!in.adv_n) addr_ = (addr_ & ~3u) | ((addr_ + 1) & 3u);
    access = true;
    write = write_pins;
  }
  if (!access) return acc;
  acc.addr = addr_;
  if (write) {
    const std::uint8_t be = in.gw_n ? static_cast<std::uint8_t>(~in.be_n & 0xf) : 0xf;
    if (!in.dq_driven) ++undriven_writes;
    mem_.write(addr_, in.dq, be);
    acc.kind = Access::kWrite;
    acc.data = mem_.word(addr_);
    acc.be = be;
    ++writes;
  } else {
    read_pending_ = true;
    read_addr_ = addr_;
    acc.kind = Access::kRead;
    acc.data = mem_.word(addr_);
    ++reads;
  }
  return acc;
}

}  // namespace stereovp::mem
