#include "vga/vga_scanout.h"

#include <algorithm>
#include <cstring>
#include <cstdio>
#include <stdexcept>
#include <utility>

#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include "golden/errors.h"
#include "golden/image_io.h"
#include "golden/image_writer.h"

namespace stereovp::vga {

namespace {

constexpr unsigned kW = VgaTiming::kHActive, kH = VgaTiming::kVActive;
// outcome() stores a word's 4 pixels with one memcpy: byte b of the word must land at pixel x + b.
static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "vga: outcome() assumes a little-endian host");

// Checks a printf pattern with exactly one integer conversion (%d, %05d, %u, %i; "%%" is a literal)
// and rewrites that conversion for an unsigned long long argument.
std::string checked_png_pattern(const std::string& p) {
  std::string out;
  int conversions = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p[i] != '%') {
      out += p[i];
      continue;
    }
    if (i + 1 < p.size() && p[i + 1] == '%') {
      out += "%%";
      ++i;
      continue;
    }
    std::size_t j = i + 1;
    while (j < p.size() && (p[j] == '0' || p[j] == '-' || p[j] == '+' || p[j] == ' ')) ++j;
    while (j < p.size() && p[j] >= '0' && p[j] <= '9') ++j;
    if (j >= p.size() || (p[j] != 'd' && p[j] != 'u' && p[j] != 'i'))
      throw InputError("vga: png pattern '" + p + "' may hold only one integer conversion such as %04d");
    out += p.substr(i, j - i) + "llu";
    ++conversions;
    i = j;
  }
  if (conversions != 1)
    throw InputError("vga: png pattern '" + p + "' needs exactly one integer conversion such as %04d (has " +
                     std::to_string(conversions) + ")");
  return out;
}

nlohmann::json pos_json(const UnderflowPos& u) {
  return {{"frame", u.frame}, {"line", u.line}, {"pixel", u.pixel}, {"edge", u.edge}, {"time_ps", u.time_ps}};
}

}  // namespace

DisplayMode parse_display_mode(const std::string& s) {
  if (s == "disparity") return DisplayMode::kDisparity;
  if (s == "left") return DisplayMode::kLeft;
  if (s == "right") return DisplayMode::kRight;
  throw InputError("vga: unknown display mode '" + s + "' (expected disparity, left or right)");
}

std::string to_string(DisplayMode m) {
  switch (m) {
    case DisplayMode::kDisparity: return "disparity";
    case DisplayMode::kLeft: return "left";
    case DisplayMode::kRight: return "right";
  }
  return "?";
}

nlohmann::json ScanoutStats::to_json() const {
  nlohmann::json j;
  j["frames_shown"] = frames_shown;
  j["words_requested"] = words_requested;
  j["words_read"] = words_read;
  j["underflows"] = underflows;
  j["underflow_pixels"] = underflows * VgaTiming::kPixelsPerWord;
  j["frames_with_underflow"] = frames_with_underflow;
  j["first_underflow"] = first_underflow ? pos_json(*first_underflow) : nlohmann::json(nullptr);
  j["last_underflow"] = last_underflow ? pos_json(*last_underflow) : nlohmann::json(nullptr);
  nlohmann::json list = nlohmann::json::array();
  for (const auto& u : underflow_positions) list.push_back(pos_json(u));
  j["underflow_positions"] = std::move(list);
  j["underflow_positions_dropped"] = underflow_positions_dropped;
  nlohmann::json frames = nlohmann::json::array();
  for (const auto& [f, n] : underflow_frames) frames.push_back({{"frame", f}, {"underflows", n}});
  j["underflow_frames"] = std::move(frames);
  j["disparity_out_of_range"] = disparity_out_of_range;
  j["pngs_written"] = pngs_written;
  return j;
}

VgaScanout::VgaScanout(const ScanoutConfig& cfg) : cfg_(cfg), timing_(cfg.timing), slot_edge_(timing_.slot_edge(0)) {
  switch (cfg_.mode) {
    case DisplayMode::kDisparity:
    case DisplayMode::kLeft:
    case DisplayMode::kRight: break;
    default: throw InputError("vga: unknown display mode " + std::to_string(static_cast<int>(cfg_.mode)));
  }
  if (cfg_.mode == DisplayMode::kDisparity && (cfg_.num_disparities < 2 || cfg_.num_disparities > 256))
    throw InputError("vga: number of disparities D = " + std::to_string(cfg_.num_disparities) +
                     " out of range (2..256; the display scales d by 255/(D-1))");
  if (!cfg_.png_pattern.empty()) cfg_.png_pattern = checked_png_pattern(cfg_.png_pattern);
  set_frames(cfg_.frames);
  build_luts();
}

