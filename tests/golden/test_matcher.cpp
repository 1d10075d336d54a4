// The golden matcher against the literal spec (naive_matcher.h): random images over the whole
// parameter space, tiny and odd sizes, the streaming interface, and the shared Middlebury pairs.
#include <gtest/gtest.h>

#include <random>

#include "golden/errors.h"
#include "golden/matcher.h"
#include "golden/pixel_stream_matcher.h"
#include "naive_matcher.h"
#include "test_images.h"

using namespace stereovp;
using stereovp::testing::GrayPair;

namespace {

void expect_same(const std::vector<uint8_t>& want, const std::vector<uint8_t>& got, int W, const std::string& what) {
  ASSERT_EQ(want.size(), got.size()) << what;
  size_t mismatches = 0, first = 0;
  for (size_t i = 0; i < want.size(); ++i)
    if (want[i] != got[i] && mismatches++ == 0) first = i;
  EXPECT_EQ(mismatches, 0u) << what << ": first mismatch at (" << first % size_t(W) << "," << first / size_t(W)
                            << ") want " << int(want[first]) << " got " << int(got[first]);
}

struct SweepCase {
  int window, range, threshold;
};

class MatcherSweep : public ::testing::TestWithParam<SweepCase> {};

TEST_P(MatcherSweep, AgreesWithNaiveOnRandomImages) {
  const SweepCase c = GetParam();
  std::mt19937 rng(uint32_t(c.window * 1000003 + c.range * 101 + c.threshold));
  // Sizes: exactly the window, odd, not multiples of 4 or 16, narrower and wider than D.
  const std::vector<std::pair<int, int>> sizes{{c.window, c.window},         {c.window + 1, c.window + 2},
                                               {37, std::max(c.window, 5)},  {61, 23},
                                               {c.range + c.window + 3, 11}, {133, 17}};
  for (const auto& [W, H] : sizes) {
    if (W < c.window || H < c.window) continue;
    for (bool smooth : {false, true}) {
      const GrayPair p = stereovp::testing::random_pair(rng, W, H, c.range, smooth);
      const auto want = stereovp::testing::naive_match(p.left, p.right, W, H, c.window, c.range, c.threshold);
      for (const auto& kernel : golden::SadMatcher::available_kernels()) {
        golden::SadMatcher::select_kernel(kernel);
        const auto got = golden::match(p.left, p.right, W, H, golden::MatchParams{c.window, c.range, c.threshold});
        expect_same(want, got, W,
                    kernel + " w=" + std::to_string(c.window) + " D=" + std::to_string(c.range) + " T=" +
                        std::to_string(c.threshold) + " " + std::to_string(W) + "x" + std::to_string(H) +
                        (smooth ? " smooth" : " noisy"));
      }
      golden::SadMatcher::select_kernel(golden::SadMatcher::available_kernels().back());
    }
  }
}

std::vector<SweepCase> sweep_cases() {
  std::vector<SweepCase> v;
  for (int w : {1, 3, 5, 7})
    for (int d : {1, 16, 32, 64, 128})
      for (int t : {0, 10, 255}) v.push_back({w, d, t});
  // Windows without a specialisation (running sums) and beyond 16-bit sums (32-bit lanes).
  for (int w : {9, 15, 17, 21}) v.push_back({w, 32, 10});
  return v;
}

INSTANTIATE_TEST_SUITE_P(AllParameters, MatcherSweep, ::testing::ValuesIn(sweep_cases()),
                         [](const ::testing::TestParamInfo<SweepCase>& i) {
                           return "w" + std::to_string(i.param.window) + "_D" + std::to_string(i.param.range) +
                                  "_T" + std::to_string(i.param.threshold);
                         });

TEST(Matcher, StreamingMatchesWholeFrameAndResets) {
  std::mt19937 rng(7);
  const int W = 70, H = 30;
  const golden::MatchParams params{5, 32, 10};
  golden::SadMatcher m(W, params);
  for (int frame = 0; frame < 2; ++frame) {
    const GrayPair p = stereovp::testing::random_pair(rng, W, H, 20, frame == 1);
    const auto want = golden::match(p.left, p.right, W, H, params);
    std::vector<uint8_t> got(size_t(W) * size_t(H), 0);
    m.reset();
    int produced = 0;
    for (int y = 0; y < H; ++y) {
      std::vector<uint8_t> row(size_t(W), 0xAA);
      const bool out = m.push(&p.left[size_t(y * W)], &p.right[size_t(y * W)], row.data());
      EXPECT_EQ(out, y >= 4) << "row " << y;
      if (out) {
        std::copy(row.begin(), row.end(), got.begin() + (y - 2) * W);
        ++produced;
      }
    }
    EXPECT_EQ(produced, H - 4);
    expect_same(want, got, W, "streaming frame " + std::to_string(frame));
  }
}

TEST(Matcher, RejectsBadParametersAndSizes) {
  std::vector<uint8_t> img(25, 0);
  EXPECT_THROW(golden::match(img, img, 5, 5, {4, 32, 10}), InputError);
  EXPECT_THROW(golden::match(img, img, 5, 5, {3, 0, 10}), InputError);
  EXPECT_THROW(golden::match(img, img, 5, 5, {3, 129, 10}), InputError);
  EXPECT_THROW(golden::match(img, img, 5, 5, {3, 32, 256}), InputError);
  EXPECT_THROW(golden::match(img, img, 5, 5, {3, 32, -1}), InputError);
  EXPECT_THROW(golden::match(img, img, 5, 5, {7, 32, 10}), InputError);  // smaller than the window
  EXPECT_THROW(golden::match(img, img, 4, 5, {3, 32, 10}), InputError);  // buffer size mismatch
  EXPECT_THROW(golden::arch_spec(0), InputError);
  EXPECT_THROW(golden::arch_spec(6), InputError);
  EXPECT_THROW(golden::SadMatcher::select_kernel("sse9"), InputError);
}

TEST(Matcher, ArchitectureTable) {
  EXPECT_EQ(golden::arch_spec(1).window, 3);
  EXPECT_EQ(golden::arch_spec(1).range, 32);
  EXPECT_EQ(golden::arch_spec(1).primary_line_buffer, golden::LineBuffer::Registers);
  EXPECT_EQ(golden::arch_spec(2).primary_line_buffer, golden::LineBuffer::Memory);
  EXPECT_EQ(golden::arch_spec(3).range, 64);
  EXPECT_FALSE(golden::arch_spec(3).data_reuse);
  EXPECT_TRUE(golden::arch_spec(4).data_reuse);
  EXPECT_EQ(golden::arch_spec(5).window, 5);
  EXPECT_EQ(golden::arch_spec(5).range, 64);
}

class MatcherMiddlebury : public ::testing::TestWithParam<std::string> {};

TEST_P(MatcherMiddlebury, AgreesWithNaive) {
  const GrayPair p = stereovp::testing::middlebury_pair(GetParam());
  for (int arch : {1, 3, 5}) {
    const golden::MatchParams params = golden::params_for_arch(arch);
    const auto want =
        stereovp::testing::naive_match(p.left, p.right, p.width, p.height, params.window, params.range, params.threshold);
    const auto got = golden::match(p.left, p.right, p.width, p.height, params);
    expect_same(want, got, p.width, GetParam() + " arch " + std::to_string(arch));
  }
}

INSTANTIATE_TEST_SUITE_P(SharedData, MatcherMiddlebury, ::testing::ValuesIn(stereovp::testing::middlebury_sets()),
                         [](const ::testing::TestParamInfo<std::string>& i) { return i.param; });

}  // namespace

