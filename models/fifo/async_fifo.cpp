#include "fifo/async_fifo.h"

#include <algorithm>
#include <stdexcept>

#include "golden/errors.h"

namespace stereovp::mem {

namespace {
constexpr ps_t kHistoryPs = 100'000'000'000ULL;  // 100 ms of accepted-access history is kept
}  // namespace

std::uint64_t AsyncFifo::Log::count_lt_search(ps_t x) const {
  // The floor as the trims on every accept would have left it (AsyncFifo::maybe_gc): a trim that
  // pops nothing from a log above the threshold raises its floor to newest - history.
  const bool trimmed = t.size() > kGcThreshold && newest > kHistoryPs;
  if (x < floor || (trimmed && x < newest - kHistoryPs))
    throw std::logic_error("AsyncFifo: query older than the retained history");
  // Queries are almost always about the last few entries: gallop back from the end, then bisect.
  const std::size_t n = t.size();
  const ps_t* d = t.data();
  if (n == 0 || d[n - 1] < x) return base + n;
  std::size_t hi = n - 1, step = 1;  // d[hi] >= x
  while (hi >= step && d[hi - step] >= x) {
    hi -= step;
    step <<= 1;
  }
  const std::size_t lo = hi >= step ? hi - step : 0;  // d[lo] < x unless lo == 0
  return base + static_cast<std::uint64_t>(std::lower_bound(d + lo, d + hi, x) - d);
}

void AsyncFifo::Log::gc(ps_t keep_from) {
  while (t.size() > kGcThreshold / 2 && t.front() < keep_from) {
    t.pop_front();
    ++base;
  }
  floor = std::max(floor, t.empty() ? keep_from : std::min(keep_from, t.front()));
}

AsyncFifo::AsyncFifo(const Config& cfg) : cfg_(cfg) {
  if (cfg.depth < 2 || (cfg.depth & (cfg.depth - 1)) != 0)
    throw InputError("fifo " + cfg.name + ": depth " + std::to_string(cfg.depth) +
                     " must be a power of two >= 2 (Gray-pointer FIFO)");
  if (cfg.width < 1 || cfg.width > 32)
    throw InputError("fifo " + cfg.name + ": width " + std::to_string(cfg.width) + " must be 1..32");
  if (cfg.wclk.hz == 0 || cfg.rclk.hz == 0)
    throw InputError("fifo " + cfg.name + ": clock frequency must be > 0");
  edge_[kWrite] = EdgeCalc(cfg.wclk);
  edge_[kRead] = EdgeCalc(cfg.rclk);
  dmask_ = cfg.depth - 1;
  mask_ = cfg.width == 32 ? 0xffffffffu : ((1u << cfg.width) - 1u);
  mem_.assign(cfg.depth, 0);
}

void AsyncFifo::attach(Side s, SideSchedule* sched) {
  if (last_direct_edge_[s] >= 0) throw std::logic_error("AsyncFifo: side already driven directly");
  if (ext_[1 - s].sched && sched) throw std::logic_error("AsyncFifo: only one side may be attached");
  ext_[s] = Ext{};
  ext_[s].sched = sched;
}

template <AsyncFifo::Side S>
std::uint64_t AsyncFifo::own_count(std::int64_t k) const {
  // Every own access is at time <= t(k) when the last one is at an edge <= k (edge times never
  // decrease): the commonest case, without computing t(k).
  return last_edge_[S] <= k ? log_[S].total() : log_[S].count_le(edge(S, static_cast<std::uint64_t>(k)));
}

template <AsyncFifo::Side S>
std::uint64_t AsyncFifo::synced_count(std::int64_t k, int lag) {
  if (k < lag) return 0;  // synchronizer flops still hold their reset value
  constexpr Side O = S == kWrite ? kRead : kWrite;
  const ps_t t = edge(S, static_cast<std::uint64_t>(k - lag));
  // Only one side can be attached: advancing O is all that advance_attached_to would do.
  if (ext_[O].sched) advance_side<O>(t);
  return log_[O].count_lt(t);
}

template <AsyncFifo::Side S>
bool AsyncFifo::flag_after(std::int64_t k) {
  if (faulty_) return faulty_flag(S, k);
  if (k < 0) return S == kRead;  // reset: empty, not full
  const std::uint64_t other = synced_count<S>(k, 2), own = own_count<S>(k);
  return S == kWrite ? own - other == cfg_.depth : own == other;
}

// Inlined into its two callers (the write level of the high water, wlevel_after): the fault check
// and its out-of-line call would otherwise keep it a call of its own on every accepted write.
template <AsyncFifo::Side S>
[[gnu::always_inline]] inline unsigned AsyncFifo::level_after(std::int64_t k) {
  if (faulty_) return faulty_level(S, k);
  if (k < 0) return 0;
  const std::uint64_t other = synced_count<S>(k, 1), own = own_count<S>(k);
  return static_cast<unsigned>(S == kWrite ? own - other : other - own);
}

bool AsyncFifo::wfull_after(std::int64_t k) { return flag_after<kWrite>(k); }
bool AsyncFifo::rempty_after(std::int64_t i) { return flag_after<kRead>(i); }
unsigned AsyncFifo::wlevel_after(std::int64_t k) { return level_after<kWrite>(k); }
unsigned AsyncFifo::rlevel_after(std::int64_t i) { return level_after<kRead>(i); }

template <AsyncFifo::Side S>
void AsyncFifo::record(std::uint64_t k, ps_t t, std::uint32_t in, std::uint32_t* out) {
  Log& l = log_[S];
  if constexpr (S == kWrite) {
    mem_[l.total() & dmask_] = in & mask_;
  } else {
    if (out) *out = mem_[l.total() & dmask_];
  }
  if (faulty_) faulty_access(S, l.total(), t, in & mask_, out);
  l.push(t);
  if (l.tot - l.base == kGcThreshold + 1) update_gc_due();
  last_edge_[S] = static_cast<std::int64_t>(k);
  ++(S == kWrite ? stats_.writes : stats_.reads);
}

template <AsyncFifo::Side S>
void AsyncFifo::accept(std::uint64_t k, ps_t t, std::uint32_t in, std::uint32_t* out) {
  record<S>(k, t, in, out);
  if constexpr (S == kWrite) {
    // The level is W - R(< t(k-1)) <= W - synced_seen for an attached writer (a lower bound of R
    // at an edge <= k-1): the level, and its search, only when it can raise the high water.
    // A write is accepted only below the depth, so no level exceeds it: once the mark is the
    // depth, only the level query's evaluation of an attached reader remains (same callbacks).
    const Ext& x = ext_[kWrite];
    if (stats_.high_water == cfg_.depth) {
      if (ext_[kRead].sched && k >= 1) advance_side<kRead>(edge(kWrite, k - 1));
    } else if (!x.sched || faulty_ || x.synced_edge > static_cast<std::int64_t>(k) - 1 ||
               w_total() - x.synced_seen > stats_.high_water) {
      stats_.high_water = std::max(stats_.high_water, level_after<kWrite>(static_cast<std::int64_t>(k)));
    }
  }
  log_[0].newest = log_[1].newest = std::max(log_[0].newest, t);
  maybe_gc();
  if (probe_) probe_->accepted(static_cast<trace::FifoProbe::Side>(S), t);
}

void AsyncFifo::gc_logs() {
  for (auto& l : log_) {
    if (l.t.size() <= kGcThreshold) continue;
    const ps_t newest = l.newest;
    if (newest > kHistoryPs) l.gc(newest - kHistoryPs);
  }
  update_gc_due();
}

void AsyncFifo::update_gc_due() {
  gc_due_ps_ = kNever;
  for (const auto& l : log_)
    if (l.t.size() > kGcThreshold) gc_due_ps_ = std::min(gc_due_ps_, l.t.front() + kHistoryPs);
}

template <AsyncFifo::Side S>
bool AsyncFifo::attached_blocked(std::int64_t k) {
  if (k < 2 || faulty_) return flag_after<S>(k);  // (the lower bounds below assume fault-free synchronizers)
  Ext& x = ext_[S];
  // The request is at edge k + 1 > every own access: the own count is the total. The other side
  // is direct (only one is attached): nothing to advance. The flag is clear against a lower bound
  // of the other side's count -- the usual case, as the processing unit only asks when it is --
  // then clear against the exact one; only otherwise is the log searched.
  const std::uint64_t own = log_[S].total();
  const std::int64_t ks = k - 2;
  const auto blocked_by = [&](std::uint64_t other) {
    return S == kWrite ? own - other == cfg_.depth : own == other;
  };
  const auto clear_by = [&](std::uint64_t other) {
    return S == kWrite ? own - other < cfg_.depth : own < other;
  };
  if (x.synced_edge <= ks && clear_by(x.synced_seen)) return false;
  x.synced_seen = log_[1 - S].count_lt(edge(S, static_cast<std::uint64_t>(ks)));
  x.synced_edge = ks;
  return blocked_by(x.synced_seen);
}

void AsyncFifo::throw_undeclared(Side s, std::uint64_t h, ps_t t_limit) const {
  throw std::logic_error("fifo " + cfg_.name +
                         ": producer/consumer schedule not declared ahead of the controller (declared through " +
                         (h == kNever ? std::string("the end") : std::to_string(clock(s).edge(h))) + " ps, asked up to " +
                         std::to_string(t_limit) + " ps)");
}

void AsyncFifo::throw_backwards() const { throw std::logic_error("fifo " + cfg_.name + ": schedule went backwards"); }

template <AsyncFifo::Side S>
bool AsyncFifo::run_attached(ps_t t_limit, std::uint64_t want) {
  Ext& x = ext_[S];
  if (!x.sched) return false;
  SideSchedule* const sched = x.sched;
  while (log_[S].total() < want) {
    if (x.ended) return false;
    if (!x.have_next) {
      const std::uint64_t e = sched->next_request(x.min_edge);
      if (e == kNever) {
        x.ended = true;
        return false;
      }
      if (e == kNotYetKnown) {
        const std::uint64_t h = sched->horizon();
        const ps_t declared = h == kNever ? 0 : edge(S, h + 1);  // EdgeCalc: the same time without divisions
        if (h == kNever || declared < t_limit) throw_undeclared(S, h, t_limit);
        x.quiet_ps = declared;  // no request at an edge <= h: nothing to evaluate before that edge's time
        return false;
      }
      if (e < x.min_edge) throw_backwards();
      x.next = e;
      x.next_ps = edge(S, e);
      x.have_next = true;
    }
    const ps_t te = x.next_ps;
    if (te >= t_limit) return false;
    const bool blocked = attached_blocked<S>(static_cast<std::int64_t>(x.next) - 1);
    if (!blocked) {
      std::uint32_t word = 0;
      const std::uint32_t in = S == kWrite ? sched->data(x.seq) : 0;
      accept<S>(x.next, te, in, &word);
      sched->outcome(x.seq, x.next, true, S == kWrite ? (in & mask_) : word);
      ++x.seq;
      x.min_edge = x.next + 1;
      x.have_next = false;
    } else if (sched->hold()) {
      ++(S == kWrite ? stats_.write_stalls : stats_.read_stalls);
      ++x.next;  // the request stays asserted on the next edge
      x.next_ps = edge(S, x.next);
    } else {
      (S == kWrite ? stats_.overflow : stats_.underflow).add(te);
      if (probe_) probe_->lost(static_cast<trace::FifoProbe::Side>(S), te);
      sched->outcome(x.seq, x.next, false, 0);
      ++x.seq;
      x.min_edge = x.next + 1;
      x.have_next = false;
    }
  }
  return true;
}

void AsyncFifo::advance_attached_to(ps_t t) {
  if (ext_[kWrite].sched) advance_side<kWrite>(t);
  if (ext_[kRead].sched) advance_side<kRead>(t);
}

ps_t AsyncFifo::attached_accept_time(std::uint64_t n, ps_t t_limit) {
  int s = ext_[kWrite].sched ? kWrite : (ext_[kRead].sched ? kRead : -1);
  if (s < 0) return kNever;
  Log& l = log_[s];
  if (l.total() < n && !(s == kWrite ? run_attached<kWrite>(t_limit, n) : run_attached<kRead>(t_limit, n))) return kNever;
  if (n == 0 || n <= l.base) return 0;
  return l.t[n - 1 - l.base];
}

ps_t AsyncFifo::direct_write_ps(std::uint64_t k) {
  if (ext_[kWrite].sched) throw std::logic_error("AsyncFifo: write side is attached to a schedule");
  if (static_cast<std::int64_t>(k) <= last_direct_edge_[kWrite])
    throw std::logic_error("AsyncFifo: write edges must increase");
  const ps_t t = edge(kWrite, k);
  // Causality: an attached reader already evaluated at edge j saw W(< tr(j-3)); a new write
  // before that instant would have changed its outcome.
  const Ext& r = ext_[kRead];
  if (r.sched && r.min_edge >= 4 && t < edge(kRead, r.min_edge - 1 - 3))
    throw std::logic_error("fifo " + cfg_.name + ": write behind the evaluated reader (causality)");
  last_direct_edge_[kWrite] = static_cast<std::int64_t>(k);
  last_direct_ps_[kWrite] = t;
  return t;
}

std::uint64_t AsyncFifo::reads_before_write_edge(std::int64_t j) {
  if (faulty_) throw std::logic_error("fifo " + cfg_.name + ": the batch engine's cached accesses with a synchronizer fault");
  if (j < 0) return 0;  // before edge 0: the synchronizer's reset value
  // Stored by the level after edge j + 1. Final only for an attached reader, which this FIFO
  // evaluates itself (a direct one may still read before tw(j)).
  const unsigned slot = static_cast<unsigned>(j + 1) & 1;
  if (r_before_edge_[slot] == j + 1 && ext_[kRead].sched) return r_before_[slot];
  const ps_t t = edge(kWrite, static_cast<std::uint64_t>(j));
  if (ext_[kRead].sched) advance_side<kRead>(t);
  return log_[kRead].count_lt(t);
}

unsigned AsyncFifo::wlevel_after_cached(std::uint64_t k) {
  const std::uint64_t r1 = reads_before_write_edge(static_cast<std::int64_t>(k) - 1);
  r_before_edge_[k & 1] = static_cast<std::int64_t>(k);
  r_before_[k & 1] = r1;
  return static_cast<unsigned>(w_total() - r1);
}

bool AsyncFifo::write_edge_cached(std::uint64_t k, std::uint32_t data) {
  const ps_t t = direct_write_ps(k);
  // Full after edge k-1 (write_edge's flag_after): W - R(< tw(k-3)) == depth, R counted as 0
  // while the synchronizer holds its reset value, never full at reset.
  if (k >= 1 && w_total() - (k >= 3 ? reads_before_write_edge(static_cast<std::int64_t>(k) - 3) : 0) == cfg_.depth) {
    stats_.overflow.add(t);
    if (probe_) probe_->lost(trace::FifoProbe::kWrite, t);
    return false;
  }
  record<kWrite>(k, t, data, nullptr);
  // accept()'s high water: the level after edge k (evaluating the reader to tw(k-1), as it does).
  stats_.high_water = std::max(stats_.high_water, wlevel_after_cached(k));
  log_[0].newest = log_[1].newest = std::max(log_[0].newest, t);
  maybe_gc();
  if (probe_) probe_->accepted(trace::FifoProbe::kWrite, t);
  return true;
}

bool AsyncFifo::write_edge(std::uint64_t k, std::uint32_t data) {
  const ps_t t = direct_write_ps(k);
  if (flag_after<kWrite>(static_cast<std::int64_t>(k) - 1)) {
    stats_.overflow.add(t);
    if (probe_) probe_->lost(trace::FifoProbe::kWrite, t);
    return false;
  }
  accept<kWrite>(k, t, data, nullptr);
  return true;
}

ps_t AsyncFifo::direct_read_ps(std::uint64_t i) {
  if (ext_[kRead].sched) throw std::logic_error("AsyncFifo: read side is attached to a schedule");
  if (static_cast<std::int64_t>(i) <= last_direct_edge_[kRead])
    throw std::logic_error("AsyncFifo: read edges must increase");
  const ps_t t = edge(kRead, i);
  const Ext& w = ext_[kWrite];
  if (w.sched && w.min_edge >= 4 && t < edge(kWrite, w.min_edge - 1 - 3))
    throw std::logic_error("fifo " + cfg_.name + ": read behind the evaluated writer (causality)");
  last_direct_edge_[kRead] = static_cast<std::int64_t>(i);
  last_direct_ps_[kRead] = t;
  return t;
}

void AsyncFifo::read_edge_nonempty(std::uint64_t i, std::uint32_t* data) {
  accept<kRead>(i, direct_read_ps(i), 0, data);
}

bool AsyncFifo::read_edge(std::uint64_t i, std::uint32_t* data) {
  const ps_t t = direct_read_ps(i);
  if (flag_after<kRead>(static_cast<std::int64_t>(i) - 1)) {
    stats_.underflow.add(t);
    if (probe_) probe_->lost(trace::FifoProbe::kRead, t);
    return false;
  }
  accept<kRead>(i, t, 0, data);
  return true;
}

// The synchronizer-fault paths (async_fifo_faults.cpp) use these.
template std::uint64_t AsyncFifo::own_count<AsyncFifo::kWrite>(std::int64_t) const;
template std::uint64_t AsyncFifo::own_count<AsyncFifo::kRead>(std::int64_t) const;
template bool AsyncFifo::run_attached<AsyncFifo::kWrite>(ps_t, std::uint64_t);
template bool AsyncFifo::run_attached<AsyncFifo::kRead>(ps_t, std::uint64_t);

}  // namespace stereovp::mem
