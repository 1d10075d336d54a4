#pragma once
// The FIFO seam (docs/timing-model.md): a producer or consumer model never calls the memory
// controller; it declares *when* it accesses its FIFO, in edge indices of its own clock, and the
// FIFO evaluates those accesses lazily, in time order, against the controller's side. No SystemC
// event per word.
#include <cstdint>
#include <deque>
#include <functional>
#include <stdexcept>
#include <algorithm>
#include <vector>

#include "fifo/clock.h"

namespace stereovp::mem {

// Returned by next_request() when the schedule has not been declared that far yet.
constexpr std::uint64_t kNotYetKnown = kNever - 1;

class SideSchedule {
 public:
  virtual ~SideSchedule() = default;
  // First edge index >= e at which this side asserts winc/rinc; kNever at end of stream;
  // kNotYetKnown if the producer has not declared that far (the FIFO then refuses to evaluate
  // past horizon() and throws: the declaring model must stay ahead of the controller).
  virtual std::uint64_t next_request(std::uint64_t e) = 0;
  // Every request at an edge <= horizon() is declared (default: the whole stream is known).
  virtual std::uint64_t horizon() const { return kNever; }
  // Writer side: the data word of request number seq (0, 1, 2, ... in request order).
  virtual std::uint32_t data(std::uint64_t seq) { return static_cast<std::uint32_t>(seq); }
  // Outcome of request seq at edge `edge`: accepted (for a reader: with the word read) or refused
  // (refused = overflow/underflow = lost, unless hold() — then it is a stall and is retried).
  virtual void outcome(std::uint64_t /*seq*/, std::uint64_t /*edge*/, bool /*accepted*/,
                       std::uint32_t /*word*/) {}
  // A holding side (a processing unit that stalls) keeps a refused request asserted on the next
  // edges until accepted; a rigid side (camera, VGA) loses it.
  virtual bool hold() const { return false; }
};

// A schedule given a line at a time with exact edge indices (what a camera interface or a VGA
// model pushes ahead of the controller). Pushed edges must increase.
class QueuedSchedule : public SideSchedule {
 public:
  explicit QueuedSchedule(bool hold = false) : hold_(hold) {}
  void push(std::uint64_t edge, std::uint32_t word = 0) {
    if (!q_.empty() && edge <= q_.back().edge) throw std::logic_error("QueuedSchedule: edges must increase");
    if (edge <= horizon_ && horizon_ != kNever && declared_)
      throw std::logic_error("QueuedSchedule: request pushed behind the declared horizon");
    q_.push_back({edge, word});
  }
  // Declare that no further request will come at an edge <= e.
  void declare_until(std::uint64_t e) { horizon_ = e; declared_ = true; }
  void close() { closed_ = true; }
  std::uint64_t next_request(std::uint64_t e) override {
    // A holding side shifts a request delayed by a stall: it comes at max(pushed edge, e).
    if (!q_.empty()) return std::max(q_.front().edge, e);
    return closed_ ? kNever : kNotYetKnown;
  }
  std::uint64_t horizon() const override {
    if (closed_) return kNever;
    std::uint64_t h = declared_ ? horizon_ : 0;
    if (!q_.empty()) h = std::max(h, q_.back().edge);
    return h;
  }
  std::uint32_t data(std::uint64_t /*seq*/) override { return q_.empty() ? 0 : q_.front().word; }
  void outcome(std::uint64_t seq, std::uint64_t edge, bool accepted, std::uint32_t word) override {
    results.push_back({seq, edge, accepted, word});
    if ((accepted || !hold_) && !q_.empty()) q_.pop_front();
  }
  bool hold() const override { return hold_; }

  struct Result { std::uint64_t seq, edge; bool accepted; std::uint32_t word; };
  std::deque<Result> results;  // outcomes in order; the owner pops what it has consumed

 private:
  struct Req { std::uint64_t edge; std::uint32_t word; };
  std::deque<Req> q_;
  std::uint64_t horizon_ = 0;
  bool declared_ = false, closed_ = false, hold_;
};

}  // namespace stereovp::mem
