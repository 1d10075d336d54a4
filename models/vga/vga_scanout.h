#pragma once
// The VGA controller's consumer side of its read-port FIFO (docs/vga.md). Plain C++, no SystemC.
//
// VgaScanout *is* the FIFO's read-side schedule (mem::SideSchedule, rigid: hold() == false):
//   - read requests only in active video, one per 32-bit word = 4 pixels (pixel x at byte x % 4,
//     little-endian), word w of active line l requested at pixel-clock edge edge(f, l, 4w), the
//     edge that starts the word's first pixel; the FWFT head presented before that edge is the
//     word latched for pixels 4w..4w+3 (accepted iff the FIFO was not empty after the edge before);
//   - the requests are revealed a line at a time: next_request() answers from the closed form up
//     to the declared horizon and kNotYetKnown beyond it; declare_until(t) moves the horizon to
//     the end of the line that holds time t (the SystemC wrapper, or the platform, pulls it);
//   - each outcome is placed in the frame being scanned; a refused request (underflow) leaves its
//     4 pixels showing magenta and is counted with its position; nothing is dropped silently;
//   - the monitor image of a frame is rendered from the raw bytes: disparity (d * 255 / (D - 1)),
//     left or right gray as is, optionally through COLORMAP_JET; PNGs for the frames asked for.
#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>
#include <opencv2/core.hpp>

#include "trace/probe.h"
#include "fifo/async_fifo.h"
#include "fifo/schedule.h"
#include "vga/vga_timing.h"

namespace stereovp::vga {

enum class DisplayMode { kDisparity, kLeft, kRight };
// "disparity", "left", "right"; anything else is an InputError naming the accepted values.
DisplayMode parse_display_mode(const std::string& s);
std::string to_string(DisplayMode m);

struct ScanoutConfig {
  TimingConfig timing;
  DisplayMode mode = DisplayMode::kDisparity;
  unsigned num_disparities = 64;  // D (2..256): disparity d is shown as saturate(d * 255 / (D - 1))
  bool false_colour = false;      // apply cv::COLORMAP_JET to the 8-bit displayed value (any mode)
  std::uint64_t frames = 0;       // frames to scan out; 0 = unbounded. The schedule ends after them.
  std::set<std::uint64_t> capture_frames;  // frames whose monitor image is kept / written
  // If non-empty: each captured frame is written at its completion to this printf pattern with one
  // integer conversion (e.g. "out/vga_%04d.png"), by golden::write_image_deferred (in the background
  // while a golden::ScopedImageWriter is installed); otherwise write_png() writes on request.
  std::string png_pattern;
  bool retain_captures = true;    // keep captured images in memory (capture(), write_png())
  std::size_t max_underflow_positions = 256;  // length of the bounded list of underflow positions
};

struct UnderflowPos {
  std::uint64_t frame = 0;
  unsigned line = 0, pixel = 0;  // first pixel of the lost word (pixel = 4w)
  std::uint64_t edge = 0;        // pixel-clock edge of the refused request
  ps_t time_ps = 0;
  bool operator==(const UnderflowPos& o) const {
    return frame == o.frame && line == o.line && pixel == o.pixel && edge == o.edge && time_ps == o.time_ps;
  }
};

struct ScanoutStats {
  std::uint64_t frames_shown = 0;       // frames whose every read outcome is known
  std::uint64_t words_requested = 0;    // read requests with a known outcome
  std::uint64_t words_read = 0;         // accepted
  std::uint64_t underflows = 0;         // refused (each = 4 pixels shown in the underflow colour)
  std::uint64_t frames_with_underflow = 0;
  std::optional<UnderflowPos> first_underflow, last_underflow;
  std::vector<UnderflowPos> underflow_positions;  // the first max_underflow_positions
  std::uint64_t underflow_positions_dropped = 0;  // underflows beyond the bounded list
  std::vector<std::pair<std::uint64_t, std::uint64_t>> underflow_frames;  // (frame, count), bounded likewise
  std::uint64_t disparity_out_of_range = 0;  // disparity pixels >= D (shown saturated)
  std::uint64_t pngs_written = 0;
  nlohmann::json to_json() const;
};

class VgaScanout : public mem::SideSchedule {
 public:
  // BGR colour of the pixels of an underflowed word: magenta, a colour neither gray nor JET makes.
  static constexpr std::uint8_t kUnderflowB = 255, kUnderflowG = 0, kUnderflowR = 255;

  // Throws InputError on a bad configuration (zero clock, D outside 2..256, bad png pattern).
  explicit VgaScanout(const ScanoutConfig& cfg = {});

  const ScanoutConfig& config() const { return cfg_; }
  const VgaTiming& timing() const { return timing_; }

  // Attach this scanout as the read side of `fifo`; InputError if the FIFO's read clock is not
  // this pixel clock (frequency and phase).
  void attach_to(mem::AsyncFifo& fifo);

  // --- declaration of the read schedule (the horizon only grows) ---
  // Declare every request at an edge at or before time t, rounded up to the end of that line.
  void declare_until(ps_t t);
  // Declare through the last edge of (absolute) line n = f * 525 + l.
  void declare_through_line(std::uint64_t n);
  // Declare everything (the whole stream is then known to the FIFO).
  void declare_all();
  bool declared() const { return declared_; }
  std::uint64_t declared_edge() const { return declared_ ? horizon_ : 0; }
  // End the stream after n frames (frames 0..n-1). logic_error if a request of frame n or later
  // has already been declared, or n exceeds an earlier limit.
  void end_after_frames(std::uint64_t n);

