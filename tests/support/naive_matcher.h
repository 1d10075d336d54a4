#pragma once
// The matching spec written out literally (docs/algorithm.md §Specification), with no
// optimisation at all: the reference the golden matcher and the RTL are checked against.
#include <cstdint>
#include <cstdlib>
#include <vector>

namespace stereovp::testing {

inline std::vector<uint8_t> naive_match(const std::vector<uint8_t>& L, const std::vector<uint8_t>& R, int W, int H,
                                        int window, int range, int threshold) {
  std::vector<uint8_t> out(size_t(W) * size_t(H), 0);
  const int r = (window - 1) / 2;
  for (int y = r; y < H - r; ++y) {
    for (int x = r; x < W - r; ++x) {
      long best_sad = -1, best_sim = -1;
      int best_d = 0;
      const int dmax = std::min(range - 1, x - r);
      for (int d = 0; d <= dmax; ++d) {
        long sad = 0, sim = 0;
        for (int i = -r; i <= r; ++i)
          for (int j = -r; j <= r; ++j) {
            const int diff = std::abs(int(L[size_t(y + i) * size_t(W) + size_t(x + j)]) -
                                      int(R[size_t(y + i) * size_t(W) + size_t(x + j - d)]));
            sad += diff;
            sim += diff < threshold ? 1 : 0;
          }
        if (best_sad < 0 || sad < best_sad || (sad == best_sad && sim > best_sim)) {
          best_sad = sad;
          best_sim = sim;
          best_d = d;
        }
      }
      out[size_t(y) * size_t(W) + size_t(x)] = uint8_t(best_d);
    }
  }
  return out;
}

}  // namespace stereovp::testing
