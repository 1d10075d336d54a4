#include "matcher.h"

#include <algorithm>
#include <cstring>
#include <string>

#include "errors.h"
#include "sad_kernel.h"

namespace stereovp::golden {

namespace {

enum class Isa { Generic, Avx2, Avx512 };

Isa detect_isa() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512vl")) return Isa::Avx512;
  if (__builtin_cpu_supports("avx2")) return Isa::Avx2;
#endif
  return Isa::Generic;
}

const Isa kBestIsa = detect_isa();
Isa kIsa = kBestIsa;  // chosen kernel; select_kernel() overrides it for tests and benchmarks

const char* isa_name(Isa i) {
  switch (i) {
    case Isa::Avx512: return "avx512";
    case Isa::Avx2: return "avx2";
    case Isa::Generic: break;
  }
  return "generic";
}

// A 16-bit window sum holds w*w*255 for w <= 15; wider windows need 32-bit lanes.
constexpr int kMaxWindow16 = 15;

}  // namespace

struct SadMatcher::Kernel {
  KernelGeometry geom{};
  std::vector<uint8_t> ring_left, ring_right;  // the last w input rows, slot = row % w
  std::vector<uint16_t> col16_sad, col16_sim, scratch16;
  std::vector<uint32_t> col32_sad, col32_sim, scratch32;
  bool wide = false;

  template <typename Acc>
  static KernelScratch<Acc> scratch(std::vector<Acc>& s, int width) {
    const std::size_t n = std::size_t(width);
    return {s.data(), s.data() + n, s.data() + 2 * n, s.data() + 3 * n, s.data() + 4 * n};
  }

  void clear() {
    std::fill(col16_sad.begin(), col16_sad.end(), 0);
    std::fill(col16_sim.begin(), col16_sim.end(), 0);
    std::fill(col32_sad.begin(), col32_sad.end(), 0);
    std::fill(col32_sim.begin(), col32_sim.end(), 0);
  }

  template <typename Acc>
  void update(const KernelRows& rows, Acc* cs, Acc* cm) {
    switch (kIsa) {
      case Isa::Avx512: return avx512::update_columns(rows, geom, cs, cm);
      case Isa::Avx2: return avx2::update_columns(rows, geom, cs, cm);
      case Isa::Generic: return generic::update_columns(rows, geom, cs, cm);
    }
  }

  template <typename Acc>
  void select(const Acc* cs, const Acc* cm, KernelScratch<Acc>& k, uint8_t* out) {
    switch (kIsa) {
      case Isa::Avx512: return avx512::select_row(geom, cs, cm, k, out);
      case Isa::Avx2: return avx2::select_row(geom, cs, cm, k, out);
      case Isa::Generic: return generic::select_row(geom, cs, cm, k, out);
    }
  }
};

SadMatcher::SadMatcher(int width, const MatchParams& params)
    : width_(width), params_(params), kernel_(std::make_unique<Kernel>()) {
  validate(params);
  if (width < params.window)
    throw InputError("image width " + std::to_string(width) + " is smaller than the " +
                     std::to_string(params.window) + "-pixel window");
  Kernel& k = *kernel_;
  k.geom = KernelGeometry{width, params.window, params.range, params.threshold, uint8_t(params.threshold),
                          std::size_t(width)};
  const std::size_t w = std::size_t(params.window);
  k.ring_left.assign(w * std::size_t(width), 0);
  k.ring_right.assign(w * std::size_t(width), 0);
  const std::size_t cols = std::size_t(params.range) * std::size_t(width);
  k.wide = params.window > kMaxWindow16;
  if (k.wide) {
    k.col32_sad.assign(cols, 0);
    k.col32_sim.assign(cols, 0);
    k.scratch32.assign(5 * std::size_t(width), 0);
  } else {
    k.col16_sad.assign(cols, 0);
    k.col16_sim.assign(cols, 0);
    k.scratch16.assign(5 * std::size_t(width), 0);
  }
}

SadMatcher::~SadMatcher() = default;

void SadMatcher::reset() {
  rows_pushed_ = 0;
  kernel_->clear();
}

