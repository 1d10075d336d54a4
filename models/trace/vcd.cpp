// The board-level waveform writer: a value change dump (IEEE 1364-2005 §18) of the signals the
// recorder holds or derives -- FIFO levels, burst-active per port, the controller's state and
// port, and the signals the models drove (cameras, PU, VGA, interrupts, copy engine).
#include <algorithm>
#include <queue>

#include "trace/sink.h"
#include "trace/writers.h"

namespace stereovp::trace {

namespace {

constexpr std::uint64_t kX = ~0ull;  // an undriven value ('x')

unsigned bits_for(std::uint64_t max) {
  unsigned b = 1;
  while (b < 64 && (max >> b) != 0) ++b;
  return b;
}

// The signals derived from the memory side, as Signal change lists.
void derive_memory(const Recorder& rec, std::vector<Signal>& out) {
  for (int p = 0; p < 8; ++p) {
    const FifoTrack* f = rec.fifo(p);
    if (!f || !rec.wants(kFifos)) continue;
    Signal level{"fifos", f->name() + "_level", bits_for(f->depth()), {}};
    Signal stored{"fifos", f->name() + "_stored", bits_for(f->depth()), {}};
    Signal over{"fifos", f->name() + "_overflows", 32, {}}, under{"fifos", f->name() + "_underflows", 32, {}};
    for (const FifoTrack::Sample& s : f->samples()) {
      level.set(s.t, s.level);
      stored.set(s.t, s.stored);
      over.set(s.t, s.overflow);
      under.set(s.t, s.underflow);
    }
    for (Signal* s : {&level, &stored, &over, &under}) out.push_back(std::move(*s));
  }
  const ControllerTrack* c = rec.controller();
  if (!c || !rec.wants(kMemctrl)) return;
  // state: 0 between bursts (walking the visit order), 1 write burst, 2 read burst; port: the
  // port of the burst in progress, x between bursts.
  Signal state{"memctrl", "state", 2, {}}, port{"memctrl", "port", 3, {}};
  port.changes.push_back({0, kX});
  std::vector<Signal> active;
  for (const std::string& n : rec.port_names()) active.push_back(Signal{"memctrl", "burst_" + n, 1, {}});
  for (const BurstInfo& b : c->bursts()) {
    const ps_t end = c->end_ps(b);
    const bool rd = b.port >= 4;  // R0..R3 (memctrl/config.h: ports 4..7 read)
    state.set(b.first_ps, rd ? 2 : 1);
    port.set(b.first_ps, static_cast<std::uint64_t>(b.port));
    state.set(end, 0);
    port.set(end, kX);
    Signal& a = active.at(static_cast<std::size_t>(b.port));
    a.set(b.first_ps, 1);
    a.set(end, 0);
  }
  out.push_back(std::move(state));
  out.push_back(std::move(port));
  for (Signal& a : active) out.push_back(std::move(a));
}

std::string vcd_id(std::size_t i) {
  std::string id;
  do {
    id += char('!' + i % 94);
    i /= 94;
  } while (i != 0);
  return id;
}

void append_value(std::string& s, const Signal& sig, std::uint64_t v, const std::string& id) {
  if (sig.width == 1) {
    s += v == kX ? 'x' : char('0' + (v & 1));
  } else {
    s += 'b';
    if (v == kX) {
      s += 'x';
    } else {
      const unsigned n = bits_for(v);
      for (unsigned b = n; b-- > 0;) s += char('0' + ((v >> b) & 1));
    }
    s += ' ';
  }
  s += id;
  s += '\n';
}

}  // namespace

void write_vcd(const Recorder& rec, const std::string& path) {
  Sink sink(path);
  std::string& s = sink.buffer();
  const Window& w = rec.options().window;
  std::vector<Signal> derived;
  derive_memory(rec, derived);
  std::vector<const Signal*> sigs;
  for (const Signal& d : derived) sigs.push_back(&d);
  static const std::pair<const char*, Group> kScopes[] = {{"memctrl", kMemctrl}, {"fifos", kFifos}, {"cameras", kCameras},
                                                          {"pu", kPu},           {"vga", kVga},     {"firmware", kFirmware}};
  const auto wanted = [&](const Signal& g) {
    for (const auto& [name, group] : kScopes)
      if (g.scope == name) return rec.wants(group);
    return true;
  };
  for (const auto& g : rec.signals())
    if (wanted(*g)) sigs.push_back(g.get());
  s += "$date simulated $end\n$version stereovp board-level waveforms $end\n$timescale 1ps $end\n$scope module board $end\n";
  std::vector<std::string> ids(sigs.size());
  for (const auto& [scope, group] : kScopes) {
    bool open = false;
    for (std::size_t i = 0; i < sigs.size(); ++i) {
      if (sigs[i]->scope != scope) continue;
      if (!open) s += std::string("$scope module ") + scope + " $end\n";
      open = true;
      ids[i] = vcd_id(i);
      s += (sigs[i]->width == 1 ? "$var wire 1 " : "$var integer " + std::to_string(sigs[i]->width) + " ") + ids[i] +
           " " + sigs[i]->name + " $end\n";
    }
    if (open) s += "$upscope $end\n";
  }
  s += "$upscope $end\n$enddefinitions $end\n";
  // Initial values at the window's start, then every change inside it, merged by time.
  std::vector<std::size_t> next(sigs.size(), 0);
  s += "#";
  append_uint(s, w.t0);
  s += "\n$dumpvars\n";
  using Item = std::pair<ps_t, std::size_t>;  // (time of the signal's next change, signal)
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> q;
  for (std::size_t i = 0; i < sigs.size(); ++i) {
    const auto& ch = sigs[i]->changes;
    std::size_t k = 0;
    std::uint64_t v = 0;
    for (; k < ch.size() && ch[k].first <= w.t0; ++k) v = ch[k].second;
    append_value(s, *sigs[i], v, ids[i]);
    next[i] = k;
    if (k < ch.size()) q.push({ch[k].first, i});
  }
  s += "$end\n";
  ps_t now = w.t0;
  while (!q.empty()) {
    const auto [t, i] = q.top();
    q.pop();
    if (t > w.t1) break;
    if (t != now) {
      sink.maybe_flush();
      s += '#';
      append_uint(s, t);
      s += '\n';
      now = t;
    }
    const auto& ch = sigs[i]->changes;
    append_value(s, *sigs[i], ch[next[i]].second, ids[i]);
    if (++next[i] < ch.size()) q.push({ch[next[i]].first, i});
  }
  if (w.t1 != kNever && w.t1 > now) {
    s += '#';
    append_uint(s, w.t1);
    s += '\n';
  }
  sink.commit();
}

}  // namespace stereovp::trace
