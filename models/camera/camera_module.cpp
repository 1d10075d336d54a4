#include "camera/camera_module.h"

#include <cmath>

#include "golden/errors.h"
#include "time/sc_now.h"

namespace stereovp::camera {

nlohmann::json CameraStats::to_json() const {
  return {{"frames_started", frames_started},
          {"frames_captured", frames_captured},
          {"frames_dropped_by_design", frames_dropped_by_design},
          {"frames_skipped_disabled", frames_skipped_disabled},
          {"frames_with_overflow", frames_with_overflow},
          {"words_written", words_written},
          {"words_lost", words_lost},
          {"frames_malformed", frames_malformed},
          {"lines_malformed", lines_malformed}};
}

CameraModule::CameraModule(sc_core::sc_module_name name, const Config& cfg, ImageSource& source)
    : sc_core::sc_module(name), cfg_(cfg), source_(source), sensor_(cfg.sensor) {
  clk_.hz = static_cast<uint64_t>(std::llround(cfg.pixclk_hz));
  clk_.phase_ps = cfg.phase_ps;
  clk_.jitter_ps = cfg.pixclk_jitter_ps;
  clk_.jitter_seed = cfg.pixclk_jitter_seed;
  gate_ = [](uint64_t, timing::ps_t) { return Skip::kNone; };
  SC_THREAD(run);
}

void CameraModule::attach(mem::AsyncFifo& fifo) {
  const timing::Clock& w = fifo.clock(mem::AsyncFifo::kWrite);
  if (w.hz != clk_.hz || w.phase_ps != clk_.phase_ps)
    throw InputError(std::string(name()) + ": FIFO " + fifo.config().name + " is not written on this camera's PIXCLK");
  fifo.attach(mem::AsyncFifo::kWrite, &schedule_);
  fifo_ = &fifo;
}

// Per-frame loss accounting from the FIFO's outcomes (a refused write is a lost word).
void CameraModule::collect_outcomes() {
  auto& res = schedule_.results;
  // The frame of word `seq`, dropping the frames before it (seqs only grow): looked up at lost
  // words, and once for the last outcome so frame_seq_ ends up as trimmed as before.
  auto frame_of = [&](uint64_t seq) {
    while (frame_seq_.size() > 1 && frame_seq_[1].first <= seq) frame_seq_.pop_front();
    return frame_seq_.empty() ? uint64_t(0) : frame_seq_.front().second;
  };
  for (const auto& r : res) {
    if (r.accepted) {
      ++stats_.words_written;
      continue;
    }
    ++stats_.words_lost;
    const uint64_t f = frame_of(r.seq);
    if (f != last_lossy_frame_) {
      ++stats_.frames_with_overflow;
      last_lossy_frame_ = f;
    }
  }
  if (!res.empty()) frame_of(res.back().seq);
  res.clear();  // all consumed: one clear, not a pop per word
}

const CameraStats& CameraModule::stats() {
  collect_outcomes();
  return stats_;
}

bool CameraModule::apply_line_input(uint64_t frame, int p, int width, int height, GrayLine& line) {
  const LineIn in = line_input_(frame, p, width, height, clk_.edge(line.edges.front()));
  if (in.pixels < width) CameraInterface::cut_line(line, in.pixels);
  return in.pixels != width || in.extra_lines;
}

void CameraModule::run() {
  run_keeping_input_errors([this] { run_body(); });
}

void CameraModule::run_body() {
  if (!fifo_) throw std::logic_error(std::string(name()) + ": not attached to a FIFO");
  auto wait_until = [&](timing::ps_t t) {
    const timing::ps_t now = timing::now_ps();
    if (t > now) wait(timing::sc_ps(t - now));
  };
  uint64_t start = 0;  // PIXCLK edge of the frame's first row
  GrayLine line;
  uint64_t prev_row = 0;
  for (uint64_t frame = 0;; ++frame) {
    // Register writes up to shortly before FVAL rising belong to this frame: latch them no
    // earlier than the lookahead the lines are declared with (a skipped frame declares no lines,
    // so without this wait the next frame's settings would be taken a whole frame early).
    const uint64_t lead = cfg_.lookahead_lines * 2 * prev_row;
    if (start > lead) wait_until(clk_.edge(start - lead));
    const D5mGeometry& g = sensor_.begin_frame();  // geometry writes take effect here
    prev_row = g.row_pixclks;
    ++stats_.frames_started;
    next_start_ = start + g.frame_pixclks;
    frame_end_ps_ = clk_.edge(start + uint64_t(g.height) * g.row_pixclks);
    if (observer_) observer_(frame, clk_.edge(start), clk_.edge(start + uint64_t(g.height) * g.row_pixclks));
    if (probe_)
      probe_->frame({frame, clk_.edge(start), clk_.edge(start + uint64_t(g.height) * g.row_pixclks), "undecided", start,
                     g.row_pixclks, uint64_t(g.width), g.height, clk_});
    const int lines = g.height / 2;
    // No word of a frame comes before its first B/G2 row: the FIFO may look that far already.
    const uint64_t first_word = CameraInterface::word_edge(start + g.row_pixclks, 0, g.width / 2);
    schedule_.declare_until(first_word - 1);
    // Decide at FVAL, once the controller has decided everything before it.
    const timing::ps_t t_start = clk_.edge(start);
    wait_until(t_start);
    while (controller_time_ && controller_time_() < t_start) wait(sc_core::sc_time(1, sc_core::SC_US));
    const Skip skip = gate_(frame, t_start);
    if (probe_) {
      static const char* const kOutcome[] = {"captured", "dropped", "skipped", "bad_config"};
      probe_->decided(frame, kOutcome[int(skip)]);
    }
    if (skip == Skip::kNone) {
      D5mSensor::check_source_fits(g, cfg_.sensor, source_.size());
      const cv::Mat& img = source_.frame(frame);
      frame_seq_.push_back({pushed_, stats_.frames_captured});
      ++stats_.frames_captured;
      bool malformed = false;
      for (int p = 0; p < lines; ++p) {
        interface_.convert_line(sensor_, img, p, start, line);
        if (line_input_ && apply_line_input(frame, p, g.width / 2, lines, line)) {
          ++stats_.lines_malformed;
          if (!malformed) ++stats_.frames_malformed;
          malformed = true;
        }
        for (size_t k = 0; k < line.words.size(); ++k) schedule_.push(line.edges[k], line.words[k]);
        pushed_ += line.words.size();
        // No word until the next line's first one (or the end of the frame): declaring the gap
        // lets the controller finish a burst past this line's last word.
        const uint64_t next_first =
            p + 1 < lines ? CameraInterface::word_edge(start + uint64_t(2 * p + 3) * g.row_pixclks, 0, g.width / 2)
                          : start + g.frame_pixclks;
        schedule_.declare_until(next_first - 1);
        // Stay `lookahead_lines` ahead of simulated time.
        const uint64_t ahead = line.edges.back() > cfg_.lookahead_lines * 2 * g.row_pixclks
                                   ? line.edges.back() - cfg_.lookahead_lines * 2 * g.row_pixclks
                                   : 0;
        wait_until(clk_.edge(ahead));
        collect_outcomes();
      }
      if (malformed) {
        malformed_frames_.push_back(stats_.frames_captured - 1);
        if (malformed_observer_)
          malformed_observer_(stats_.frames_captured - 1, clk_.edge(start + uint64_t(g.height) * g.row_pixclks));
      }
    } else {
      ++(skip == Skip::kByDesign   ? stats_.frames_dropped_by_design
         : skip == Skip::kDisabled ? stats_.frames_skipped_disabled
                                   : stats_.frames_bad_config);
    }
    start += g.frame_pixclks;
    schedule_.declare_until(start - 1);
  }
}

}  // namespace stereovp::camera
