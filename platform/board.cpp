// One run of the DE2-70 board (board.h): parse, build, control, sc_start, report. One run per
// process: SystemC elaborates once.
#include "board.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <exception>
#include <map>
#include <set>

#include <systemc>

#include "board/torn_frames.h"
#include "board_control.h"
#include "board_report.h"
#include "board_trace.h"
#include "camera/image_source.h"
#include "de2_70.h"
#include "direct_control.h"
#include "faults/injector.h"
#include "firmware_control.h"
#include "golden/arch.h"
#include "golden/errors.h"
#include "golden/scene.h"
#include "logging.h"
#include "pu/pu_start_gate.h"
#include "time/sc_now.h"

// Defined only in the asan build (tests/sanitizers/systemc_main_stack.cpp): tells ASan that the
// main thread is back on its own stack, which libsystemc does not after an SC_THREAD returned.
extern "C" void stereovp_asan_systemc_main_stack_resync() __attribute__((weak));

namespace stereovp::platform {

using timing::now_ps;
using timing::ps_t;
namespace port = mem::port;

BoardSources open_board_sources(const BoardConfig::Input& in, const golden::ArchSpec& spec) {
  BoardSources s;
  if (in.scene()) {
    golden::SceneParams sp;
    sp.seed = in.scene_seed;
    sp.width = in.scene_width;
    sp.height = in.scene_height;
    sp.range = spec.range;
    const golden::Scene scene = golden::make_scene(sp);
    s.src = {camera::still_image_source(scene.left, "built-in scene (left)"),
             camera::still_image_source(scene.right, "built-in scene (right)")};
    s.names = {"built-in scene", "built-in scene"};
  } else {
    s.src = {camera::open_image_source(in.left, "left"), camera::open_image_source(in.right, "right")};
    s.names = {in.left, in.right};
  }
  s.size = s.src[0]->size();
  const cv::Size r = s.src[1]->size();
  const int W = s.size.width, H = s.size.height;
  if (s.size != r)
    throw InputError("left images are " + std::to_string(W) + "x" + std::to_string(H) + ", right images " +
                     std::to_string(r.width) + "x" + std::to_string(r.height));
  if (W < spec.window || H < spec.window)
    throw InputError("images " + std::to_string(W) + "x" + std::to_string(H) + " are smaller than the " +
                     std::to_string(spec.window) + "x" + std::to_string(spec.window) + " window");
  if (W > pu::kPuMaxWidth)
    throw InputError("images are " + std::to_string(W) + " pixels wide; the processing unit's line buffers hold " +
                     std::to_string(pu::kPuMaxWidth));
  return s;
}

namespace {

// What the board watches itself, around the control's port hooks: the PU's input (torn frames),
// the monitor (display tears), and each disparity frame, read back from the SSRAM once its last
// burst has landed. Installs the PU's one start gate and the controller's step limit.
class Observers {
 public:
  Observers(De2_70& board, BoardControl& control, board::TornFrameCheck& torn, faults::FaultInjector* injector,
            const DisparitySink& sink)
      : board_(board), control_(control), torn_(torn), injector_(injector), sink_(sink) {}

  void install() {
    mem::Controller& engine = board_.engine();
    for (int p = 0; p < mem::kPorts; ++p) {
      mem::PortHooks h = control_.port_hooks(p);
      if (p == port::kPuLeft || p == port::kPuRight) watch_pu_input(h, p == port::kPuLeft ? 0 : 1);
      if (p == port::kDisparity) h.frame_written = [this](uint32_t n, uint64_t) { pending_.push_back(n); };
      if (p == port::kVga) watch_display(h);
      engine.set_hooks(p, h);
    }
    // The PU starts frame n once the control released it (seen through a synchronizer).
    board_.pu().set_start_gate(
        pu::start_gate(board_.config().puclk, [this](uint64_t n) { return control_.pu_release(n); }));
    board_.pu_module().on_frame_done([this](const pu::PuFrameRecord& f) {
      control_.pu_frame_done(f);
      log_info("pu", "frame " + std::to_string(f.index) + " done: " + std::to_string(f.done_edge - f.start_edge + 1) +
                         " cycles, " + std::to_string(f.stall_cycles) + " stall cycles");
    });
    board_.memctrl().set_step_limit([this]() -> uint64_t {
      if (!pending_.empty()) read_back();
      const uint64_t lim = control_.limit_step(board_.step_limit());
      return injector_ ? injector_->limit_step(board_.engine().cycle(), lim) : lim;
    });
    // The board's part of the limit only grows (horizons, the next fault's cycle) and has no
    // effect of its own but the read-back, which follows a write port's frame end and the PU's
    // advance, which the FIFOs also ask for when they need the PU's accesses.
    board_.memctrl().set_step_limit_reusable(control_.limit_step_reusable());
  }