void VgaScanout::set_display(DisplayMode mode, bool false_colour, bool enable) {
  if (mode == cfg_.mode && false_colour == cfg_.false_colour && enable == enabled_) return;
  cfg_.mode = mode;
  cfg_.false_colour = false_colour;
  enabled_ = enable;
  build_luts();
}

void VgaScanout::build_luts() {
  for (unsigned v = 0; v < 256; ++v)
    out_of_range_lut_[v] = cfg_.mode == DisplayMode::kDisparity && v >= cfg_.num_disparities;
  for (unsigned v = 0; v < 256; ++v)
    value_lut_[v] = cfg_.mode == DisplayMode::kDisparity
                        ? cv::saturate_cast<std::uint8_t>(double(v) * 255.0 / double(cfg_.num_disparities - 1))
                        : static_cast<std::uint8_t>(v);
  cv::Mat values(1, 256, CV_8UC1, value_lut_);
  cv::Mat colours;
  if (cfg_.false_colour)
    cv::applyColorMap(values, colours, cv::COLORMAP_JET);
  else
    cv::cvtColor(values, colours, cv::COLOR_GRAY2BGR);
  for (int v = 0; v < 256; ++v) {
    const cv::Vec3b c = enabled_ ? colours.at<cv::Vec3b>(0, v) : cv::Vec3b(0, 0, 0);
    colour_lut_[v] = {c[0], c[1], c[2], 0};
  }
}

void VgaScanout::attach_to(mem::AsyncFifo& fifo) {
  const timing::Clock& rc = fifo.clock(mem::AsyncFifo::kRead);
  if (rc.hz != timing_.clock().hz || rc.phase_ps != timing_.clock().phase_ps)
    throw InputError("vga: FIFO '" + fifo.config().name + "' read clock (" + std::to_string(rc.hz) + " Hz, phase " +
                     std::to_string(rc.phase_ps) + " ps) is not the pixel clock (" +
                     std::to_string(timing_.clock().hz) + " Hz, phase " + std::to_string(timing_.clock().phase_ps) +
                     " ps)");
  fifo.attach(mem::AsyncFifo::kRead, this);
}

// --- declaration ---

void VgaScanout::declare_until(ps_t t) {
  const std::uint64_t k = timing_.clock().at_or_after(t);  // every edge at or before t is <= k
  const std::uint64_t s = cfg_.timing.start_edge;
  if (k < s) {
    if (!declared_ || horizon_ < k) horizon_ = k;  // no request before the first frame
    declared_ = true;
    return;
  }
  declare_through_line((k - s) / VgaTiming::kHTotal);
}

void VgaScanout::declare_through_line(std::uint64_t n) {
  const std::uint64_t e = cfg_.timing.start_edge + (n + 1) * VgaTiming::kHTotal - 1;
  if (!declared_ || horizon_ < e) horizon_ = e;
  declared_ = true;
}

void VgaScanout::declare_all() {
  declared_ = true;
  horizon_ = timing::kNever;
}

void VgaScanout::end_after_frames(std::uint64_t n) {
  if (n == 0) throw std::logic_error("vga: end_after_frames(0): a stream ends after at least one frame");
  if (cfg_.frames != 0 && n > cfg_.frames)
    throw std::logic_error("vga: end_after_frames(" + std::to_string(n) + ") extends a stream already limited to " +
                           std::to_string(cfg_.frames) + " frames");
  if (declared_ && horizon_ >= timing_.edge(n, 0, 0))
    throw std::logic_error("vga: end_after_frames(" + std::to_string(n) +
                           "): requests of that frame are already declared to the FIFO");
  set_frames(n);
}

void VgaScanout::set_frames(std::uint64_t n) {
  cfg_.frames = n;
  if (n == 0) return;
  end_edge_ = timing_.edge(n, 0, 0);
  last_read_edge_ = timing_.last_word_edge(n - 1);
}

// --- SideSchedule ---

