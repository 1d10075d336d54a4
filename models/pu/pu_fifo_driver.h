#pragma once
// The processing unit on its three async FIFOs (left and right input words from the memory
// controller's read ports, disparity words to its write port), without a SystemC event per cycle.
//
// The PU is the lazily evaluated side of each FIFO (attached SideSchedules). Whenever a FIFO
// needs the PU's accesses up to some time -- the controller asking for its flags -- the driver
// clocks the core (Verilated RTL or the model core: the same pins) forward cycle by cycle. Each
// cycle it computes the empty/full flags the core sees with the FIFO's own closed form (the
// controller side's accesses counted before t(c-3), its own accesses counted exactly), feeds the
// FWFT head word, and logs the core's rinc/winc; the FIFO then accepts exactly those accesses.
// It only simulates a PU edge c once every controller access that can influence it -- those
// before t(c-3) -- is final, or once the flags it sees there are already settled by the accesses
// made so far, so it never has to undo anything.
//
// Run-ahead: inside a frame the controller's accesses only ever add words to an input FIFO and
// free slots in the output FIFO, so "not empty" / "not full" found against the accesses made so
// far stays true whatever the controller does later. While every flag an edge needs is settled
// that way, the core is clocked ahead of the controller in batches (one switch between the core's
// and the controller's code per batch instead of per cycle). What it computes ahead is *published*
// only at the controller's pace -- its FIFO accesses, busy cycles and the frame's end become
// visible exactly when the cycle-by-cycle driver would have produced them -- so every FIFO, the
// controller and the board see the same sequence of events as without run-ahead. Each stretch of
// settled edges, up to the edge where a flag would need looking up again, is one call to the
// core (PuCore::run_settled): the model core runs it as counters, the Verilated core edge by edge.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "trace/probe.h"
#include "fifo/async_fifo.h"
#include "time/time.h"
#include "pu/pu_core.h"

namespace stereovp::pu {

struct PuFrameRecord {
  uint64_t index = 0;
  uint64_t start_edge = 0, done_edge = 0;  // PU clock edges: start sampled, done first seen
  uint64_t stall_cycles = 0;                // the core's counter at done
  int width = 0, height = 0, threshold = 0;  // what the core sampled at start
};

class PuFifoDriver {
 public:
  struct Config {
    int arch = 5;
    std::string core = "model";  // "rtl" | "model"
    timing::Clock clk = timing::Clock::mhz(10.0);
    int width = 640, height = 480, threshold = 10;
    bool run_ahead = true;  // off: every edge at the controller's pace (the reference behaviour)
  };
  // The three FIFOs must have the PU clock on the PU's side; the driver attaches itself.
  PuFifoDriver(const Config& cfg, mem::AsyncFifo* left, mem::AsyncFifo* right, mem::AsyncFifo* out);
  ~PuFifoDriver();

  // Time up to which every controller access to the three FIFOs is known (all accesses at
  // times < final_ps() have been made). The default, the three FIFOs' last controller accesses,
  // is only a lower bound: a board sets the controller's decision time, or the PU may be asked
  // for accesses it cannot compute yet (the FIFO then throws rather than guess).
  void set_controller_final(std::function<timing::ps_t()> f) { controller_final_ = std::move(f); }
  // Asked at each PU edge while the core is idle: may frame number n start at this edge?
  // (The platform answers from its frame-buffer bookkeeping.) Default: always.
  void set_start_gate(std::function<bool(uint64_t edge, uint64_t frame)> g) { start_gate_ = std::move(g); }
  // Threshold for the frames started from now on (firmware changes it between frames).
  void set_threshold(int t) { cfg_.threshold = t; }
  // Parameters the core samples at the edge a frame starts (firmware registers); default: the
  // configuration's width/height and the threshold of set_threshold().
  struct FrameParams {
    int width, height, threshold;
  };
  void set_frame_params(std::function<FrameParams(uint64_t edge, uint64_t frame)> f) { frame_params_ = std::move(f); }
  // True while a frame is started and not done (or its start is being sampled).
  bool running() const { return running_ || start_high_; }
  uint64_t frames_started() const { return started_ + (start_high_ ? 1 : 0); }
  // Called once per finished frame, in the PU's time order.
  void on_frame_done(std::function<void(const PuFrameRecord&)> f) { frame_done_ = std::move(f); }
  // Trace (docs/observability.md): frames and stall cycles are reported; null = off.
  void set_probe(trace::PuProbe* p) { probe_ = p; }
  // Stop starting frames after this many (0 = no limit).
  void set_frame_limit(uint64_t n) { frame_limit_ = n; }
  // Fault injection (models/faults): the output FIFO drained late -- the core sees it full at
  // PU edges first .. end-1, whatever it holds.
  void hold_output_full(uint64_t first_edge, uint64_t end_edge) { hold_first_ = first_edge, hold_end_ = end_edge; }