  // --- mem::SideSchedule ---
  std::uint64_t next_request(std::uint64_t e) override;
  std::uint64_t horizon() const override;
  void outcome(std::uint64_t seq, std::uint64_t edge, bool accepted, std::uint32_t word) override;
  bool hold() const override { return false; }

  // --- results ---
  // Every frame of a bounded stream is complete.
  bool done() const { return cfg_.frames != 0 && stats_.frames_shown == cfg_.frames; }
  std::uint64_t frames_shown() const { return stats_.frames_shown; }
  // Time after which every outcome of frame f can be known (just after its last read edge).
  ps_t frame_complete_time(std::uint64_t f) const { return timing_.clock().edge(timing_.last_word_edge(f)) + 1; }
  // Raw bytes (CV_8UC1 480x640) and lost-pixel mask (255 = underflow) of the last completed frame;
  // empty before the first. Underflowed words hold 0 in the raw image.
  const cv::Mat& last_raw() const { return last_raw_; }
  const cv::Mat& last_lost() const { return last_lost_; }
  std::optional<std::uint64_t> last_frame_index() const { return last_index_; }
  // What the monitor shows (CV_8UC3 BGR 480x640) for a raw frame and its lost mask.
  cv::Mat render(const cv::Mat& raw, const cv::Mat& lost) const;
  cv::Mat last_frame() const;  // render of the last completed frame (empty before the first)
  bool has_capture(std::uint64_t f) const { return captures_.count(f) != 0; }
  const cv::Mat& capture(std::uint64_t f) const;  // std::out_of_range if not captured
  // Write the monitor image of frame f as PNG (any OpenCV-writable extension): a retained capture,
  // or the last completed frame. InputError if neither (the frame was not asked for).
  void write_png(const std::string& path, std::uint64_t f);
  // Called once per completed frame, after its capture is taken (the SystemC wrapper notifies).
  // Trace (docs/observability.md): each underflow is reported; null = off.
  void set_probe(trace::VgaProbe* p) { probe_ = p; }
  void set_frame_callback(std::function<void(std::uint64_t frame)> cb) { on_frame_ = std::move(cb); }

  const ScanoutStats& stats() const { return stats_; }
  // Configuration, timing figures and stats in one object (the platform's stats.json "vga" entry).
  nlohmann::json to_json() const;

  // Run-time display control (the VGA registers): mode, false colour and the video enable
  // (disabled: the monitor shows black, the scan-out still reads). The selector, if set, is asked
  // once per completed frame before its image is rendered, for the setting at the frame's first
  // pixel (VgaRegs; the RTL samples there too: docs/vga.md, "When a display setting takes effect").
  struct FrameDisplay {
    DisplayMode mode;
    bool false_colour, enable;
  };
  void set_display(DisplayMode mode, bool false_colour, bool enable);
  void set_display_selector(std::function<FrameDisplay(std::uint64_t frame)> f) { display_selector_ = std::move(f); }

  // The 8-bit display value of raw byte v in the configured mode (before false colour).
  std::uint8_t display_value(std::uint8_t v) const { return value_lut_[v]; }

 private:
  void finish_frame();
  // The rare branches of outcome(), kept out of line.
  [[noreturn, gnu::noinline, gnu::cold]] void throw_unexpected_edge(std::uint64_t edge) const;
  [[gnu::noinline]] void start_frame();                                      // reset raw_/lost_ for word 0
  [[gnu::noinline]] void record_underflow(std::uint8_t* p, std::uint64_t edge);  // p: the word's raw bytes
  void set_frames(std::uint64_t n);  // cfg_.frames and the two edges that follow from it
  std::string png_path(std::uint64_t f) const;

  ScanoutConfig cfg_;
  VgaTiming timing_;
  bool declared_ = false;
  std::uint64_t horizon_ = 0;       // last declared edge
  std::uint64_t next_slot_ = 0;     // word slot of the next outcome (f * 76800 + l * 160 + w)
  unsigned slot_line_ = 0, slot_word_ = 0;  // its line l and word w
  std::uint64_t slot_edge_ = 0;     // its read edge, timing_.slot_edge(next_slot_)
  // With cfg_.frames != 0 (asked at every request): edge(frames, 0, 0), last_word_edge(frames - 1).
  std::uint64_t end_edge_ = 0, last_read_edge_ = 0;
  std::uint64_t frame_underflows_ = 0;
  trace::VgaProbe* probe_ = nullptr;
  cv::Mat raw_, lost_;              // frame being scanned
  std::uint8_t* raw_word_ = nullptr;  // raw_ bytes of the next outcome's word (set at each frame start)
  cv::Mat last_raw_, last_lost_;    // last completed frame
  std::optional<std::uint64_t> last_index_;
  std::map<std::uint64_t, cv::Mat> captures_;
  void build_luts();
  std::function<FrameDisplay(std::uint64_t)> display_selector_;
  bool enabled_ = true;
  std::uint8_t value_lut_[256];
  std::uint8_t out_of_range_lut_[256];  // 1 where a raw byte counts as disparity >= D in this mode
  std::array<std::uint8_t, 4> colour_lut_[256];  // B, G, R of each display value, and a pad byte
  ScanoutStats stats_;
  std::function<void(std::uint64_t)> on_frame_;
};

}  // namespace stereovp::vga