std::uint64_t VgaScanout::next_request(std::uint64_t e) {
  const std::uint64_t c = timing_.next_word_edge(e);
  if (cfg_.frames != 0 && c >= end_edge_) return timing::kNever;
  if (!declared_ || c > horizon_) return mem::kNotYetKnown;
  return c;
}

std::uint64_t VgaScanout::horizon() const {
  if (!declared_) return 0;
  if (horizon_ == timing::kNever) return timing::kNever;
  if (cfg_.frames != 0 && horizon_ >= last_read_edge_) return timing::kNever;
  return horizon_;
}

void VgaScanout::throw_unexpected_edge(std::uint64_t edge) const {
  throw std::logic_error("vga: read outcome at edge " + std::to_string(edge) + ", expected the request at edge " +
                         std::to_string(timing_.slot_edge(next_slot_)) + " (word slot " + std::to_string(next_slot_) +
                         ")");
}

void VgaScanout::start_frame() {
  if (raw_.empty()) {
    raw_.create(kH, kW, CV_8UC1);
    lost_.create(kH, kW, CV_8UC1);
  }
  lost_.setTo(0);
  frame_underflows_ = 0;
  raw_word_ = raw_.data;  // continuous 480x640: the words of a frame are consecutive 4-byte groups
}

void VgaScanout::record_underflow(std::uint8_t* p, std::uint64_t edge) {
  const unsigned l = slot_line_, x = slot_word_ * VgaTiming::kPixelsPerWord;
  std::fill(p, p + VgaTiming::kPixelsPerWord, 0);
  std::uint8_t* m = lost_.data + (p - raw_.data);
  std::fill(m, m + VgaTiming::kPixelsPerWord, 255);
  const UnderflowPos u{next_slot_ / VgaTiming::kWordsPerFrame, l, x, edge, timing_.clock().edge(edge)};
  if (stats_.underflows++ == 0) stats_.first_underflow = u;
  stats_.last_underflow = u;
  if (stats_.underflow_positions.size() < cfg_.max_underflow_positions)
    stats_.underflow_positions.push_back(u);
  else
    ++stats_.underflow_positions_dropped;
  ++frame_underflows_;
  if (probe_) probe_->underflow(u.frame, u.pixel, u.line, u.time_ps);
}

void VgaScanout::outcome(std::uint64_t /*seq*/, std::uint64_t edge, bool accepted, std::uint32_t word) {
  // The slot's frame, line and word advance with it (slot_edge() and the divisions only on error).
  // The rare paths (wrong edge, frame start, underflow) are out of line: the common one, a word
  // delivered in active video, then needs no stack frame.
  if (edge != slot_edge_) throw_unexpected_edge(edge);
  if (slot_line_ == 0 && slot_word_ == 0) start_frame();
  std::uint8_t* p = raw_word_;
  raw_word_ += VgaTiming::kPixelsPerWord;
  ++stats_.words_requested;
  if (accepted) {
    ++stats_.words_read;
    // Pixel x + b at byte b (little-endian word, little-endian host): one 4-byte store.
    std::memcpy(p, &word, VgaTiming::kPixelsPerWord);
    stats_.disparity_out_of_range += out_of_range_lut_[p[0]] + out_of_range_lut_[p[1]] +
                                     out_of_range_lut_[p[2]] + out_of_range_lut_[p[3]];
  } else {
    record_underflow(p, edge);
  }
  ++next_slot_;
  slot_edge_ += VgaTiming::kPixelsPerWord;
  if (++slot_word_ < VgaTiming::kWordsPerLine) return;
  slot_word_ = 0;
  slot_edge_ += VgaTiming::kHTotal - VgaTiming::kHActive;  // the rest of the line: blanking
  if (++slot_line_ < VgaTiming::kVActive) return;
  slot_line_ = 0;
  slot_edge_ += std::uint64_t(VgaTiming::kVTotal - VgaTiming::kVActive) * VgaTiming::kHTotal;  // vertical blanking
  finish_frame();
}

// --- results ---

