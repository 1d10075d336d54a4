#include "sram/ssram_pins.h"

namespace stereovp::mem {

SsramPins::Access::Kind SsramPins::decode(const SsramPinsIn& in) {
  const bool chip = !in.ce1_n && in.ce2 && !in.ce3_n;
  const bool write_pins = !in.gw_n || (!in.we_n && (in.be_n & 0xf) != 0xf);
  const bool adsp = !in.adsp_n && !in.ce1_n;  // ADSP# is ignored while CE1# is high
  if (adsp || !in.adsc_n) {
    selected_ = chip;
    addr_ = in.a & kAddrMask;
    if (!chip) return Access::kDeselect;
    return !adsp && write_pins ? Access::kWrite : Access::kRead;  // an ADSP cycle only reads
  }
  if (!selected_) return Access::kNone;
  if (!in.adv_n) addr_ = (addr_ & ~3u) | ((addr_ + 1) & 3u);  // linear burst order
  return write_pins ? Access::kWrite : Access::kRead;
}

SsramPins::Access SsramPins::edge(const SsramPinsIn& in) {
  ++edges;
  // The cycle this edge closes: both sides on DQ is a bus fight.
  if (in.dq_driven && drives(in.oe_n)) ++contention;
  // The pipeline's output register takes the word read at the previous edge.
  out_valid_ = read_pending_;
  if (read_pending_) out_ = mem_.word(read_addr_);
  read_pending_ = false;

  Access acc;
  acc.kind = decode(in);
  if (acc.kind != Access::kRead && acc.kind != Access::kWrite) return acc;
  acc.addr = addr_;
  if (acc.kind == Access::kWrite) {
    acc.be = in.gw_n ? static_cast<std::uint8_t>(~in.be_n & 0xf) : 0xf;
    if (!in.dq_driven) ++undriven_writes;
    mem_.write(addr_, in.dq, acc.be);
    ++writes;
  } else {
    read_pending_ = true;
    read_addr_ = addr_;
    ++reads;
  }
  acc.data = mem_.word(addr_);
  return acc;
}

}  // namespace stereovp::mem
