// The spare ports' copy engine (copy_engine.h).
#include "traffic/copy_engine.h"

#include <algorithm>

#include "regmap_gen.h"

namespace stereovp::mem {

namespace rm = regmap::spare;

namespace {
constexpr std::uint32_t kUndefinedWord = 0xDEADDEADu;  // what an underrun writes
}

CopyEngine::CopyEngine(sc_core::sc_module_name name, AsyncFifo& w3, AsyncFifo& r3, const Clock& ctrl,
                       bus::CatchUp& sync, std::function<ps_t()> firmware_horizon)
    : block_(name, regmap::kType_spare), w3_(w3), r3_(r3), clk_(ctrl), sync_(sync),
      firmware_horizon_(std::move(firmware_horizon)) {
  reader_.e = this;
  writer_.e = this;
  w3_.attach(AsyncFifo::kWrite, &writer_);
  r3_.attach(AsyncFifo::kRead, &reader_);
  using bus::ps_t;
  block_.reg("CTRL").on_write([this](uint32_t v, uint32_t old, ps_t t) { return write_ctrl(v, old, t); });
  block_.reg("WORDS").on_read([this](ps_t t) {
    sync_.catch_up(t);
    w3_.advance_attached_to(t);
    return uint32_t(writes_ - overruns_);
  });
  block_.reg("UNDERRUNS").on_read([this](ps_t t) {
    sync_.catch_up(t);
    r3_.advance_attached_to(t);
    return uint32_t(underruns_);
  });
  block_.reg("OVERRUNS").on_read([this](ps_t t) {
    sync_.catch_up(t);
    w3_.advance_attached_to(t);
    return uint32_t(overruns_);
  });
}

bool CopyEngine::write_ctrl(uint32_t v, uint32_t old, ps_t t) {
  const bool en = v & rm::CTRL_ENABLE_MASK, was = old & rm::CTRL_ENABLE_MASK;
  if (en == was) return true;
  sync_.catch_up(t);
  const uint64_t e = clk_.at_or_after(t) + kStartCycles;
  if (en) {
    const uint32_t period = block_.reg("PERIOD").value();
    if (period < 2) return false;
    if (!segs_.empty() && segs_.back().stop > e) return false;
    segs_.push_back({e, kNever, period});
  } else {
    Segment& s = segs_.back();
    s.stop = std::max(e, s.start);
  }
  return true;
}

uint64_t CopyEngine::certain_until() const {
  const ps_t h = firmware_horizon_ ? firmware_horizon_() : 0;
  return h == kNever ? kNever : clk_.at_or_after(h) + kStartCycles;
}

uint64_t CopyEngine::next(uint64_t e, uint64_t off) const {
  const uint64_t h = certain_until();
  const bool final = h == kNever && !enabled();  // firmware done: no segment can come any more
  for (const Segment& s : segs_) {
    const uint64_t first = s.start + off;
    const uint64_t k = e <= first ? 0 : (e - first + s.period - 1) / s.period;
    const uint64_t read_edge = s.start + k * s.period;
    if (s.stop != kNever) {
      if (read_edge < s.stop) return first + k * s.period;
      continue;
    }
    return read_edge < h ? first + k * s.period : kNotYetKnown;
  }
  return final ? kNever : kNotYetKnown;
}

uint64_t CopyEngine::horizon() const {
  const uint64_t h = certain_until();
  return h == kNever ? kNever : h == 0 ? 0 : h - 1;
}

uint64_t CopyEngine::read_edge_of(uint64_t seq) const {
  for (const Segment& s : segs_) {
    const uint64_t n = s.stop == kNever ? ~0ull : (s.stop - s.start + s.period - 1) / s.period;
    if (seq < n) return s.start + seq * s.period;
    seq -= n;
  }
  return kNever - 1;
}

void CopyEngine::Reader::outcome(uint64_t, uint64_t, bool accepted, uint32_t w) {
  ++e->reads_;
  if (!accepted) ++e->underruns_;
  e->words_.push_back(accepted ? w : kUndefinedWord);
}

uint32_t CopyEngine::Writer::data(uint64_t seq) {
  // The word read kLatencyCycles earlier: make sure R3's read side has been evaluated.
  if (seq >= e->popped_ + e->words_.size()) e->r3_.advance_attached_to(e->clk_.edge(e->read_edge_of(seq)) + 1);
  if (seq < e->popped_ || seq >= e->popped_ + e->words_.size()) return kUndefinedWord;
  const uint32_t w = e->words_[seq - e->popped_];
  while (e->popped_ < seq) e->words_.pop_front(), ++e->popped_;
  return w;
}

void CopyEngine::Writer::outcome(uint64_t, uint64_t, bool accepted, uint32_t) {
  ++e->writes_;
  if (!accepted) ++e->overruns_;
}

std::vector<std::string> CopyEngine::losses() const {
  std::vector<std::string> v;
  if (underruns_)
    v.push_back("spare copy engine: " + std::to_string(underruns_) + " words due while R3's FIFO was empty");
  if (overruns_) v.push_back("spare copy engine: " + std::to_string(overruns_) + " words lost at W3's full FIFO");
  return v;
}

}  // namespace stereovp::mem