bool SadMatcher::push(const uint8_t* left_row, const uint8_t* right_row, uint8_t* out_row) {
  Kernel& k = *kernel_;
  const int w = params_.window;
  const std::size_t slot = std::size_t(rows_pushed_ % w) * std::size_t(width_);
  uint8_t* lslot = k.ring_left.data() + slot;
  uint8_t* rslot = k.ring_right.data() + slot;
  const bool full = rows_pushed_ >= w;
  // The row leaving the window occupies the slot the new row goes to: subtract it first.
  if (full) {
    KernelRows rows{left_row, right_row, lslot, rslot};
    if (k.wide)
      k.update(rows, k.col32_sad.data(), k.col32_sim.data());
    else
      k.update(rows, k.col16_sad.data(), k.col16_sim.data());
  } else {
    KernelRows rows{left_row, right_row, nullptr, nullptr};
    if (k.wide)
      k.update(rows, k.col32_sad.data(), k.col32_sim.data());
    else
      k.update(rows, k.col16_sad.data(), k.col16_sim.data());
  }
  std::memcpy(lslot, left_row, std::size_t(width_));
  std::memcpy(rslot, right_row, std::size_t(width_));
  ++rows_pushed_;
  if (rows_pushed_ < w) return false;
  if (k.wide) {
    auto s = Kernel::scratch(k.scratch32, width_);
    k.select(k.col32_sad.data(), k.col32_sim.data(), s, out_row);
  } else {
    auto s = Kernel::scratch(k.scratch16, width_);
    k.select(k.col16_sad.data(), k.col16_sim.data(), s, out_row);
  }
  return true;
}

const char* SadMatcher::kernel_name() { return isa_name(kIsa); }

std::vector<std::string> SadMatcher::available_kernels() {
  std::vector<std::string> v{"generic"};
  if (kBestIsa == Isa::Avx2 || kBestIsa == Isa::Avx512) v.push_back("avx2");
  if (kBestIsa == Isa::Avx512) v.push_back("avx512");
  return v;
}

void SadMatcher::select_kernel(const std::string& name) {
  for (Isa i : {Isa::Generic, Isa::Avx2, Isa::Avx512}) {
    if (name != isa_name(i)) continue;
    const auto avail = available_kernels();
    if (std::find(avail.begin(), avail.end(), name) == avail.end())
      throw InputError("kernel '" + name + "' is not supported by this CPU");
    kIsa = i;
    return;
  }
  throw InputError("unknown kernel '" + name + "' (expected generic, avx2 or avx512)");
}

void match(const uint8_t* left, const uint8_t* right, int width, int height, std::ptrdiff_t stride,
           const MatchParams& params, uint8_t* out, std::ptrdiff_t out_stride) {
  validate(params);
  if (width < params.window || height < params.window)
    throw InputError("image " + std::to_string(width) + "x" + std::to_string(height) + " is smaller than the " +
                     std::to_string(params.window) + "x" + std::to_string(params.window) + " window");
  const int r = (params.window - 1) / 2;
  SadMatcher m(width, params);
  for (int y = 0; y < r; ++y) std::memset(out + y * out_stride, 0, std::size_t(width));
  for (int y = height - r; y < height; ++y) std::memset(out + y * out_stride, 0, std::size_t(width));
  for (int y = 0; y < height; ++y) {
    // Push y completes output row y - r once the window holds w rows.
    uint8_t* dst = y >= params.window - 1 ? out + (y - r) * out_stride : nullptr;
    m.push(left + y * stride, right + y * stride, dst);
  }
}

std::vector<uint8_t> match(const std::vector<uint8_t>& left, const std::vector<uint8_t>& right, int width,
                           int height, const MatchParams& params) {
  const std::size_t n = std::size_t(width) * std::size_t(height);
  if (left.size() != n || right.size() != n)
    throw InputError("image buffers do not hold " + std::to_string(width) + "x" + std::to_string(height) + " pixels");
  std::vector<uint8_t> out(n, 0);
  match(left.data(), right.data(), width, height, width, params, out.data(), width);
  return out;
}

}  // namespace stereovp::golden
