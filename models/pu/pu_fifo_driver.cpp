#include "pu/pu_fifo_driver.h"

#include <algorithm>
#include <stdexcept>

#include "pu/pu_cores.h"
// The model core's declaration (a final class) lets the compiler devirtualize core_->step() to
// PuModelCore::step speculatively, the hot case; with only PuCore in sight it guesses
// PuCore::step, which is never the one called (about 0.2 % more instructions per frame).
#include "pu/pu_model_core.h"

namespace stereovp::pu {

using mem::AsyncFifo;
using timing::ps_t;

// The PU's side of one FIFO, as the FIFO sees it: the accesses the driver has logged, handed out
// in order; more are simulated on demand.
class PuFifoDriver::Side : public mem::SideSchedule {
 public:
  Side(PuFifoDriver& d, const char* name) : d_(d), name_(name) {}
  std::uint64_t next_request(std::uint64_t e) override {
    // Accesses simulated ahead (edges >= next_edge_) are not published yet.
    if (!visible()) d_.advance();
    if (!visible()) return d_.frame_limit_ && d_.started_ >= d_.frame_limit_ && !d_.running_ ? timing::kNever
                                                                                          : mem::kNotYetKnown;
    if (front().edge < e) throw std::logic_error(std::string("PU driver: ") + name_ + " access went backwards");
    return front().edge;
  }
  std::uint64_t horizon() const override { return d_.next_edge_ ? d_.next_edge_ - 1 : 0; }
  std::uint32_t data(std::uint64_t) override { return empty() ? 0 : front().word; }
  void outcome(std::uint64_t, std::uint64_t edge, bool accepted, std::uint32_t word) override {
    // The driver computed the same flag as the FIFO: a refusal or another word means the two
    // views of the FIFO diverged -- a modelling bug, never a silent loss.
    if (empty() || front().edge != edge || !accepted)
      throw std::logic_error(std::string("PU driver: ") + name_ + " access at edge " + std::to_string(edge) +
                             (accepted ? " was not logged" : " was refused by the FIFO"));
    if (front().is_read && word != front().word)
      throw std::logic_error(std::string("PU driver: ") + name_ + " read a different word than the FIFO delivered");
    if (++head_ == q_.size()) q_.clear(), head_ = 0;
  }
  bool hold() const override { return false; }
  void log(uint64_t edge, uint32_t word, bool is_read) {
    // A vector with a moving head: the consumed prefix is dropped once it is half the storage.
    if (head_ >= kCompactAt && 2 * head_ >= q_.size()) {
      q_.erase(q_.begin(), q_.begin() + std::ptrdiff_t(head_));
      head_ = 0;
    }
    q_.push_back({edge, word, is_read});
  }

