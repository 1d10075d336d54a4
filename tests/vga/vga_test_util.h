#pragma once
// Helpers of the VGA tests: a source frame, its FIFO words, a producer that keeps the FIFO full
// (optionally pausing or stopping), and the expected monitor image for a slot -> word mapping.
#include <cstdint>
#include <functional>
#include <random>

#include <opencv2/core.hpp>

#include "fifo/async_fifo.h"

namespace stereovp::vga::testing {

using mem::AsyncFifo;
using mem::Clock;
using mem::ps_t;

inline cv::Mat random_frame(std::uint32_t seed) {
  cv::Mat m(480, 640, CV_8UC1);
  std::mt19937 rng(seed);
  for (int y = 0; y < m.rows; ++y)
    for (int x = 0; x < m.cols; ++x) m.at<std::uint8_t>(y, x) = static_cast<std::uint8_t>(rng());
  return m;
}

// Word n of the stream: word n % 76800 of the frame, pixel x at byte x % 4 (written here by hand,
// independently of the model).
inline std::uint32_t frame_word(const cv::Mat& img, std::uint64_t n) {
  const std::uint64_t r = n % 76800;
  const int y = static_cast<int>(r / 160), x = static_cast<int>(r % 160) * 4;
  const std::uint8_t* p = img.ptr<std::uint8_t>(y) + x;
  return std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8 | std::uint32_t(p[2]) << 16 | std::uint32_t(p[3]) << 24;
}

// The memory-controller side, simplified: at every write-clock edge it writes the next word if
// the FIFO is not full, unless paused at that time or out of words.
struct KeepFullProducer {
  AsyncFifo& fifo;
  std::function<std::uint32_t(std::uint64_t)> word;
  std::uint64_t limit = ~0ULL;  // total words to write
  std::uint64_t k = 0;          // next write edge
  std::uint64_t n = 0;          // words written

  void run_until(ps_t t_end, const std::function<bool(ps_t)>& paused = {}) {
    const Clock& c = fifo.clock(AsyncFifo::kWrite);
    for (; c.edge(k) < t_end; ++k) {
      if (n >= limit) {
        k = c.at_or_after(t_end);
        break;
      }
      if (paused && paused(c.edge(k))) continue;
      if (!fifo.wfull_after(static_cast<std::int64_t>(k) - 1)) {
        if (!fifo.write_edge(k, word(n))) throw std::logic_error("producer: write refused although not full");
        ++n;
      }
    }
  }
};

// Expected monitor image (gray display): slot s of frame f (s = l * 160 + w) shows word
// src(f * 76800 + s) or magenta when src returns a negative value.
inline cv::Mat expected_gray_frame(const cv::Mat& img, std::uint64_t f,
                                   const std::function<std::int64_t(std::uint64_t slot)>& src) {
  cv::Mat out(480, 640, CV_8UC3);
  for (std::uint64_t s = 0; s < 76800; ++s) {
    const std::int64_t w = src(f * 76800 + s);
    const int y = static_cast<int>(s / 160), x0 = static_cast<int>(s % 160) * 4;
    for (int b = 0; b < 4; ++b) {
      cv::Vec3b& o = out.at<cv::Vec3b>(y, x0 + b);
      if (w < 0) {
        o = cv::Vec3b(255, 0, 255);
      } else {
        const std::uint8_t v = static_cast<std::uint8_t>(frame_word(img, static_cast<std::uint64_t>(w)) >> (8 * b));
        o = cv::Vec3b(v, v, v);
      }
    }
  }
  return out;
}

inline std::uint64_t count_diff(const cv::Mat& a, const cv::Mat& b) {
  if (a.size() != b.size() || a.type() != b.type()) return ~0ULL;
  cv::Mat d;
  cv::absdiff(a, b, d);
  return static_cast<std::uint64_t>(cv::countNonZero(d.reshape(1)));
}

}  // namespace stereovp::vga::testing
