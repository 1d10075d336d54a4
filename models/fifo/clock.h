#pragma once
// Exact clock arithmetic in integer picoseconds (SystemC's default resolution). Edge k of a clock
// of f Hz with phase p lies at p + floor(k * 1e12 / f): no accumulated rounding drift, so every
// model (fast, reference, RTL co-simulation) sees the same edge times to the picosecond.
#include <cstdint>
#include <limits>
#include <string>

namespace stereovp::mem {

using ps_t = std::uint64_t;
constexpr ps_t kPsPerSecond = 1000000000000ULL;
constexpr std::uint64_t kNever = std::numeric_limits<std::uint64_t>::max();

struct Clock {
  std::uint64_t hz = 50000000;  // frequency in Hz (integer: 0.1 MHz steps and 25.175 MHz are exact)
  ps_t phase_ps = 0;            // time of edge 0

  static Clock mhz(double f_mhz, ps_t phase = 0);

  // Time of rising edge k.
  ps_t edge(std::uint64_t k) const {
    // k*1e12/hz without 128-bit division: k = q*hz + r, 1e12 = a*hz + b, so
    // floor(k*1e12/hz) = q*1e12 + r*a + floor(r*b/hz), every term in 64 bits for hz < 2^32.
    if (hz >= (1ull << 32))
      return phase_ps + static_cast<ps_t>((static_cast<unsigned __int128>(k) * kPsPerSecond) / hz);
    const std::uint64_t q = k / hz, r = k % hz, a = kPsPerSecond / hz, b = kPsPerSecond % hz;
    return phase_ps + q * kPsPerSecond + r * a + (r * b) / hz;
  }
  // Index of the first edge at or after time t.
  std::uint64_t at_or_after(ps_t t) const {
    if (t <= phase_ps) return 0;
    const unsigned __int128 d = t - phase_ps;
    return static_cast<std::uint64_t>((d * hz + kPsPerSecond - 1) / kPsPerSecond);
  }
  // Index of the first edge strictly after time t.
  std::uint64_t after(ps_t t) const { return at_or_after(t + 1); }
  double period_ns() const { return 1e9 / static_cast<double>(hz); }
  double mhz_value() const { return static_cast<double>(hz) / 1e6; }
};

inline Clock Clock::mhz(double f_mhz, ps_t phase) {
  Clock c;
  c.hz = static_cast<std::uint64_t>(f_mhz * 1e6 + 0.5);
  c.phase_ps = phase;
  return c;
}

}  // namespace stereovp::mem