 private:
  struct Access {
    uint64_t edge;
    uint32_t word;
    bool is_read;
  };
  static constexpr size_t kCompactAt = 1024;
  bool empty() const { return head_ == q_.size(); }
  bool visible() const { return !empty() && front().edge < d_.publish_edge_; }
  const Access& front() const { return q_[head_]; }
  PuFifoDriver& d_;
  const char* name_;
  std::vector<Access> q_;
  size_t head_ = 0;  // q_[head_] is the oldest access not yet taken by the FIFO
};

PuFifoDriver::PuFifoDriver(const Config& cfg, AsyncFifo* left, AsyncFifo* right, AsyncFifo* out)
    : cfg_(cfg), edge_(cfg.clk), left_(left), right_(right), out_(out), core_(make_pu_core(cfg.arch, cfg.core)) {
  if (!left || !right || !out) throw std::invalid_argument("PU driver needs three FIFOs");
  for (AsyncFifo* f : {left, right})
    if (f->clock(AsyncFifo::kRead).hz != cfg.clk.hz || f->clock(AsyncFifo::kRead).phase_ps != cfg.clk.phase_ps)
      throw std::invalid_argument("PU driver: input FIFO " + f->config().name + " does not read on the PU clock");
  if (out->clock(AsyncFifo::kWrite).hz != cfg.clk.hz || out->clock(AsyncFifo::kWrite).phase_ps != cfg.clk.phase_ps)
    throw std::invalid_argument("PU driver: output FIFO " + out->config().name + " does not write on the PU clock");
  left_side_ = std::make_unique<Side>(*this, "left input");
  right_side_ = std::make_unique<Side>(*this, "right input");
  out_side_ = std::make_unique<Side>(*this, "output");
  left->attach(AsyncFifo::kRead, left_side_.get());
  right->attach(AsyncFifo::kRead, right_side_.get());
  out->attach(AsyncFifo::kWrite, out_side_.get());
  controller_final_ = [this] {
    return std::max({left_->last_direct_ps(AsyncFifo::kWrite), right_->last_direct_ps(AsyncFifo::kWrite),
                     out_->last_direct_ps(AsyncFifo::kRead)});
  };
  start_gate_ = [](uint64_t, uint64_t) { return true; };
  in_.rst = true;  // edges 0 and 1 reset the core
}

PuFifoDriver::~PuFifoDriver() = default;

// Flags as the core sees them at edge c (the registered flags after edge c-1), in the FIFO's
// closed form (async_fifo.h): empty iff own reads == writes synchronized, i.e. before t(c-3);
// full iff own writes - reads before t(c-3) == depth. sync_ps = t(c-3), kNever for c < 3 (reset
// synchronizers: nothing seen yet). `seen` is the other side's count at an earlier edge: counts
// only grow with time and own accesses by at most one per edge, so while the flag is clear
// against `seen` it is clear now, and the FIFO's log is searched only when it may be set.
bool PuFifoDriver::empty_at(AsyncFifo* f, uint64_t reads, uint64_t c, uint64_t& seen) const {
  if (c == 0) return true;
  if (reads < seen) return false;
  if (c >= 3) seen = f->count_before(AsyncFifo::kWrite, edge_.edge(c - 3));
  return reads == seen;
}

bool PuFifoDriver::full_at(AsyncFifo* f, uint64_t writes, uint64_t c, uint64_t& seen) const {
  if (c == 0) return false;
  if (writes - seen < f->config().depth) return false;
  if (c >= 3) seen = f->count_before(AsyncFifo::kRead, edge_.edge(c - 3));
  return writes - seen == f->config().depth;
}

// Edge c needs every controller access before t(c-3): allowed while t(c-3) <= final.
[[gnu::always_inline]] inline uint64_t PuFifoDriver::safe_edge_limit() {  // (one caller, asked per controller step)
  const ps_t f = controller_final_();
  // Asked before every controller step, mostly with the same answer: keep the last limit.
  if (have_memo_ && f == final_memo_) return limit_memo_;
  have_memo_ = true;
  final_memo_ = f;
  // Largest c with edge(c - 3) <= f, plus one.
  const uint64_t k = cfg_.clk.at_or_after(f + 1);  // first edge strictly after f
  return limit_memo_ = k + 3;
}

// Inlined into cycle(): one call per PU cycle is measurable in the model-core run.
[[gnu::always_inline]] inline PuFifoDriver::EdgeResult PuFifoDriver::step_core(uint64_t c, bool in_frame) {
  in_.l_rdata = in_.l_empty ? 0 : left_->word(l_reads_);
  in_.r_rdata = in_.r_empty ? 0 : right_->word(r_reads_);
  EdgeResult r;
  r.out = core_->step(in_);  // the outputs before the edge; the core has clocked
  const PuOutputs& o = r.out;
  if (o.l_rinc) left_side_->log(c, in_.l_rdata, true), ++l_reads_;
  if (o.r_rinc) right_side_->log(c, in_.r_rdata, true), ++r_reads_;
  if (o.o_winc) out_side_->log(c, o.o_wdata, false), ++o_writes_;
  if (in_frame && o.o_winc) {
    // The frame counter only counts at an edge that writes the frame's last word (stereo_pu.v,
    // PuModelCore): no need to look at the outputs after any other edge.
    const PuOutputs after = core_->outputs();
    if (after.frame_count != o.frame_count) {
      r.frame_ended = true;
      r.stall_count = after.stall_count;
    }
  }
  return r;
}

void PuFifoDriver::cycle() {
  const uint64_t c = next_edge_;
  publish_edge_ = c + 1;  // what this edge logs is visible at once (its frame-end callback may look)
  if (c >= 2) in_.rst = false;
  if (!in_.rst && !running_ && !start_high_ && (frame_limit_ == 0 || started_ < frame_limit_) &&
      start_gate_(c, started_)) {
    const FrameParams fp = frame_params_ ? frame_params_(c, started_) : FrameParams{cfg_.width, cfg_.height, cfg_.threshold};
    in_.start = true;
    in_.width = uint16_t(fp.width);
    in_.height = uint16_t(fp.height);
    in_.threshold = uint8_t(fp.threshold);
    start_high_ = true;
    current_ = PuFrameRecord{started_, c, 0, 0, fp.width, fp.height, fp.threshold};
  } else if (!in_.rst && !running_ && core_->idle_edges_are_noops()) {
    // Between frames the core has nothing pending and no start: an edge changes none of its
    // registers or outputs (PuModelCore::clock, stereo_pu.v), so it is not evaluated at all --
    // unless an RTL trace is open, which shows every edge.
    sim_edge_ = ++next_edge_;
    return;
  }
  in_.l_empty = empty_at(left_, l_reads_, c, l_writes_seen_);
  in_.r_empty = empty_at(right_, r_reads_, c, r_writes_seen_);
  in_.o_full = full_at(out_, o_writes_, c, o_reads_seen_) || held(c);
  const EdgeResult r = step_core(c, running_);
  if (probe_) report_stall(c);
  if (r.out.busy) ++busy_cycles_;
  if (start_high_) {  // the core sampled start at this edge
    in_.start = false;
    start_high_ = false;
    running_ = sim_running_ = true;
    ++started_;
  } else if (r.frame_ended) {
    sim_running_ = false;
    current_.done_edge = c;
    current_.stall_cycles = r.stall_count;
    finish_frame(current_);
  }
  sim_edge_ = ++next_edge_;
}


void PuFifoDriver::finish_frame(const PuFrameRecord& r) {
  running_ = false;
  stall_total_ += r.stall_cycles;
  frames_.push_back(r);
  if (probe_)
    probe_->frame(r.index, edge_.edge(r.start_edge), edge_.edge(r.done_edge), r.done_edge - r.start_edge + 1, r.stall_cycles);
  if (frame_done_) frame_done_(r);
}

// Stalls happen only at edges evaluated one by one (a run-ahead edge is settled: never a stall).
void PuFifoDriver::report_stall(uint64_t c) {
  const uint32_t n = core_->outputs().stall_count;
  if (n > probe_stalls_) probe_->stall(edge_.edge(c), edge_.edge(c + 1));
  probe_stalls_ = n;
}

// Settled flags for run-ahead: against the controller's accesses made so far (a lower bound of
// those before t(c-3) once they are final), "not empty" / "not full" can only stay true.
bool PuFifoDriver::settled_not_empty(AsyncFifo* f, uint64_t reads, uint64_t c, uint64_t& seen) const {
  if (reads < seen) return true;
  seen = f->count_before(AsyncFifo::kWrite, edge_.edge(c - 3));
  return reads < seen;
}

bool PuFifoDriver::settled_not_full(AsyncFifo* f, uint64_t writes, uint64_t c, uint64_t& seen) const {
  if (writes - seen < f->config().depth) return true;
  seen = f->count_before(AsyncFifo::kRead, edge_.edge(c - 3));
  return writes - seen < f->config().depth;
}

void PuFifoDriver::run_ahead() {
  // Only inside a frame (a start, a reset or an idle edge asks the board: at the pace), and in
  // batches: the input FIFOs hold at most `depth` words, so a batch is bounded by about
  // 4 * depth edges anyway.
  constexpr uint64_t kMaxAhead = 4096;
  while (sim_running_ && sim_edge_ < next_edge_ + kMaxAhead) {
    const uint64_t c = sim_edge_;
    if (c < 3 || held(c)) return;  // a held output is looked at edge by edge, at the pace
    if (!settled_not_empty(left_, l_reads_, c, l_writes_seen_) || !settled_not_empty(right_, r_reads_, c, r_writes_seen_) ||
        !settled_not_full(out_, o_writes_, c, o_reads_seen_))
      return;
    uint64_t n = next_edge_ + kMaxAhead - c;
    if (c < hold_first_ && hold_end_ > hold_first_) n = std::min(n, hold_first_ - c);  // stop where the hold begins
    run_settled(c, n);
  }
}

// Edges c .. are settled as long as the PU's own reads stay below the writes seen and its writes
// leave room against the reads seen: the run stops at the edge where a count must be looked up
// again, as the edge-by-edge loop above would.
void PuFifoDriver::run_settled(uint64_t c, uint64_t max_edges) {
  SettledRun& s = settled_;
  // A word takes at least one edge: no more than max_edges of them can be read.
  const uint64_t reads = std::min({l_writes_seen_ - l_reads_, r_writes_seen_ - r_reads_, max_edges});
  l_heads_.resize(reads);
  r_heads_.resize(reads);
  for (uint64_t i = 0; i < reads; ++i) {
    l_heads_[i] = left_->word(l_reads_ + i);
    r_heads_[i] = right_->word(r_reads_ + i);
  }
  s.l_words = l_heads_.data();
  s.r_words = r_heads_.data();
  s.max_edges = max_edges;
  s.max_reads = reads;
  s.max_writes = out_->config().depth - (o_writes_ - o_reads_seen_);
  core_->run_settled(s);
  for (size_t i = 0; i < s.read_edges.size(); ++i) {
    left_side_->log(c + s.read_edges[i], l_heads_[i], true);
    right_side_->log(c + s.read_edges[i], r_heads_[i], true);
  }
  for (size_t i = 0; i < s.write_edges.size(); ++i) out_side_->log(c + s.write_edges[i], s.write_words[i], false);
  l_reads_ += s.read_edges.size();
  r_reads_ += s.read_edges.size();
  o_writes_ += s.write_edges.size();
  edges_ahead_ += s.edges;
  sim_edge_ += s.edges;
  if (s.frame_ended) end_frame_ahead(sim_edge_ - 1, core_->outputs().stall_count);
}

void PuFifoDriver::end_frame_ahead(uint64_t done_edge, uint64_t stall_count) {
  sim_running_ = false;
  done_ahead_ = true;
  done_record_ = current_;
  done_record_.done_edge = done_edge;
  done_record_.stall_cycles = stall_count;
}

void PuFifoDriver::publish_to(uint64_t to) {
  if (to <= next_edge_) return;
  // As cycle() would have made them, edge by edge: an edge's accesses and busy cycle become
  // visible, then (at the frame's last edge, with next_edge_ still on it) the frame's end. Every
  // edge run ahead is busy, so only the frame's end needs an edge of its own.
  if (done_ahead_ && done_record_.done_edge < to) {
    const uint64_t e = done_record_.done_edge;
    busy_cycles_ += e + 1 - next_edge_;
    next_edge_ = e;
    publish_edge_ = e + 1;
    done_ahead_ = false;
    finish_frame(done_record_);
    next_edge_ = e + 1;
  }
  busy_cycles_ += to - next_edge_;
  publish_edge_ = to;
  next_edge_ = to;
}

uint64_t PuFifoDriver::advance() {
  if (in_advance_) return next_edge_;  // a FIFO asked from inside this driver's own cycle
  in_advance_ = true;
  const uint64_t limit = safe_edge_limit();
  while (next_edge_ < limit) {
    if (sim_edge_ > next_edge_) publish_to(std::min(limit, sim_edge_));
    else cycle();
  }
  // Refill the run-ahead buffer once it runs low (hysteresis keeps the batches long).
  constexpr uint64_t kLowWater = 16;
  if (cfg_.run_ahead && sim_running_ && sim_edge_ < next_edge_ + kLowWater) run_ahead();
  in_advance_ = false;
  return next_edge_;
}

}  // namespace stereovp::pu
