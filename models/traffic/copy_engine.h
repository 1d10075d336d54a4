#pragma once
// The spare ports' copy engine with its register block (register map type "spare"): it reads
// R3's FIFO and writes W3's, one word every PERIOD controller cycles, rigid (no flow control), so
// firmware can load the memory controller with extra traffic (the spare_port_traffic scenario).
//
// Both FIFO sides are closed-form schedules of segments, one per enable. Enabling or disabling
// takes effect kStartCycles after the CTRL write -- more than a burst decided before the
// firmware's horizon can run past it (FIFO depth + 2 cycles) -- so every edge up to the
// firmware's horizon plus that delay is certain and declared; beyond it the schedules answer
// "not yet known". A word is written kLatencyCycles after it was read; a read that finds R3's
// FIFO empty is an underrun (it writes an undefined word), a write into a full W3 an overrun.
//
// Registers: CTRL.ENABLE (refused while PERIOD < 2, or when the previous segment would still be
// running), PERIOD, WORDS (words written), UNDERRUNS, OVERRUNS.
#include <cstdint>
#include <deque>
#include <functional>
#include <string>
#include <vector>

#include "bus/block_context.h"
#include "bus/register.h"
#include "fifo/async_fifo.h"
#include "fifo/schedule.h"

namespace stereovp::mem {

class CopyEngine {
 public:
  static constexpr std::uint64_t kStartCycles = 64;
  static constexpr std::uint64_t kLatencyCycles = 8;

  // w3/r3: the spare ports' FIFOs (the engine attaches itself: W3's write side, R3's read side),
  // ctrl: their engine-side clock (the controller's). firmware_horizon: the earliest time the
  // firmware can access the bus next (kNever once it returned, 0 while unknown).
  CopyEngine(sc_core::sc_module_name name, AsyncFifo& w3, AsyncFifo& r3, const Clock& ctrl, bus::CatchUp& sync,
             std::function<ps_t()> firmware_horizon);
  CopyEngine(const CopyEngine&) = delete;
  CopyEngine& operator=(const CopyEngine&) = delete;

  bus::RegisterBlock& block() { return block_; }
  const bus::RegisterBlock& block() const { return block_; }

  struct Segment {
    std::uint64_t start, stop, period;  // read edges start + k * period < stop
  };
  const std::vector<Segment>& segments() const { return segs_; }
  std::uint64_t reads() const { return reads_; }
  std::uint64_t underruns() const { return underruns_; }
  std::uint64_t writes() const { return writes_; }
  std::uint64_t overruns() const { return overruns_; }
  // The words the engine lost, one line each (empty: none).
  std::vector<std::string> losses() const;

 private:
  struct Reader : SideSchedule {
    CopyEngine* e;
    std::uint64_t next_request(std::uint64_t x) override { return e->next(x, 0); }
    std::uint64_t horizon() const override { return e->horizon(); }
    void outcome(std::uint64_t, std::uint64_t, bool accepted, std::uint32_t w) override;
  };
  struct Writer : SideSchedule {
    CopyEngine* e;
    std::uint64_t next_request(std::uint64_t x) override { return e->next(x, kLatencyCycles); }
    std::uint64_t horizon() const override { return e->horizon(); }
    std::uint32_t data(std::uint64_t seq) override;
    void outcome(std::uint64_t, std::uint64_t, bool accepted, std::uint32_t) override;
  };

  bool write_ctrl(std::uint32_t v, std::uint32_t old, ps_t t);
  std::uint64_t certain_until() const;  // first edge a future enable/disable could affect
  std::uint64_t next(std::uint64_t e, std::uint64_t off) const;
  std::uint64_t horizon() const;
  bool enabled() const { return !segs_.empty() && segs_.back().stop == kNever; }
  std::uint64_t read_edge_of(std::uint64_t seq) const;

  bus::RegisterBlock block_;
  AsyncFifo& w3_;
  AsyncFifo& r3_;
  Clock clk_;
  bus::CatchUp& sync_;
  std::function<ps_t()> firmware_horizon_;
  std::vector<Segment> segs_;
  std::deque<std::uint32_t> words_;  // read words not yet written (index = seq - popped_)
  std::uint64_t popped_ = 0, reads_ = 0, underruns_ = 0, writes_ = 0, overruns_ = 0;
  Reader reader_;
  Writer writer_;
};

}  // namespace stereovp::mem
