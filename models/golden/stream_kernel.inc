// PixelStreamMatcher's inner loops over the candidates d, compiled once per instruction set
// (stream_kernel_<isa>.cpp defines SVP_ISA and includes this file with its own -m flags).
// GCC vector extensions, one native vector of 16-bit lanes per step: the same source gives SSE2,
// AVX2 and AVX-512BW code. Wrap-around in the unsigned accumulators is intended and exact.
#include <cstdint>
#include <cstring>
#include <utility>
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

// The loops over the N vector steps of a column (N = stride / kLanes, a compile-time constant:
// one instantiation per step count) are unrolled so that the running window sums stay in
// registers.
#define SVP_UNROLL _Pragma("GCC unroll 16")

struct Row {
  const StreamRow& a;
  int w, W, r, stride, row;
  int16_t t;
  u16v d[kMaxSteps];         // the candidates of each vector step
  u16v low_base[kMaxSteps];  // (w*w - SIM) << 7 | d with SIM = 0
};

// Columns c0 .. c1-1 of one segment of the row: First, the first full window (column sums from
// scratch); Mode 0: column 0 (the window sums start), 1: columns 1 .. w-1 (they fill), 2: the
// window slides (column c - w leaves).
template <int N, bool First, int Mode>
void columns(const Row& R, int c0, int c1, u16v* ws, u16v* wm) {
  constexpr int steps = N;
  const int w = R.w, W = R.W, stride = R.stride, row = R.row;
  const StreamRow& a = R.a;
  for (int c = c0; c < c1; ++c) {
    uint16_t* cs = a.col_sad + c * stride;
    uint16_t* cm = a.col_sim + c * stride;
    // rn[d] == right(y, c - d), read forward from the mirrored row.
    const uint8_t* mirror_c = a.mirror + (W - 1 - c);
    const int16_t ln = int16_t(a.left[row * W + c]);
    const int16_t lo = First ? 0 : int16_t(a.left[(row - w) * W + c]);
    const uint8_t* rn = mirror_c + row * W;
    const uint8_t* ro = mirror_c + (First ? 0 : (row - w) * W);
    const uint16_t* os = cs - (Mode == 2 ? w * stride : 0);  // column c - w
    const uint16_t* om = cm - (Mode == 2 ? w * stride : 0);
    // Each vector step: the column's new sums, then the window sums along the row, columns
    // c - w + 1 .. c (every lane, garbage ones too, so that the valid lanes stay exact in
    // modular arithmetic).
    SVP_UNROLL for (int i = 0; i < steps; ++i) {
      u16v s, m;
      if constexpr (First) {
        s = m = u16v{};
        for (int y = 0; y < w; ++y) {
          const i16v an = absdiff(int16_t(a.left[y * W + c]), mirror_c + y * W + i * kLanes);
          s += u16v(an);
          m -= u16v(an < R.t);  // a comparison gives -1 where true
        }
      } else {
        const i16v an = absdiff(ln, rn + i * kLanes), ao = absdiff(lo, ro + i * kLanes);
        s = load<u16v>(cs + i * kLanes) + u16v(an) - u16v(ao);
        m = load<u16v>(cm + i * kLanes) - u16v(an < R.t) + u16v(ao < R.t);
      }
      store(cs + i * kLanes, s);
      store(cm + i * kLanes, m);
      if constexpr (Mode == 0) {
        ws[i] = s, wm[i] = m;
      } else if constexpr (Mode == 1) {
        ws[i] += s, wm[i] += m;
      } else {
        ws[i] += s - load<u16v>(os + i * kLanes);
        wm[i] += m - load<u16v>(om + i * kLanes);
      }
    }
    if (c < w - 1) continue;
    // The minimum key (SAD, w*w - SIM, d) in two 16-bit passes: the smallest SAD, then among
    // the candidates with that SAD the smallest (w*w - SIM) << 7 | d -- the same order.
    const int n = c - w + 2 < a.range ? c - w + 2 : a.range;  // candidates 0 .. n-1
    u16v sads[N];
    u16v sad_min = ~u16v{};
    SVP_UNROLL for (int i = 0; i < steps; ++i) {
      sads[i] = ws[i];
      // Not a candidate: SAD 0xFFFF, above any real one (<= 225 * 255).
      if (n < stride) sads[i] |= u16v(R.d[i] >= uint16_t(n));
      sad_min = vmin(sads[i], sad_min);
    }
    const uint16_t best_sad = hmin<kLanes>(sad_min);
    u16v low_min = ~u16v{};
    SVP_UNROLL for (int i = 0; i < steps; ++i) {
      const u16v low = R.low_base[i] - (wm[i] << 7);  // <= 225 << 7 | 127
      low_min = vmin(sads[i] == best_sad ? low : ~u16v{}, low_min);
    }
    a.out[c - R.r] = uint8_t(hmin<kLanes>(low_min) & 0x7F);
  }
}

template <int N, bool First>
void row_t(const Row& R, int c0, int c1, u16v* ws, u16v* wm) {
  const int w = R.w;
  if (c0 < 1 && c1 > 0) columns<N, First, 0>(R, 0, 1, ws, wm);
  if (c0 < w && c1 > 1) columns<N, First, 1>(R, c0 > 1 ? c0 : 1, c1 < w ? c1 : w, ws, wm);
  if (c1 > w) columns<N, First, 2>(R, c0 > w ? c0 : w, c1, ws, wm);
}

// The window sums live in locals for the columns of one call, in memory between calls.
template <int N>
void run_t(const StreamRow& a, int c0, int c1) {
  Row R{a, a.window, a.width, (a.window - 1) / 2, a.stride, a.row, int16_t(a.threshold), {}, {}};
  for (int i = 0; i < N; ++i)
    for (int k = 0; k < kLanes; ++k) {
      R.d[i][k] = uint16_t(i * kLanes + k);
      R.low_base[i][k] = uint16_t(a.window * a.window << 7 | (i * kLanes + k));
    }
  constexpr int steps = N;
  u16v ws[N], wm[N];
  SVP_UNROLL for (int i = 0; i < steps; ++i) {
    ws[i] = load<u16v>(a.win_sad + i * kLanes);
    wm[i] = load<u16v>(a.win_sim + i * kLanes);
  }
  if (a.row == a.window - 1) row_t<N, true>(R, c0, c1, ws, wm);
  else row_t<N, false>(R, c0, c1, ws, wm);
  SVP_UNROLL for (int i = 0; i < steps; ++i) {
    store(a.win_sad + i * kLanes, ws[i]);
    store(a.win_sim + i * kLanes, wm[i]);
  }
}

template <int... Steps>
void run_steps(std::integer_sequence<int, Steps...>, const StreamRow& a, int c0, int c1) {
  using Fn = void (*)(const StreamRow&, int, int);
  static constexpr Fn kBySteps[] = {&run_t<Steps + 1>...};
  kBySteps[a.stride / kLanes - 1](a, c0, c1);
}

void run(const StreamRow& a, int c0, int c1) { run_steps(std::make_integer_sequence<int, kMaxSteps>{}, a, c0, c1); }

}  // namespace

extern const StreamKernel kStreamKernel{SVP_STR(SVP_ISA), kLanes, run};

}  // namespace stereovp::golden::SVP_ISA
