// PixelStreamMatcher's inner loops over the candidates d, compiled once per instruction set
// (stream_kernel_<isa>.cpp defines SVP_ISA and includes this file with its own -m flags).
// GCC vector extensions, one native vector of 16-bit lanes per step: the same source gives SSE2,
// AVX2 and AVX-512BW code. Wrap-around in the unsigned accumulators is intended and exact.
#include <cstdint>
#include <cstring>
#if defined(__AVX2__)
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

// Horizontal minimum by halving (each step a native or narrower vector).
template <int N>
inline uint16_t hmin(const typename Vec<uint16_t, N>::v& v) {
  if constexpr (N == 1) {
    return v[0];
  } else {
    using H = typename Vec<uint16_t, N / 2>::v;
    const H lo = load<H>(&v), hi = load<H>(reinterpret_cast<const char*>(&v) + sizeof(H));
    return hmin<N / 2>(lo < hi ? lo : hi);
  }
}

void column(int l_new, const uint8_t* r_new, int l_old, const uint8_t* r_old, int threshold, int stride,
            uint16_t* col_sad, uint16_t* col_sim) {
  const int16_t t = int16_t(threshold), ln = int16_t(l_new), lo = int16_t(l_old);
  for (int k = 0; k < stride; k += kLanes) {
    u16v s = load<u16v>(col_sad + k), m = load<u16v>(col_sim + k);
    const i16v an = absdiff(ln, r_new + k);
    s += u16v(an);
    m -= u16v(an < t);  // a comparison gives -1 where true
    if (r_old) {
      const i16v ao = absdiff(lo, r_old + k);
      s -= u16v(ao);
      m += u16v(ao < t);
    }
    store(col_sad + k, s);
    store(col_sim + k, m);
  }
}

// The minimum key (SAD, w*w - SIM, d) in two 16-bit passes: the smallest SAD, then among the
// candidates with that SAD the smallest (w*w - SIM) << 7 | d -- the same lexicographic order.
template <int WIN>  // 0: the window at run time
uint8_t select_t(const uint16_t* col_sad, const uint16_t* col_sim, int window, int stride, int n) {
  const int w = WIN > 0 ? WIN : window;
  u16v iota;
  for (int i = 0; i < kLanes; ++i) iota[i] = uint16_t(i);
  u16v sads[kMaxSteps], lows[kMaxSteps];
  u16v sad_min = ~u16v{};
  int steps = 0;
  for (int k = 0; k < n; k += kLanes, ++steps) {  // only steps holding a candidate
    u16v s = load<u16v>(col_sad + k), m = load<u16v>(col_sim + k);
    for (int j = 1; j < w; ++j) {
      s += load<u16v>(col_sad + j * stride + k);
      m += load<u16v>(col_sim + j * stride + k);
    }
    const u16v d = iota + uint16_t(k);
    // Not a candidate: SAD 0xFFFF, above any real one (<= 225 * 255).
    s |= u16v(d >= uint16_t(n));
    sads[steps] = s;
    lows[steps] = (uint16_t(w * w << 7) | d) - (m << 7);  // <= 225 << 7 | 127
    sad_min = s < sad_min ? s : sad_min;
  }
  const uint16_t best_sad = hmin<kLanes>(sad_min);
  u16v low_min = ~u16v{};
  for (int i = 0; i < steps; ++i) {
    const u16v low = sads[i] == best_sad ? lows[i] : ~u16v{};
    low_min = low < low_min ? low : low_min;
  }
  return uint8_t(hmin<kLanes>(low_min) & 0x7F);
}

uint8_t select(const uint16_t* col_sad, const uint16_t* col_sim, int window, int stride, int n) {
  switch (window) {
    case 3: return select_t<3>(col_sad, col_sim, window, stride, n);
    case 5: return select_t<5>(col_sad, col_sim, window, stride, n);
    default: return select_t<0>(col_sad, col_sim, window, stride, n);
  }
}

}  // namespace

extern const StreamKernel kStreamKernel{SVP_STR(SVP_ISA), kLanes, column, select};

}  // namespace stereovp::golden::SVP_ISA
