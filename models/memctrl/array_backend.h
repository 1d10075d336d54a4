#pragma once
// MemBackend on a plain SramArray (no SystemC): used by the contention study, the reference
// comparisons and anywhere the controller runs outside a SystemC kernel. Counts the SRAM cycles
// each burst costs by the SRAM's own timing rule, independently of the controller.
#include "memctrl/engine.h"
#include "sram/sram_array.h"

namespace stereovp::mem {

class ArrayBackend : public MemBackend {
 public:
  explicit ArrayBackend(SramArray& a) : a_(a) {}
  std::uint32_t read_word(int, std::uint32_t addr, std::uint64_t) override {
    ++reads;
    return a_.word(addr);
  }
  void write_word(int port, std::uint32_t addr, std::uint32_t data, std::uint32_t frame, std::uint64_t) override {
    ++writes;
    a_.write(addr, data);
    a_.set_tag(addr, SramTag{static_cast<std::uint8_t>(port), frame});
  }
  void burst_done(int, bool is_read, std::uint64_t, std::uint32_t words) override {
    sram_cycles += is_read ? SramArray::read_cycles(words) : SramArray::write_cycles(words);
  }
  std::uint64_t reads = 0, writes = 0, sram_cycles = 0;

 private:
  SramArray& a_;
};

}  // namespace stereovp::mem
