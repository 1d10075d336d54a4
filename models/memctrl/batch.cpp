// The batch engine's answers to "has port p work at cycle x" and "from which cycle on" (engine.h,
// WorkMemo): the step engine's earliest_work, remembered per port until the port is served or the
// controller is reconfigured. Exact because a port's condition is monotone while nobody serves it:
// its own side's count is fixed, the other side's accepted accesses only grow, every policy's
// condition is "that count reached n", and a frame gate, once known, never moves.
#include "memctrl/engine.h"

namespace stereovp::mem {

const Controller::WorkMemo* Controller::valid_memo(int p, std::uint64_t from) const {
  const WorkMemo& m = memo_[p];
  return m.epoch == epoch_ && m.bursts == stats_[p].bursts && from >= m.from ? &m : nullptr;
}

bool Controller::batch_has_work(int p, std::uint64_t c) {
  // The memo holds the first cycle >= m.from with work: none in [m.from, m.at), work from m.at on.
  if (const WorkMemo* m = valid_memo(p, c)) return c >= m->at;
  return has_work(p, c);
}

std::uint64_t Controller::batch_earliest_work(int p, std::uint64_t from, std::uint64_t limit) {
  // A remembered cycle at or past the limit answers for "none before the limit" (kNever): both
  // callers treat them alike.
  if (const WorkMemo* m = valid_memo(p, from)) return std::max(from, m->at);
  const std::uint64_t w = earliest_work(p, from, limit);
  // kNever (a gate not known yet, or no access before the limit) is not remembered: asked with a
  // later limit the answer may be a cycle.
  if (w != kNever) memo_[p] = WorkMemo{epoch_, stats_[p].bursts, from, w};
  return w;
}

}  // namespace stereovp::mem