  uint64_t display_tears() const { return display_tears_; }
  uint64_t malformed_frames_read(int c) const { return malformed_read_[size_t(c)].size(); }
  uint64_t frames_read_back() const { return uint64_t(latest_ + 1); }
  std::vector<cv::Mat> disparity() {
    std::vector<cv::Mat> v;
    for (auto& [n, m] : disparity_) v.push_back(m);
    return v;
  }
  // The first InputError of the disparity sink (thrown inside the simulation, kept for after it).
  const std::exception_ptr& sink_error() const { return sink_error_; }

 private:
  void watch_pu_input(mem::PortHooks& h, int c) {
    if (!h.word_read) {
      h.word_read = [this, c](uint32_t addr, uint32_t n, uint64_t) {
        torn_.word_read(c, addr, n);
        note_malformed(c, addr);
      };
      return;
    }
    h.word_read = [this, c, inner = std::move(h.word_read)](uint32_t addr, uint32_t n, uint64_t e) {
      torn_.word_read(c, addr, n);
      note_malformed(c, addr);
      inner(addr, n, e);
    };
  }
  // A malformed camera frame is lost data only where the PU reads it (a firmware may drop it):
  // the words' shadow tags name the camera frame.
  void note_malformed(int c, uint32_t addr) {
    if (board_.camera(c).malformed_frames().empty() || addr >= mem::SramArray::kWords) return;
    const mem::SramTag tag = board_.sram().array().tag(addr);
    if (malformed_frame_of(c, tag)) malformed_read_[size_t(c)].insert(tag.frame);
  }
  // Whether the word was written by camera c in a frame that ended malformed.
  bool malformed_frame_of(int c, const mem::SramTag& tag) const {
    if (tag.port != port::kCam[c]) return false;
    const std::vector<uint64_t>& bad = board_.camera(c).malformed_frames();
    return !bad.empty() && std::binary_search(bad.begin(), bad.end(), uint64_t(tag.frame));
  }
  // A display frame is torn when it shows words of two different frames of the buffer's writer,
  // or, inside the image area, written words beside never-written ones: a buffer being written
  // for the first time; or words of a malformed camera frame (vga.display left/right). The
  // padding around a narrower image is never written and does not count.
  // The VGA port reads its frames in screen order, 160 words a line.
  void watch_display(mem::PortHooks& h) {
    h.base_of_frame = [this, base = std::move(h.base_of_frame)](uint32_t n) {
      shown_ = ShownFrame{};
      return base(n);
    };
    const uint32_t image_words = uint32_t(board_.config().pu.width + 3) / 4;
    const uint32_t image_lines = uint32_t(board_.config().pu.height);
    h.word_read = [this, image_words, image_lines](uint32_t addr, uint32_t, uint64_t) {
      const uint64_t k = shown_.words++;
      constexpr uint32_t kLine = vga::VgaTiming::kWordsPerLine;
      const bool in_image = k % kLine < image_words && k / kLine < image_lines;
      const mem::SramTag tag = addr < mem::SramArray::kWords ? board_.sram().array().tag(addr) : mem::SramTag{};
      if (tag.port == mem::SramTag::kNoPort) {
        shown_.unwritten |= in_image;
      } else {
        shown_.written |= in_image;
        if (shown_.tag == ~0ull) shown_.tag = tag.frame;
        else shown_.mixed |= tag.frame != shown_.tag;
        shown_.malformed |= malformed_frame_of(0, tag) || malformed_frame_of(1, tag);
      }
      if (!shown_.torn && (shown_.mixed || shown_.malformed || (shown_.written && shown_.unwritten))) {
        shown_.torn = true;
        ++display_tears_;
      }
    };
  }
  void read_back() {
    const int W = board_.config().pu.width, H = board_.config().pu.height;
    const mem::SramArray& sram = board_.sram().array();
    for (uint32_t n : pending_) {
      const std::optional<DisparityFrame> g = control_.disparity_frame(n);
      if (!g) continue;
      // The PU writes ceil(W/4) words per line; a firmware geometry that differs is read as is.
      const int dw = int(g->words_per_line) * 4, dh = int(g->lines);
      std::vector<uint32_t> words;
      words.reserve(size_t(g->words_per_line) * g->lines);
      for (uint32_t y = 0; y < g->lines; ++y)
        for (uint32_t i = 0; i < g->words_per_line; ++i)
          words.push_back(sram.word((g->base + y * g->stride + i) % mem::SramArray::kWords));
      cv::Mat m = pu::unpack_words(words, dw, dh);
      cv::Mat frame = dw == W && dh == H ? m : (dw >= W && dh == H ? m(cv::Rect(0, 0, W, H)).clone() : m);
      if (sink_ && int64_t(n) > latest_)
        to_sink(std::move(frame));
      else
        disparity_[n] = frame;
      latest_ = int64_t(n);
      control_.disparity_done(n);
    }
    pending_.clear();
  }

