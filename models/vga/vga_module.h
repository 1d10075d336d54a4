#pragma once
// Thin SystemC wrapper of the VGA scan-out (docs/vga.md, "SystemC wrapper"). One SC_THREAD that
// wakes every `wake_lines` lines (default 15: 35 wake-ups per frame, one of them at line 480 so a
// frame is finished right after its last read) and at each wake-up
//   1. declares the read schedule `lookahead_lines` lines beyond the current time, and
//   2. if a FIFO is attached and `flush` is set, evaluates the FIFO's read side up to the current
//      time (AsyncFifo::advance_attached_to), which collects the outcomes and completes frames.
// No event per pixel or word; the logic lives in VgaScanout.
//
// Precondition of `flush`: whoever drives the FIFO's write side (the memory controller) has issued
// every write_edge() with a time before sc_time_stamp() by the time this thread runs, i.e. it is
// not lagging behind SystemC time (running ahead, as loosely-timed models do, is fine). A lagging
// writer would make the FIFO throw its causality error; set flush = false then and let the
// controller's own flag queries evaluate the reads.
#include <cstdint>

#include <systemc>

#include "fifo/async_fifo.h"
#include "vga/vga_scanout.h"

namespace stereovp::vga {

struct VgaModuleConfig {
  ScanoutConfig scanout;
  unsigned wake_lines = 15;        // 1..525
  unsigned lookahead_lines = 525;  // how far the schedule is declared ahead of now (>= wake_lines + 46)
  bool flush = true;
};

class VgaModule : public sc_core::sc_module {
 public:
  // The vertical blanking (45 lines) plus one line: the next read may lie that far ahead.
  static constexpr unsigned kMinLookaheadBeyondWake = VgaTiming::kVTotal - VgaTiming::kVActive + 1;
  SC_HAS_PROCESS(VgaModule);
  // Throws InputError on a bad configuration (that of the scanout included).
  VgaModule(sc_core::sc_module_name name, const VgaModuleConfig& cfg);
  // The wrapper's own checks (wake_lines, lookahead_lines), without constructing anything.
  static void validate(const VgaModuleConfig& cfg);

  // Attach the scanout as the read side of the VGA read-port FIFO (clock checked) and flush it.
  void attach(mem::AsyncFifo& fifo);

  VgaScanout& scanout() { return scanout_; }
  const VgaScanout& scanout() const { return scanout_; }
  const VgaModuleConfig& config() const { return cfg_; }
  // Notified (delta) at the first wake-up after one or more frames completed (their last read
  // edge passed and every outcome is known); frames_signalled() says how many so far.
  const sc_core::sc_event& frame_event() const { return frame_event_; }
  std::uint64_t wakes() const { return wakes_; }
  std::uint64_t frames_signalled() const { return signalled_; }

 private:
  void run();  // the SC_THREAD: run_body() keeping an InputError (golden/errors.h)
  void run_body();
  VgaModuleConfig cfg_;
  VgaScanout scanout_;
  mem::AsyncFifo* fifo_ = nullptr;
  sc_core::sc_event frame_event_;
  std::uint64_t wakes_ = 0;
  std::uint64_t signalled_ = 0;  // frames signalled through frame_event_
};

}  // namespace stereovp::vga
