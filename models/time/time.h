#pragma once
// The simulation's one time vocabulary, plain C++ (no SystemC; golden/ and the plain cores may
// use it): times in integer picoseconds (ps_t, SystemC's default resolution), kNever, and clocks.
// Exact clock arithmetic: edge k of a clock of f Hz with phase p lies at p + floor(k * 1e12 / f):
// no accumulated rounding drift, so every model (fast, reference, RTL co-simulation) sees the same
// edge times to the picosecond. The SystemC side (now_ps(), sc_ps()) is in time/sc_now.h.
#include <cstdint>
#include <limits>

namespace stereovp::timing {

using ps_t = std::uint64_t;
constexpr ps_t kPsPerSecond = 1000000000000ULL;
// "No such time" (and "no such edge" for edge indices): later than every time.
constexpr ps_t kNever = std::numeric_limits<ps_t>::max();

struct Clock {
  std::uint64_t hz = 50000000;  // frequency in Hz (integer: 0.1 MHz steps and 25.175 MHz are exact)
  ps_t phase_ps = 0;            // time of edge 0
  // Jitter (the camera_pixclk_jitter fault, docs/faults.md): edge k moved by a draw of
  // jitter_offset(k), uniform in -jitter_ps .. +jitter_ps from jitter_seed, the same at every ask.
  // Kept below half a period, so edges stay in order and at_or_after looks one edge either side.
  std::uint32_t jitter_ps = 0;
  std::uint64_t jitter_seed = 0;

  static Clock mhz(double f_mhz, ps_t phase = 0);

  // Time of rising edge k.
  ps_t edge(std::uint64_t k) const {
    const ps_t e = nominal_edge(k);
    return jitter_ps ? jittered(e, k) : e;
  }
  ps_t nominal_edge(std::uint64_t k) const {
    // k*1e12/hz without 128-bit division: k = q*hz + r, 1e12 = a*hz + b, so
    // floor(k*1e12/hz) = q*1e12 + r*a + floor(r*b/hz), every term in 64 bits for hz < 2^32.
    if (hz >= (1ull << 32))
      return phase_ps + static_cast<ps_t>((static_cast<unsigned __int128>(k) * kPsPerSecond) / hz);
    const std::uint64_t q = k / hz, r = k % hz, a = kPsPerSecond / hz, b = kPsPerSecond % hz;
    return phase_ps + q * kPsPerSecond + r * a + (r * b) / hz;
  }
  // The jittered time of edge k whose nominal time is e (never before time 0). Out of line and
  // cold, as jittered_at_or_after: only a jitter fault takes them, and inlined into every edge()
  // they kept the fault-free hot paths (FIFO levels, the PU driver's limit) from being inlined.
  [[gnu::noinline, gnu::cold]] ps_t jittered(ps_t e, std::uint64_t k) const {
    std::uint64_t z = jitter_seed + (k + 1) * 0x9e3779b97f4a7c15ULL;  // splitmix64
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    z ^= z >> 31;
    const std::int64_t d = static_cast<std::int64_t>(z % (2ull * jitter_ps + 1)) - static_cast<std::int64_t>(jitter_ps);
    return d < 0 && static_cast<ps_t>(-d) > e ? 0 : e + static_cast<ps_t>(d);
  }
  // Index of the first edge at or after time t.
  std::uint64_t at_or_after(ps_t t) const {
    const std::uint64_t k = nominal_at_or_after(t);
    return jitter_ps ? jittered_at_or_after(t, k) : k;
  }
  // at_or_after with jitter, from the nominal answer k.
  [[gnu::noinline, gnu::cold]] std::uint64_t jittered_at_or_after(ps_t t, std::uint64_t k) const {
    if (k > 0 && edge(k - 1) >= t) return k - 1;
    return edge(k) >= t ? k : k + 1;
  }
  std::uint64_t nominal_at_or_after(ps_t t) const {
    if (t <= phase_ps) return 0;
    // ceil(d * hz / 1e12); in 64 bits (a division by a constant) unless the product overflows.
    std::uint64_t m = 0;
    if (!__builtin_mul_overflow(t - phase_ps, hz, &m) && m <= kNever - kPsPerSecond)
      return (m + kPsPerSecond - 1) / kPsPerSecond;
    const unsigned __int128 d = t - phase_ps;
    return static_cast<std::uint64_t>((d * hz + kPsPerSecond - 1) / kPsPerSecond);
  }
  // Index of the first edge strictly after time t.
  std::uint64_t after(ps_t t) const { return at_or_after(t + 1); }
  double period_ns() const { return 1e9 / static_cast<double>(hz); }
  double mhz_value() const { return static_cast<double>(hz) / 1e6; }
};

// Clock::edge with its divisions by hz done once, for the hot paths (FIFO flags, PU driver):
// the same value bit for bit (tests/fifo compares them). Built from a clock that no longer changes.
class EdgeCalc {
 public:
  EdgeCalc() = default;
  explicit EdgeCalc(const Clock& c)
      : c_(c), a_(c.hz ? kPsPerSecond / c.hz : 0), b_(c.hz ? kPsPerSecond % c.hz : 0),
        fast_(c.hz != 0 && c.hz < (1ull << 32)) {}
  ps_t edge(std::uint64_t k) const {
    // Clock::edge with q = 0, r = k (k < hz): k * a < 1e12 and k * b < 2^64.
    if (fast_ && k < c_.hz) {
      const ps_t e = c_.phase_ps + k * a_ + (b_ ? (k * b_) / c_.hz : 0);
      return c_.jitter_ps ? c_.jittered(e, k) : e;
    }
    return c_.edge(k);
  }
  const Clock& clock() const { return c_; }

 private:
  Clock c_;
  std::uint64_t a_ = 0, b_ = 0;
  bool fast_ = false;
};

inline Clock Clock::mhz(double f_mhz, ps_t phase) {
  Clock c;
  c.hz = static_cast<std::uint64_t>(f_mhz * 1e6 + 0.5);
  c.phase_ps = phase;
  return c;
}

}  // namespace stereovp::timing
