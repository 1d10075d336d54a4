// PixelStreamMatcher's inner loops over the candidates d, compiled once per instruction set
// (stream_kernel_<isa>.cpp defines SVP_ISA and includes this file with its own -m flags).
// GCC vector extensions, one native vector of 16-bit lanes per step: the same source gives SSE2,
// AVX2 and AVX-512BW code. Wrap-around in the unsigned accumulators is intended and exact.
#include <cstdint>
#include <cstring>
#if defined(__AVX2__) || defined(__SSE4_1__)
#include <immintrin.h>
#endif

#include "stream_kernel.h"

#define SVP_STR2(x) #x
#define SVP_STR(x) SVP_STR2(x)  // the kernel's name

namespace stereovp::golden::SVP_ISA {

namespace {

#if defined(__AVX512BW__)
constexpr int kLanes = 32;
#elif defined(__AVX2__)
constexpr int kLanes = 16;
#else
constexpr int kLanes = 8;
#endif

typedef uint8_t u8v __attribute__((vector_size(kLanes)));
typedef int16_t i16v __attribute__((vector_size(2 * kLanes)));
typedef uint16_t u16v __attribute__((vector_size(2 * kLanes)));
template <typename T, int N>
struct Vec {
  typedef T v __attribute__((vector_size(sizeof(T) * N)));
};
constexpr int kMaxSteps = 128 / kLanes;  // D <= 128

template <typename V>
inline V load(const void* p) {
  V v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
template <typename V>
inline void store(void* p, const V& v) {
  std::memcpy(p, &v, sizeof v);
}

// kLanes bytes widened to 16-bit lanes. GCC 12 builds __builtin_convertvector from 128-bit
// pieces; one vpmovzxbw does it on AVX2 and AVX-512BW.
inline i16v widen(const uint8_t* r) {
#if defined(__AVX512BW__)
  return i16v(_mm512_cvtepu8_epi16(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(r))));
#elif defined(__AVX2__)
  return i16v(_mm256_cvtepu8_epi16(_mm_loadu_si128(reinterpret_cast<const __m128i*>(r))));
#else
  return __builtin_convertvector(load<u8v>(r), i16v);
#endif
}

inline i16v absdiff(int16_t l, const uint8_t* r) {
  const i16v d = widen(r) - l;
  return d < 0 ? -d : d;
}

// Horizontal minimum by halving (each step a native or narrower vector); the last eight lanes
// in one phminposuw where SSE4.1 has it.
template <int N>
inline uint16_t hmin(const typename Vec<uint16_t, N>::v& v) {
  if constexpr (N == 1) {
    return v[0];
#if defined(__SSE4_1__)
  } else if constexpr (N == 8) {
    return uint16_t(_mm_cvtsi128_si32(_mm_minpos_epu16(__m128i(v))));
#endif
  } else {
    using H = typename Vec<uint16_t, N / 2>::v;
    const H lo = load<H>(&v), hi = load<H>(reinterpret_cast<const char*>(&v) + sizeof(H));
    return hmin<N / 2>(lo < hi ? lo : hi);
  }
}

inline u16v vmin(const u16v& a, const u16v& b) { return a < b ? a : b; }

// The row loop with N vector steps per column known at compile time (0: stride / kLanes at run
// time). The running window sums stay in locals across the columns of one call.
template <int N>
void run_t(const StreamRow& a, int c0, int c1) {
  constexpr int kArr = N > 0 ? N : kMaxSteps;
  const int steps = N > 0 ? N : a.stride / kLanes;
  const int w = a.window, W = a.width, r = (w - 1) / 2, stride = a.stride, row = a.row;
  const int16_t t = int16_t(a.threshold);
  const bool first = row == w - 1;  // the first full window: column sums from scratch
  u16v ws[kArr], wm[kArr];
  for (int i = 0; i < steps; ++i) {
    ws[i] = load<u16v>(a.win_sad + i * kLanes);
    wm[i] = load<u16v>(a.win_sim + i * kLanes);
  }
  u16v iota;
  for (int i = 0; i < kLanes; ++i) iota[i] = uint16_t(i);
  const uint16_t low_base = uint16_t(w * w << 7);  // (w*w - SIM) << 7 | d, SIM = 0
  for (int c = c0; c < c1; ++c) {
    uint16_t* cs = a.col_sad + c * stride;
    uint16_t* cm = a.col_sim + c * stride;
    // rn[d] == right(y, c - d), read forward from the mirrored row.
    const uint8_t* mirror_c = a.mirror + (W - 1 - c);
    u16v ns[kArr], nm[kArr];
    if (first) {
      for (int i = 0; i < steps; ++i) ns[i] = nm[i] = u16v{};
      for (int y = 0; y < w; ++y) {
        const int16_t l = int16_t(a.left[y * W + c]);
        for (int i = 0; i < steps; ++i) {
          const i16v an = absdiff(l, mirror_c + y * W + i * kLanes);
          ns[i] += u16v(an);
          nm[i] -= u16v(an < t);  // a comparison gives -1 where true
        }
      }
    } else {
      const int16_t ln = int16_t(a.left[row * W + c]), lo = int16_t(a.left[(row - w) * W + c]);
      const uint8_t* rn = mirror_c + row * W;
      const uint8_t* ro = mirror_c + (row - w) * W;
      for (int i = 0; i < steps; ++i) {
        const i16v an = absdiff(ln, rn + i * kLanes), ao = absdiff(lo, ro + i * kLanes);
        ns[i] = load<u16v>(cs + i * kLanes) + u16v(an) - u16v(ao);
        nm[i] = load<u16v>(cm + i * kLanes) - u16v(an < t) + u16v(ao < t);
      }
    }
    for (int i = 0; i < steps; ++i) {
      store(cs + i * kLanes, ns[i]);
      store(cm + i * kLanes, nm[i]);
    }
    // The window sums along the row: columns c - w + 1 .. c (every lane, garbage ones too, so
    // that the valid lanes stay exact in modular arithmetic).
    if (c == 0) {
      for (int i = 0; i < steps; ++i) ws[i] = ns[i], wm[i] = nm[i];
    } else if (c < w) {
      for (int i = 0; i < steps; ++i) ws[i] += ns[i], wm[i] += nm[i];
    } else {
      const uint16_t* os = cs - w * stride;
      const uint16_t* om = cm - w * stride;
      for (int i = 0; i < steps; ++i) {
        ws[i] += ns[i] - load<u16v>(os + i * kLanes);
        wm[i] += nm[i] - load<u16v>(om + i * kLanes);
      }
    }
    if (c < w - 1) continue;
    // The minimum key (SAD, w*w - SIM, d) in two 16-bit passes: the smallest SAD, then among
    // the candidates with that SAD the smallest (w*w - SIM) << 7 | d -- the same order.
    const int n = c - w + 2 < a.range ? c - w + 2 : a.range;  // candidates 0 .. n-1
    u16v sads[kArr];
    u16v sad_min = ~u16v{};
    for (int i = 0; i < steps; ++i) {
      sads[i] = ws[i];
      // Not a candidate: SAD 0xFFFF, above any real one (<= 225 * 255).
      if (n < stride) sads[i] |= u16v((iota + uint16_t(i * kLanes)) >= uint16_t(n));
      sad_min = vmin(sads[i], sad_min);
    }
    const uint16_t best_sad = hmin<kLanes>(sad_min);
    u16v low_min = ~u16v{};
    for (int i = 0; i < steps; ++i) {
      const u16v low = ((iota + uint16_t(i * kLanes)) | low_base) - (wm[i] << 7);  // <= 225 << 7 | 127
      low_min = vmin(low | ~u16v(sads[i] == best_sad), low_min);
    }
    a.out[c - r] = uint8_t(hmin<kLanes>(low_min) & 0x7F);
  }
  for (int i = 0; i < steps; ++i) {
    store(a.win_sad + i * kLanes, ws[i]);
    store(a.win_sim + i * kLanes, wm[i]);
  }
}

void run(const StreamRow& a, int c0, int c1) {
  switch (a.stride / kLanes) {
    case 1: return run_t<1>(a, c0, c1);
    case 2: return run_t<2>(a, c0, c1);
    case 4: return run_t<4>(a, c0, c1);
    default: return run_t<0>(a, c0, c1);
  }
}

}  // namespace

extern const StreamKernel kStreamKernel{SVP_STR(SVP_ISA), kLanes, run};

}  // namespace stereovp::golden::SVP_ISA