namespace {

// The pixel-streaming form (the processing unit's fast core) against the row-major matcher.
TEST(PixelStreamMatcher, AgreesWithGoldenAndIsFinalAtPixelXPlusRYPlusR) {
  std::mt19937 rng(11);
  for (const auto& c : std::vector<std::tuple<int, int, int>>{{3, 32, 10}, {5, 64, 10}, {3, 64, 0}, {1, 16, 255},
                                                              {7, 16, 10}, {5, 128, 255},
                                                              // the widest window of the 31-bit select key, and past it
                                                              {15, 128, 10}, {17, 32, 255}}) {
    const auto [w, D, T] = c;
    for (const auto& [W, H] : std::vector<std::pair<int, int>>{{w, w}, {37, 9}, {70, 21}, {150, 12}}) {
      if (W < w || H < w) continue;
      for (bool smooth : {false, true}) {
        const GrayPair p = stereovp::testing::random_pair(rng, W, H, D, smooth);
        const golden::MatchParams params{w, D, T};
        const auto want = golden::match(p.left, p.right, W, H, params);
        golden::PixelStreamMatcher m(W, H, params);
        const int r = (w - 1) / 2;
        for (int y = 0; y < H; ++y)
          for (int x = 0; x < W; ++x) {
            m.push(p.left[size_t(y * W + x)], p.right[size_t(y * W + x)]);
            // Every pixel whose (x + r, y + r) is now in is final.
            if (x >= 2 * r && y >= 2 * r) {
              ASSERT_EQ(m.disparity(x - r, y - r), want[size_t((y - r) * W + x - r)])
                  << "w=" << w << " D=" << D << " " << W << "x" << H << " at " << x - r << "," << y - r;
            }
          }
        expect_same(want, m.output(), W, "stream w=" + std::to_string(w));
        m.reset();
        for (size_t i = 0; i < p.left.size(); ++i) m.push(p.left[i], p.right[i]);
        expect_same(want, m.output(), W, "stream after reset");
      }
    }
  }
}

// Every instruction-set variant of the streaming kernel against the literal spec: each
// architecture's window and range, thresholds at both ends, odd widths narrower and wider than D
// (a partial last vector of candidates), and a second frame after reset() so that stale lanes
// from the first frame cannot leak into the second.
TEST(PixelStreamMatcher, EveryKernelAgreesWithNaiveForEachArchitecture) {
  std::mt19937 rng(23);
  for (const auto& kernel : golden::SadMatcher::available_kernels()) {
    golden::SadMatcher::select_kernel(kernel);
    for (const auto& a : golden::kArchitectures)
      for (int T : {0, 10, 255})
        for (const auto& [W, H] : std::vector<std::pair<int, int>>{{a.window, a.window}, {37, 9}, {a.range + 7, 13}, {133, 11}}) {
          const golden::MatchParams params{a.window, a.range, T};
          golden::PixelStreamMatcher m(W, H, params);
          ASSERT_EQ(std::string(m.kernel_name()), kernel);
          for (bool smooth : {false, true}) {
            const GrayPair p = stereovp::testing::random_pair(rng, W, H, a.range, smooth);
            const auto want = stereovp::testing::naive_match(p.left, p.right, W, H, a.window, a.range, T);
            m.reset();
            for (size_t i = 0; i < p.left.size(); ++i) m.push(p.left[i], p.right[i]);
            expect_same(want, m.output(), W,
                        kernel + " arch " + std::to_string(a.id) + " T=" + std::to_string(T) + " " +
                            std::to_string(W) + "x" + std::to_string(H) + (smooth ? " smooth" : " noisy"));
          }
        }
  }
  golden::SadMatcher::select_kernel(golden::SadMatcher::available_kernels().back());
  const golden::PixelStreamMatcher wide(17, 17, golden::MatchParams{17, 32, 10});
  EXPECT_STREQ(wide.kernel_name(), "scalar");
}

// The batch form (push of n pixels: the processing unit's run-ahead batch) against the literal
// spec for every kernel, over the windows and ranges of the sweep above: random batch lengths
// (single pixels, runs within a row, runs across rows and whole frames), every pixel final as
// soon as its (x + r, y + r) is in, and a second frame after reset().
TEST(PixelStreamMatcher, BatchesOfAnyLengthAgreeWithNaiveForEveryKernel) {
  std::mt19937 rng(29);
  for (const auto& kernel : golden::SadMatcher::available_kernels()) {
    golden::SadMatcher::select_kernel(kernel);
    for (int w : {1, 3, 5, 7, 9, 15, 17})
      for (int D : {1, 16, 32, 64, 128}) {
        const int T = int(rng() % 3) == 0 ? 0 : (int(rng() % 2) ? 10 : 255);
        const int W = std::max(w, int(rng() % 90) + 5), H = std::max(w, int(rng() % 9) + 3);
        const golden::MatchParams params{w, D, T};
        golden::PixelStreamMatcher m(W, H, params);
        const int r = (w - 1) / 2;
        for (bool smooth : {false, true}) {
          const GrayPair p = stereovp::testing::random_pair(rng, W, H, D, smooth);
          const auto want = stereovp::testing::naive_match(p.left, p.right, W, H, w, D, T);
          const std::string what = kernel + " w=" + std::to_string(w) + " D=" + std::to_string(D) + " T=" +
                                   std::to_string(T) + " " + std::to_string(W) + "x" + std::to_string(H);
          m.reset();
          size_t i = 0;
          while (i < p.left.size()) {
            const size_t lengths[] = {1, 2, 3, size_t(rng() % 9) + 1, size_t(rng() % size_t(2 * W)) + 1,
                                      p.left.size()};
            const size_t n = std::min(p.left.size() - i, lengths[rng() % 6]);
            m.push(&p.left[i], &p.right[i], n);
            i += n;
            ASSERT_EQ(m.pushed(), i) << what;
            // The last pixel whose (x + r, y + r) is in is final.
            const int x = int((i - 1) % size_t(W)), y = int((i - 1) / size_t(W));
            if (x >= 2 * r && y >= 2 * r) {
              ASSERT_EQ(m.disparity(x - r, y - r), want[size_t((y - r) * W + x - r)])
                  << what << " at " << x - r << "," << y - r;
            }
          }
          m.push(&p.left[0], &p.right[0], 5);  // past the frame: ignored
          EXPECT_EQ(m.pushed(), p.left.size()) << what;
          expect_same(want, m.output(), W, what + (smooth ? " smooth" : " noisy"));
        }
      }
  }
  golden::SadMatcher::select_kernel(golden::SadMatcher::available_kernels().back());
}

TEST(PixelStreamMatcher, MiddleburyArch5) {
  const GrayPair p = stereovp::testing::middlebury_pair("cones");
  const auto params = golden::params_for_arch(5);
  golden::PixelStreamMatcher m(p.width, p.height, params);
  for (size_t i = 0; i < p.left.size(); ++i) m.push(p.left[i], p.right[i]);
  expect_same(golden::match(p.left, p.right, p.width, p.height, params), m.output(), p.width, "cones");
}

}  // namespace
