// SAD/SIM inner loops, compiled once per instruction set (sad_kernel_<isa>.cpp defines SVP_ISA
// and includes this file with its own -m flags); matcher.cpp picks one at run time.
// Every loop runs over contiguous x with no cross-iteration dependency so that GCC vectorizes it
// into 16-bit lanes; wrap-around in the unsigned accumulators is intended and exact.
#include <cstddef>
#include <cstdint>

#include "sad_kernel.h"

namespace stereovp::golden::SVP_ISA {

namespace {

inline uint8_t absdiff(uint8_t a, uint8_t b) { return a > b ? uint8_t(a - b) : uint8_t(b - a); }

template <typename Acc>
void update_columns_t(const KernelRows& rows, const KernelGeometry& g, Acc* __restrict col_sad,
                      Acc* __restrict col_sim) {
  const uint8_t t = g.threshold_u8;
  const bool no_threshold = g.threshold == 0;  // diff < 0 never holds
  for (int d = 0; d < g.range && d < g.width; ++d) {
    Acc* __restrict cs = col_sad + std::size_t(d) * g.col_stride;
    Acc* __restrict cm = col_sim + std::size_t(d) * g.col_stride;
    const uint8_t* __restrict ln = rows.left_new;
    const uint8_t* __restrict rn = rows.right_new - d;
    if (rows.left_old) {
      const uint8_t* __restrict lo = rows.left_old;
      const uint8_t* __restrict ro = rows.right_old - d;
      for (int x = d; x < g.width; ++x) {
        const uint8_t an = absdiff(ln[x], rn[x]);
        const uint8_t ao = absdiff(lo[x], ro[x]);
        cs[x] = Acc(cs[x] + an - ao);
        cm[x] = Acc(cm[x] + Acc(!no_threshold && an < t) - Acc(!no_threshold && ao < t));
      }
    } else {
      for (int x = d; x < g.width; ++x) {
        const uint8_t an = absdiff(ln[x], rn[x]);
        cs[x] = Acc(cs[x] + an);
        cm[x] = Acc(cm[x] + Acc(!no_threshold && an < t));
      }
    }
  }
}

// Window sum over x-r..x+r for a compile-time window: w-1 vector adds per lane.
template <int WIN, typename Acc>
inline void window_sums(const Acc* __restrict c, int x0, int x1, Acc* __restrict out) {
  constexpr int r = (WIN - 1) / 2;
  for (int x = x0; x < x1; ++x) {
    Acc s = 0;
    for (int j = -r; j <= r; ++j) s = Acc(s + c[x + j]);
    out[x] = s;
  }
}

// Runtime window: a running sum (sequential, used for windows without a specialisation).
template <typename Acc>
inline void window_sums_running(const Acc* c, int r, int x0, int x1, Acc* out) {
  if (x0 >= x1) return;
  Acc s = 0;
  for (int j = -r; j <= r; ++j) s = Acc(s + c[x0 + j]);
  out[x0] = s;
  for (int x = x0 + 1; x < x1; ++x) {
    s = Acc(s + c[x + r] - c[x - r - 1]);
    out[x] = s;
  }
}

template <int WIN, typename Acc>
void select_row_t(const KernelGeometry& g, const Acc* col_sad, const Acc* col_sim, KernelScratch<Acc>& k,
                  uint8_t* __restrict out) {
  const int r = (g.window - 1) / 2;
  const int x_end = g.width - r;  // exclusive
  Acc* __restrict bs = k.best_sad;
  Acc* __restrict bm = k.best_sim;
  Acc* __restrict bd = k.best_d;
  Acc* __restrict ts = k.tmp_sad;
  Acc* __restrict tm = k.tmp_sim;
  auto sums = [&](const Acc* c, int x0, int x1, Acc* o) {
    if constexpr (WIN > 0)
      window_sums<WIN>(c, x0, x1, o);
    else
      window_sums_running(c, r, x0, x1, o);
  };
  // d = 0 is a candidate for every non-border pixel.
  sums(col_sad, r, x_end, bs);
  sums(col_sim, r, x_end, bm);
  for (int x = r; x < x_end; ++x) bd[x] = 0;
  for (int d = 1; d < g.range; ++d) {
    const int x0 = r + d;  // the right window must stay inside the image
    if (x0 >= x_end) break;
    const Acc* cs = col_sad + std::size_t(d) * g.col_stride;
    const Acc* cm = col_sim + std::size_t(d) * g.col_stride;
    sums(cs, x0, x_end, ts);
    sums(cm, x0, x_end, tm);
    const Acc dd = Acc(d);
    for (int x = x0; x < x_end; ++x) {
      const Acc s = ts[x], m = tm[x], b = bs[x], bsim = bm[x];
      // Smallest SAD; among equal SAD the largest SIM; among those the smallest d (d ascends).
      // Branch-free select through an all-ones mask, so that every ISA vectorizes it.
      const Acc mk = Acc(Acc(0) - Acc((s < b) | ((s == b) & (m > bsim))));
      bs[x] = Acc((s & mk) | (b & Acc(~mk)));
      bm[x] = Acc((m & mk) | (bsim & Acc(~mk)));
      bd[x] = Acc((dd & mk) | (bd[x] & Acc(~mk)));
    }
  }
  for (int x = 0; x < r; ++x) out[x] = 0;
  for (int x = r; x < x_end; ++x) out[x] = uint8_t(bd[x]);
  for (int x = x_end; x < g.width; ++x) out[x] = 0;
}

template <typename Acc>
void select_row_dispatch(const KernelGeometry& g, const Acc* cs, const Acc* cm, KernelScratch<Acc>& k,
                         uint8_t* out) {
  switch (g.window) {
    case 1: return select_row_t<1>(g, cs, cm, k, out);
    case 3: return select_row_t<3>(g, cs, cm, k, out);
    case 5: return select_row_t<5>(g, cs, cm, k, out);
    case 7: return select_row_t<7>(g, cs, cm, k, out);
    default: return select_row_t<0>(g, cs, cm, k, out);
  }
}

}  // namespace

void update_columns(const KernelRows& rows, const KernelGeometry& g, uint16_t* col_sad, uint16_t* col_sim) {
  update_columns_t<uint16_t>(rows, g, col_sad, col_sim);
}
void update_columns(const KernelRows& rows, const KernelGeometry& g, uint32_t* col_sad, uint32_t* col_sim) {
  update_columns_t<uint32_t>(rows, g, col_sad, col_sim);
}
void select_row(const KernelGeometry& g, const uint16_t* cs, const uint16_t* cm, KernelScratch<uint16_t>& k,
                uint8_t* out) {
  select_row_dispatch<uint16_t>(g, cs, cm, k, out);
}
void select_row(const KernelGeometry& g, const uint32_t* cs, const uint32_t* cm, KernelScratch<uint32_t>& k,
                uint8_t* out) {
  select_row_dispatch<uint32_t>(g, cs, cm, k, out);
}

}  // namespace stereovp::golden::SVP_ISA