void VgaScanout::finish_frame() {
  const std::uint64_t f = next_slot_ / VgaTiming::kWordsPerFrame - 1;
  ++stats_.frames_shown;
  if (frame_underflows_ != 0) {
    ++stats_.frames_with_underflow;
    if (stats_.underflow_frames.size() < cfg_.max_underflow_positions)
      stats_.underflow_frames.emplace_back(f, frame_underflows_);
  }
  cv::swap(raw_, last_raw_);
  cv::swap(lost_, last_lost_);
  last_index_ = f;
  if (display_selector_) {
    const FrameDisplay d = display_selector_(f);
    set_display(d.mode, d.false_colour, d.enable);
  }
  if (cfg_.capture_frames.count(f)) {
    cv::Mat img = render(last_raw_, last_lost_);
    if (!cfg_.png_pattern.empty()) {
      // Through the run's background writer if one is installed (golden/image_writer.h): it gets
      // its own copy, or this image itself when nothing here keeps it.
      golden::write_image_deferred(png_path(f), cfg_.retain_captures ? img.clone() : std::move(img));
      ++stats_.pngs_written;
    }
    if (cfg_.retain_captures) captures_[f] = std::move(img);
  }
  if (on_frame_) on_frame_(f);
}

std::string VgaScanout::png_path(std::uint64_t f) const {
  const int n = std::snprintf(nullptr, 0, cfg_.png_pattern.c_str(), static_cast<unsigned long long>(f));
  std::string s(static_cast<std::size_t>(std::max(n, 0)) + 1, '\0');
  std::snprintf(s.data(), s.size(), cfg_.png_pattern.c_str(), static_cast<unsigned long long>(f));
  s.resize(static_cast<std::size_t>(std::max(n, 0)));
  return s;
}

cv::Mat VgaScanout::render(const cv::Mat& raw, const cv::Mat& lost) const {
  if (raw.type() != CV_8UC1 || lost.type() != CV_8UC1 || raw.size() != lost.size())
    throw std::invalid_argument("vga: render needs an 8-bit raw frame and a lost mask of the same size");
  cv::Mat out(raw.rows, raw.cols, CV_8UC3);
  if (raw.cols == 0) return out;
  static constexpr std::uint8_t kMagenta[4] = {kUnderflowB, kUnderflowG, kUnderflowR, 0};
  const int last = raw.cols - 1;
  for (int y = 0; y < raw.rows; ++y) {
    const std::uint8_t* r = raw.ptr<std::uint8_t>(y);
    const std::uint8_t* m = lost.ptr<std::uint8_t>(y);
    std::uint8_t* o = out.ptr<std::uint8_t>(y);
    // Four bytes a pixel (one load and store); the fourth is overwritten by the next pixel, so
    // the row's last pixel takes three.
    for (int x = 0; x < last; ++x) std::memcpy(o + 3 * x, m[x] ? kMagenta : colour_lut_[r[x]].data(), 4);
    std::memcpy(o + 3 * last, m[last] ? kMagenta : colour_lut_[r[last]].data(), 3);
  }
  return out;
}

cv::Mat VgaScanout::last_frame() const { return last_raw_.empty() ? cv::Mat() : render(last_raw_, last_lost_); }

const cv::Mat& VgaScanout::capture(std::uint64_t f) const {
  const auto it = captures_.find(f);
  if (it == captures_.end()) throw std::out_of_range("vga: frame " + std::to_string(f) + " was not captured");
  return it->second;
}

void VgaScanout::write_png(const std::string& path, std::uint64_t f) {
  const auto it = captures_.find(f);
  if (it != captures_.end()) {
    golden::write_image(path, it->second);
  } else if (last_index_ && *last_index_ == f) {
    golden::write_image(path, last_frame());
  } else {
    throw InputError("vga: frame " + std::to_string(f) +
                     " is neither a retained capture nor the last frame shown (add it to capture_frames)");
  }
  ++stats_.pngs_written;
}

nlohmann::json VgaScanout::to_json() const {
  nlohmann::json j = stats_.to_json();
  j["config"] = {
      {"mode", to_string(cfg_.mode)},
      {"num_disparities", cfg_.num_disparities},
      {"false_colour", cfg_.false_colour},
      {"pixel_clock_hz", timing_.clock().hz},
      {"phase_ps", timing_.clock().phase_ps},
      {"start_edge", cfg_.timing.start_edge},
      {"frames", cfg_.frames},
      {"frame_clocks", VgaTiming::kFrameClocks},
      {"frame_period_ps", timing_.frame_period_ps(0)},
      {"frame_rate_hz", timing_.frame_rate_hz()},
      {"underflow_colour_rgb", {kUnderflowR, kUnderflowG, kUnderflowB}},
  };
  return j;
}

}  // namespace stereovp::vga