  // Frames reach the sink in increasing frame order, so its index is the frame's position among
  // those read back (what disparity() would have numbered it).
  void to_sink(cv::Mat frame) {
    try {
      if (!sink_error_) sink_(sunk_, std::move(frame));
    } catch (const InputError&) {
      sink_error_ = std::current_exception();
    }
    ++sunk_;
  }

  De2_70& board_;
  BoardControl& control_;
  board::TornFrameCheck& torn_;
  faults::FaultInjector* injector_;  // null: no faults
  std::array<std::set<uint32_t>, 2> malformed_read_;  // per camera: malformed frames the PU read
  const DisparitySink& sink_;
  std::size_t sunk_ = 0;
  std::exception_ptr sink_error_;
  struct ShownFrame {  // the display frame the VGA port is reading
    uint64_t words = 0, tag = ~0ull;
    bool written = false, unwritten = false, mixed = false, malformed = false, torn = false;
  };
  uint64_t display_tears_ = 0;
  ShownFrame shown_;
  std::vector<uint32_t> pending_;  // disparity frames written, not yet read back
  std::map<uint32_t, cv::Mat> disparity_;
  int64_t latest_ = -1;  // newest disparity frame read back
};

SC_MODULE(Supervisor) {
  std::function<bool()> finished;
  std::function<void()> report;
  sc_core::sc_time period = sc_core::sc_time(200, sc_core::SC_US);
  SC_CTOR(Supervisor) { SC_THREAD(run); }
  void run() { run_keeping_input_errors([this] { run_body(); }); }
  void run_body() {
    for (;;) {
      wait(period);
      if (report) report();
      if (finished()) {
        sc_core::sc_stop();
        return;
      }
    }
  }
};

std::unique_ptr<BoardControl> make_control(const BoardConfig& cfg, const SramLayout& layout) {
  if (cfg.firmware.enabled()) return std::make_unique<FirmwareControl>(cfg);
  return std::make_unique<DirectControl>(cfg, layout);
}

BoardResult report(De2_70& board, BoardControl& control, const BoardConfig& cfg, const SramLayout& layout,
                   const RunFigures& run) {
  BoardResult res;
  res.stats = board_stats(board, cfg, layout, run);
  std::vector<std::string> losses = port_losses(board);
  for (const auto& l : control.losses()) losses.push_back(l);
  for (const auto& l : board_losses(board, run)) losses.push_back(l);
  if (auto l = control.incomplete()) losses.push_back(*l);
  for (const auto& l : losses) log_warning("board", "lost: " + l);
  res.losses = losses;
  res.data_lost = !losses.empty();
  res.stats["data_lost"] = res.data_lost;
  res.stats["losses"] = res.losses;
  control.report(res);
  return res;
}

}  // namespace

BoardResult run_board(const BoardConfig& cfg, const std::string& vga_png_pattern, bool progress,
                      const TraceRequest& trace, const DisparitySink& on_disparity) {
  const auto wall0 = std::chrono::steady_clock::now();
  configure_logging(cfg.log);
  BoardSources src = open_board_sources(cfg.input, golden::arch_spec(cfg.pu.arch));
  const SramLayout layout = sram_layout(cfg, src.size.width, src.size.height);
  if (!cfg.input.scene() && !cfg.firmware.enabled())  // board_config checked the other runs
    faults::check_against_run(cfg.faults, run_time_limit_s(cfg, src.size.width, src.size.height) * 1e6);

  const std::unique_ptr<BoardControl> control = make_control(cfg, layout);
  De2_70Config hw = de2_70_config(cfg, layout, src.size, vga_png_pattern);
  control->configure(hw);
  De2_70 board("board", hw, std::move(src.src));
  if (!cfg.waveform.rtl_path.empty())
    board.pu().open_waveform(cfg.waveform.rtl_path, cfg.waveform.from, cfg.waveform.to);
  board::TornFrameCheck torn(board.sram().array(), {port::kCamLeft, port::kCamRight}, platform_logger(),
                             control->handed_over());
  control->attach(board, torn);
  faults::FaultInjector injector(cfg.faults, board.sram(), {&board.camera(0), &board.camera(1)}, board.pu(),
                                 {control->i2c_bus(0), control->i2c_bus(1)}, hw.ctrl,
                                 {board.fifo(port::kCamLeft), board.fifo(port::kCamRight), board.fifo(port::kVga)});
  Observers observers(board, *control, torn, injector.empty() ? nullptr : &injector, on_disparity);
  observers.install();
  std::unique_ptr<BoardTrace> tracer = trace.enabled() ? std::make_unique<BoardTrace>(trace, board, *control) : nullptr;

  Supervisor sup("supervisor");
  const bool tty = progress && ::isatty(2);
  sup.finished = [&] { return control->finished(observers.frames_read_back()); };
  sup.report = [&] {
    if (tty)
      std::fprintf(stderr, "\rstereovp: %.1f ms simulated, PU frame %llu/%d", double(now_ps()) / 1e9,
                   static_cast<unsigned long long>(board.pu().frames_done()), cfg.frames);
  };
  {
    // However sc_start ends: an error inside the run comes out of it as an exception.
    struct MainStackResync {
      ~MainStackResync() {
        if (stereovp_asan_systemc_main_stack_resync) stereovp_asan_systemc_main_stack_resync();
      }
    } resync;
    sc_core::sc_start(control->time_limit());
  }
  if (tty) std::fprintf(stderr, "\n");
  if (observers.sink_error()) std::rethrow_exception(observers.sink_error());

  RunFigures run;
  run.sources = src.names;
  run.torn = &torn;
  run.display_tears = observers.display_tears();
  run.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  run.simulated_s = double(now_ps()) / 1e12;
  run.finished = control->completed();
  run.faults = injector.records();
  run.malformed_read = {observers.malformed_frames_read(0), observers.malformed_frames_read(1)};
  BoardResult res = report(board, *control, cfg, layout, run);
  res.disparity = observers.disparity();
  if (tracer) {
    tracer->add_faults(run.faults);
    tracer->write(now_ps());
  }
  return res;
}

}  // namespace stereovp::platform