  // Dumps the Verilated core's internal signals at the edges in [from, to], from the next edge on
  // (PuCore::open_waveform, --vcd-rtl). Until the window has passed every edge is clocked, the
  // idle ones too; what the FIFOs and the board see is the same.
  void open_waveform(const std::string& path, timing::ps_t from, timing::ps_t to) {
    core_->open_waveform({path, cfg_.clk, sim_edge_, from, to});
  }

  // Simulates as far as the controller's progress allows; returns the next unsimulated edge.
  uint64_t advance();

  uint64_t next_edge() const { return next_edge_; }
  uint64_t frames_done() const { return frames_.size(); }
  const std::vector<PuFrameRecord>& frames() const { return frames_; }
  uint64_t busy_cycles() const { return busy_cycles_; }
  uint64_t edges_run_ahead() const { return edges_ahead_; }  // core edges simulated ahead of the pace
  uint64_t stall_cycles() const { return stall_total_; }
  const Config& config() const { return cfg_; }
  PuCore& core() { return *core_; }

 private:
  class Side;
  void cycle();
  uint64_t safe_edge_limit();  // first edge that may not be simulated yet
  bool empty_at(mem::AsyncFifo* f, uint64_t reads, uint64_t c, uint64_t& seen) const;
  bool full_at(mem::AsyncFifo* f, uint64_t writes, uint64_t c, uint64_t& seen) const;
  // Run-ahead (see the header comment): simulate edges sim_edge_.. while their flags are settled.
  void run_ahead();
  // The core's settled run from edge c (at most max_edges): its accesses logged.
  void run_settled(uint64_t c, uint64_t max_edges);
  void end_frame_ahead(uint64_t done_edge, uint64_t stall_count);
  // One core edge c with in_'s flags set: feeds the head words, clocks, logs the FIFO accesses;
  // frame_ended when (in_frame) this edge wrote the frame's last word.
  struct EdgeResult {
    PuOutputs out;
    bool frame_ended = false;
    uint64_t stall_count = 0;
  };
  EdgeResult step_core(uint64_t c, bool in_frame);
  bool settled_not_empty(mem::AsyncFifo* f, uint64_t reads, uint64_t c, uint64_t& seen) const;
  bool settled_not_full(mem::AsyncFifo* f, uint64_t writes, uint64_t c, uint64_t& seen) const;
  void publish_to(uint64_t to);  // makes simulated edges < to visible (to <= sim_edge_)
  void finish_frame(const PuFrameRecord& r);

  Config cfg_;
  timing::EdgeCalc edge_;  // cfg_.clk (fixed)
  mem::AsyncFifo *left_, *right_, *out_;
  std::unique_ptr<PuCore> core_;
  std::unique_ptr<Side> left_side_, right_side_, out_side_;
  std::function<timing::ps_t()> controller_final_;
  std::function<bool(uint64_t, uint64_t)> start_gate_;
  std::function<void(const PuFrameRecord&)> frame_done_;
  std::function<FrameParams(uint64_t, uint64_t)> frame_params_;
  uint64_t frame_limit_ = 0;
  uint64_t hold_first_ = 0, hold_end_ = 0;  // hold_output_full (empty: none)
  bool held(uint64_t c) const { return c >= hold_first_ && c < hold_end_; }
  uint64_t next_edge_ = 0;  // published: edges < next_edge_ are visible to the FIFOs and the board
  // Simulated ahead: edges [next_edge_, sim_edge_) are computed, not yet published (all busy:
  // they lie inside a frame) and, if the frame ended among them, its record. sim_running_ is the
  // frame state at sim_edge_, running_ the published one.
  uint64_t sim_edge_ = 0;
  uint64_t publish_edge_ = 0;  // accesses at edges < publish_edge_ are visible (next_edge_, or + 1 inside an edge)
  bool sim_running_ = false;
  bool done_ahead_ = false;
  uint64_t edges_ahead_ = 0;
  PuFrameRecord done_record_;
  uint64_t l_reads_ = 0, r_reads_ = 0, o_writes_ = 0;
  // The controller side's counts as last looked up (empty_at/full_at): a lower bound of the current.
  uint64_t l_writes_seen_ = 0, r_writes_seen_ = 0, o_reads_seen_ = 0;
  bool have_memo_ = false;  // safe_edge_limit(): the last controller time and its limit
  timing::ps_t final_memo_ = 0;
  uint64_t limit_memo_ = 0;
  PuInputs in_;
  SettledRun settled_;  // run_settled()'s, kept to avoid allocations
  std::vector<uint32_t> l_heads_, r_heads_;
  bool running_ = false, start_high_ = false, in_advance_ = false;
  uint64_t started_ = 0, busy_cycles_ = 0, stall_total_ = 0;
  PuFrameRecord current_;
  std::vector<PuFrameRecord> frames_;
  trace::PuProbe* probe_ = nullptr;
  uint32_t probe_stalls_ = 0;  // the core's stall counter after the last traced edge
  void report_stall(uint64_t c);
};

}  // namespace stereovp::pu
