// The DE2-70 top (board.h). One run of the board per process: SystemC elaborates once.
#include "board.h"

#include "board_firmware.h"
#include "board_report.h"
#include "de2_70.h"
#include "logging.h"
#include "torn_frame_monitor.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <stdexcept>

#include <systemc>

#include "camera/camera_module.h"
#include "camera/image_source.h"
#include "fifo/async_fifo.h"
#include "golden/arch.h"
#include "golden/camera_gray.h"
#include "golden/errors.h"
#include "golden/scene.h"
#include "memctrl/memctrl.h"
#include "memctrl/stats_json.h"
#include "pu/pu_module.h"
#include "sram/ssram.h"
#include "vga/vga_module.h"

namespace stereovp::platform {

using nlohmann::json;
using mem::AsyncFifo;
using mem::Clock;
using mem::kNever;
using mem::ps_t;
namespace port = mem::port;

namespace {

ps_t now_ps() { return static_cast<ps_t>(sc_core::sc_time_stamp().value()); }

// Frame buffers in the SSRAM and who may use which when (the address generators' bases).
class FrameBuffers {
 public:
  enum class State { kFree, kWriting, kComplete, kReading };
  struct Buf {
    uint32_t base = 0;
    State state = State::kFree;
    uint32_t frame = 0;    // write-port frame number of the contents (the SRAM shadow tag)
    bool has_frame = false;
    ps_t complete_ps = 0;  // time the last word was in SRAM
    ps_t released_ps = 0;  // time the processing unit finished reading it
  };
  struct Camera {
    std::vector<Buf> bufs;
    std::map<uint32_t, int> write_frame_buf;  // write-port frame -> buffer
    std::map<uint32_t, int> pu_frame_buf;     // PU frame -> buffer
    int64_t last_used_frame = -1;             // single buffer: newest camera frame handed to the PU
    std::vector<std::pair<uint32_t, ps_t>> completions;  // single buffer: (frame, time)
    uint64_t words_read_in_frame = 0;
    uint64_t captured = 0;
  };

  bool double_buffered = true;
  uint32_t frame_words = 0;
  Camera cam[2];
  std::vector<uint32_t> disp_base;
  int64_t latest_disp = -1;  // newest complete disparity frame

  // Camera gate at a frame start: a free buffer released before t, or skip (by design).
  bool start_capture(int c, ps_t t) {
    Camera& k = cam[c];
    const uint32_t wf = uint32_t(k.captured);
    if (!double_buffered) {
      k.write_frame_buf[wf] = 0;
      k.bufs[0].state = State::kWriting;
      ++k.captured;
      return true;
    }
    for (size_t b = 0; b < k.bufs.size(); ++b) {
      Buf& x = k.bufs[b];
      if (x.state == State::kFree && x.released_ps <= t) {
        x.state = State::kWriting;
        k.write_frame_buf[wf] = int(b);
        ++k.captured;
        return true;
      }
    }
    return false;
  }
  uint32_t write_base(int c, uint32_t wf) { return cam[c].bufs[size_t(cam[c].write_frame_buf.at(wf))].base; }
  void frame_written(int c, uint32_t wf, ps_t t) {
    Camera& k = cam[c];
    Buf& x = k.bufs[size_t(k.write_frame_buf.at(wf))];
    x.state = State::kComplete;
    x.frame = wf;
    x.has_frame = true;
    x.complete_ps = t;
    if (!double_buffered) k.completions.push_back({wf, t});
    k.write_frame_buf.erase(wf);
  }
  // The buffer (and its completion time) of PU frame n, assigning the oldest complete frame the
  // first time it is asked; kNever while none is complete.
  ps_t assign(int c, uint32_t n) {
    Camera& k = cam[c];
    auto it = k.pu_frame_buf.find(n);
    if (it != k.pu_frame_buf.end()) return pu_complete_ps_.at({c, n});
    if (!double_buffered) {
      // Single buffer: the newest camera frame completed after the one used last.
      for (auto r = k.completions.rbegin(); r != k.completions.rend(); ++r)
        if (int64_t(r->first) > k.last_used_frame) {
          k.last_used_frame = r->first;
          k.pu_frame_buf[n] = 0;
          pu_frame_tag_[{c, n}] = r->first;
          pu_complete_ps_[{c, n}] = r->second;
          k.completions.clear();
          return r->second;
        }
      return kNever;
    }
    int best = -1;
    for (size_t b = 0; b < k.bufs.size(); ++b)
      if (k.bufs[b].state == State::kComplete && (best < 0 || k.bufs[b].frame < k.bufs[size_t(best)].frame))
        best = int(b);
    if (best < 0) return kNever;
    Buf& x = k.bufs[size_t(best)];
    x.state = State::kReading;
    k.pu_frame_buf[n] = best;
    pu_frame_tag_[{c, n}] = x.frame;
    pu_complete_ps_[{c, n}] = x.complete_ps;
    return x.complete_ps;
  }
  uint32_t read_base(int c, uint32_t n) { return cam[c].bufs[size_t(cam[c].pu_frame_buf.at(n))].base; }
  uint32_t expected_tag(int c, uint32_t n) const { return pu_frame_tag_.at({c, n}); }
  // The PU read port finished frame n: its buffer is free from t on.
  void read_done(int c, uint32_t n, ps_t t) {
    Camera& k = cam[c];
    const int b = k.pu_frame_buf.at(n);
    if (double_buffered) {
      k.bufs[size_t(b)].state = State::kFree;
      k.bufs[size_t(b)].released_ps = t;
    }
  }
  // What the VGA shows for a display frame: newest complete buffer of the chosen source.
  uint32_t display_base(vga::DisplayMode mode) const {
    if (mode == vga::DisplayMode::kDisparity)
      return latest_disp < 0 ? disp_base[0] : disp_base[size_t(latest_disp) % disp_base.size()];
    const Camera& k = cam[mode == vga::DisplayMode::kLeft ? 0 : 1];
    const Buf* best = nullptr;
    for (const Buf& b : k.bufs)
      if (b.has_frame && (!best || b.frame > best->frame)) best = &b;
    return best ? best->base : k.bufs[0].base;
  }

 private:
  std::map<std::pair<int, uint32_t>, uint32_t> pu_frame_tag_;
  std::map<std::pair<int, uint32_t>, ps_t> pu_complete_ps_;
};

struct Sources {
  std::array<std::unique_ptr<camera::ImageSource>, 2> src;
  std::array<std::string, 2> names;
  cv::Size size;
};

// The two cameras' inputs: image files, or the built-in scene; checked against the PU.
Sources open_sources(const BoardConfig::Input& in, const golden::ArchSpec& spec) {
  Sources s;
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

// The sensor registers of the platform's direct configuration (no firmware): a window of
// 2*W*b x 2*H*b array pixels read with skip = bin = b, PLL for the configured PIXCLK.
void configure_sensor(camera::D5mSensor& s, int W, int H, int b, int vertical_offset, double xclkin_hz,
                      double pixclk_hz) {
  using namespace camera::reg;
  camera::D5mRegisters& r = s.registers();
  const uint16_t mode = uint16_t((b - 1) | ((b == 4 ? 3 : b - 1) << 4));
  r.write(kRowSize, uint16_t(2 * H * b - 1));
  r.write(kColumnSize, uint16_t(2 * W * b - 1));
  r.write(kRowAddressMode, mode);
  r.write(kColumnAddressMode, mode);
  const int row_start = s.options().anchor_row + 2 * b * vertical_offset;
  if (row_start < 0 || row_start > 2004)
    throw InputError("camera vertical offset " + std::to_string(vertical_offset) + " puts Row Start at " +
                     std::to_string(row_start) + " (0..2004)");
  r.write(kRowStart, uint16_t(row_start));
  r.write(kShutterWidthLower, 0x0300);
  const auto [c1, c2] = camera::pll_settings_for(xclkin_hz, pixclk_hz);
  r.write(kPllConfig1, c1);
  r.write(kPllConfig2, c2);
  r.write(kPllControl, kPllControlPowerOn | kPllControlUsePll);
}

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

}  // namespace

BoardResult run_board(const BoardConfig& cfg, const std::string& vga_png_pattern, bool progress) {
  const auto wall0 = std::chrono::steady_clock::now();
  configure_logging(cfg.log);
  const int frames = cfg.frames;
  const auto& spec = golden::arch_spec(cfg.pu.arch);
  const bool fw = cfg.firmware.enabled();  // with firmware, the registers run the board (board_firmware.h)

  Sources src = open_sources(cfg.input, spec);
  const int W = src.size.width, H = src.size.height;
  const SramLayout layout = sram_layout(cfg.memory.double_buffered && !fw, W, H);
  FrameBuffers fb;
  fb.double_buffered = layout.double_buffered;
  fb.frame_words = layout.frame_words;
  for (int c = 0; c < 2; ++c)
    for (uint32_t base : layout.camera_bases[size_t(c)]) fb.cam[c].bufs.push_back(FrameBuffers::Buf{base});
  fb.disp_base = layout.disparity_bases;

  De2_70Config hc = de2_70_config(cfg, layout, src.size, vga_png_pattern);
  if (fw) {
    // With firmware the controller may lag SystemC time (it never decides past the firmware's
    // horizon), so the VGA must not evaluate its FIFO at SystemC time; the controller's flag
    // queries evaluate the reads instead.
    hc.vga.flush = false;
    // R2 (VGA) comes out of reset scanning 640x480 from word 0, so the monitor shows the SSRAM
    // from power-up without underflowing; every other port waits for the firmware.
    for (auto& pc : hc.controller.ports) pc.enable = false;
    hc.controller.ports[size_t(port::kVga)] = mem::AddrGenConfig{
        0, vga::VgaTiming::kWordsPerLine, vga::VgaTiming::kWordsPerLine, vga::VgaTiming::kVActive, true};
    hc.spare_fifos = true;
  }
  De2_70 board("board", hc, std::move(src.src));
  mem::Ssram& sram = board.sram();
  mem::Controller& engine = board.engine();
  pu::PuFifoDriver& pu = board.pu();
  const Clock ctrl = hc.ctrl, puclk = hc.puclk;
  const double cam_hz = cfg.clocks.camera_mhz * 1e6, xclkin = cfg.camera.xclkin_mhz * 1e6;
  if (!fw)
    for (int c = 0; c < 2; ++c) {
      camera::CameraModule& cam = board.camera(c);
      configure_sensor(cam.sensor(), W, H, cfg.camera.binning, cfg.camera.side[size_t(c)].vertical_offset, xclkin, cam_hz);
      const double got = camera::pixclk_hz(cam.sensor().registers(), xclkin);
      if (std::fabs(got - cam_hz) > 1.0) throw InputError("camera PIXCLK from the PLL is " + std::to_string(got) + " Hz");
      camera::D5mSensor::check_source_fits(camera::compute_geometry(cam.sensor().registers()), hc.camera[size_t(c)].sensor,
                                           src.size);
    }

  std::unique_ptr<FirmwareBoard> fwb;
  if (fw) {
    const uint32_t switches = cfg.board.switches | uint32_t(cfg.pu.threshold);
    fwb = std::make_unique<FirmwareBoard>(
        FirmwareBoardParts{sram, {&board.camera(0), &board.camera(1)}, board.fifos(), board.memctrl(), board.pu_module(),
                           board.vga(), ctrl, puclk, W, H, spec, cam_hz, xclkin, hc.camera[0].sensor, switches,
                           uint32_t(frames)},
        cfg.firmware.program, cfg.firmware.quantum_us, cfg.firmware.watchdog_s);
  }

  // ---------------------------------------------------------------- bookkeeping hooks
  TornFrameMonitor torn(sram.array(), [&fb](int c, uint32_t n) { return fb.expected_tag(c, n); });
  uint64_t display_tears = 0, vga_frame_tag = ~0ull;
  bool vga_frame_torn = false;
  std::map<int, cv::Mat> disparity;
  std::vector<int> pending_dump;

  // Camera frames completed in SRAM: FrameBuffers::assign can turn from kNever into a buffer
  // only after one more (the gates below skip asking it again until then).
  uint64_t cam_frames_written[2] = {0, 0};
  for (int c = 0; c < 2 && !fw; ++c) {
    board.camera(c).set_capture_gate([&fb, c](uint64_t f, ps_t t) {
      const bool go = fb.start_capture(c, t);
      log_debug(c == 0 ? "camera_left" : "camera_right",
                "frame " + std::to_string(f) + (go ? " captured" : " dropped by design: no free buffer"));
      return go ? camera::CameraModule::Skip::kNone : camera::CameraModule::Skip::kByDesign;
    });
    mem::PortHooks w;
    w.base_of_frame = [&fb, c](uint32_t f) { return fb.write_base(c, f); };
    w.frame_written = [&fb, &ctrl, &cam_frames_written, c](uint32_t f, uint64_t e) {
      fb.frame_written(c, f, ctrl.edge(e + 1));
      ++cam_frames_written[c];
    };
    engine.set_hooks(port::kCam[c], w);
    mem::PortHooks r;
    // Asked at every controller decision on this port; once frame n has a buffer its answer is fixed.
    r.frame_ready = [&fb, &written = cam_frames_written[c], c, known = uint32_t(0), t = kNever,
                     seen = ~uint64_t(0)](uint32_t n) mutable {
      if (n != known || (t == kNever && seen != written)) t = fb.assign(c, n), known = n, seen = written;
      return t;
    };
    r.base_of_frame = [&fb, c](uint32_t n) { return fb.read_base(c, n); };
    r.word_read = [&, c](uint32_t addr, uint32_t n, uint64_t e) {
      torn.word_read(c, addr, n);
      if (++fb.cam[c].words_read_in_frame == fb.frame_words) {
        fb.cam[c].words_read_in_frame = 0;
        fb.read_done(c, n, ctrl.edge(e + 1));
      }
    };
    engine.set_hooks(port::kPu[c], r);
  }
  {
    mem::PortHooks d;
    d.base_of_frame = [&](uint32_t n) { return fw ? fwb->disparity_base(n) : fb.disp_base[n % fb.disp_base.size()]; };
    d.frame_written = [&](uint32_t n, uint64_t) { pending_dump.push_back(int(n)); };
    engine.set_hooks(port::kDisparity, d);
    mem::PortHooks v;
    v.base_of_frame = [&](uint32_t) {
      vga_frame_tag = ~0ull;
      vga_frame_torn = false;
      return fw ? fwb->port_base_now(port::kVga) : fb.display_base(cfg.vga.display);
    };
    v.word_read = [&](uint32_t addr, uint32_t, uint64_t) {
      const mem::SramTag tag = addr < mem::SramArray::kWords ? sram.array().tag(addr) : mem::SramTag{};
      if (tag.port == mem::SramTag::kNoPort) return;
      if (vga_frame_tag == ~0ull) vga_frame_tag = tag.frame;
      else if (tag.frame != vga_frame_tag && !vga_frame_torn) {
        vga_frame_torn = true;
        ++display_tears;
      }
    };
    engine.set_hooks(port::kVga, v);
  }
  // The PU starts frame n once both input frames of n are complete (seen through a synchronizer,
  // three PU clocks, like the FIFO flags).
  if (!fw) {
    // Asked at every idle PU edge: the two completion times of frame n are fixed once both are known.
    pu.set_start_gate([&, pe = mem::EdgeCalc(puclk), known = kNever, l = kNever, r = kNever,
                       written = std::array<uint64_t, 2>{~uint64_t(0), ~uint64_t(0)}](uint64_t edge, uint64_t n) mutable {
      if (edge < 3) return false;
      const ps_t seen = pe.edge(edge - 3);
      const bool stale = (l == kNever && written[0] != cam_frames_written[0]) ||
                         (r == kNever && written[1] != cam_frames_written[1]);
      if (n != known || stale) {
        l = fb.assign(0, uint32_t(n)), r = fb.assign(1, uint32_t(n));
        known = n, written = {cam_frames_written[0], cam_frames_written[1]};
      }
      return l != kNever && r != kNever && l < seen && r < seen;
    });
    pu.set_frame_limit(uint64_t(frames));
  }
  board.pu_module().on_frame_done([&](const pu::PuFrameRecord& f) {
    if (fwb) fwb->pu_frame_done(f);
    log_info("pu", "frame " + std::to_string(f.index) + " done: " + std::to_string(f.done_edge - f.start_edge + 1) +
                       " cycles, " + std::to_string(f.stall_cycles) + " stall cycles");
  });
  // Dump each disparity frame from SRAM once its last burst has landed (before the next step).
  auto dump = [&] {
    for (int n : pending_dump) {
      if (!fw && n >= frames) continue;
      FirmwareBoard::DispFrame g{fb.disp_base.empty() ? 0 : fb.disp_base[size_t(n) % fb.disp_base.size()],
                                 layout.words_per_line, layout.stride, uint32_t(H)};
      if (fw) g = fwb->disparity_frame(uint32_t(n));
      // The PU writes ceil(W/4) words per line; a firmware geometry that differs is dumped as is.
      const int dw = int(g.words_per_line) * 4, dh = int(g.lines);
      std::vector<uint32_t> words;
      words.reserve(size_t(g.words_per_line) * g.lines);
      for (uint32_t y = 0; y < g.lines; ++y)
        for (uint32_t i = 0; i < g.words_per_line; ++i) words.push_back(sram.array().word((g.base + y * g.stride + i) % mem::SramArray::kWords));
      cv::Mat m = pu::unpack_words(words, dw, dh);
      disparity[n] = dw == W && dh == H ? m : (dw >= W && dh == H ? m(cv::Rect(0, 0, W, H)).clone() : m);
      fb.latest_disp = n;
    }
    pending_dump.clear();
  };
  board.memctrl().set_step_limit([&]() -> uint64_t {
    if (!pending_dump.empty()) dump();
    uint64_t lim = board.step_limit();
    if (fwb) lim = fwb->limit_step(lim);
    return lim;
  });

  Supervisor sup("supervisor");
  const bool tty = progress && ::isatty(2);
  sup.finished = [&] {
    if (fwb)
      return fwb->firmware_done() && fwb->quiescent() && fb.latest_disp + 1 >= int64_t(pu.frames_done());
    return pu.frames_done() >= uint64_t(frames) && fb.latest_disp >= frames - 1;
  };
  sup.report = [&] {
    if (tty)
      std::fprintf(stderr, "\rstereovp: %.1f ms simulated, PU frame %llu/%d", double(now_ps()) / 1e9,
                   static_cast<unsigned long long>(pu.frames_done()), frames);
  };

  // A run that cannot finish (e.g. no input ever completes) ends at a simulated-time limit.
  const double frame_s = double(W) * H / puclk.hz;
  const sc_core::sc_time limit = fw ? sc_core::sc_time(cfg.firmware.time_limit_ms, sc_core::SC_MS)
                                    : sc_core::sc_time(std::max(1.0, 20.0 * frames * std::max(frame_s, 0.03)), sc_core::SC_SEC);
  sc_core::sc_start(limit);
  if (tty) std::fprintf(stderr, "\n");

  // ---------------------------------------------------------------- report
  RunFigures run;
  run.sources = src.names;
  run.torn = fw ? nullptr : &torn;
  run.torn_frames = fw ? fwb->torn_frames() : torn.torn_frames();
  run.display_tears = display_tears;
  run.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  run.simulated_s = double(now_ps()) / 1e12;
  run.finished = fw ? fwb->firmware_done() : pu.frames_done() >= uint64_t(frames);
  BoardResult res;
  res.stats = board_stats(board, cfg, layout, run);
  std::vector<std::string> losses = port_losses(board);
  if (fwb) {
    res.stats["firmware"] = fwb->stats();
    res.stats["firmware"]["program"] = cfg.firmware.program;
    for (const auto& l : fwb->losses()) losses.push_back(l);
    res.firmware_failed = fwb->failed();
    res.firmware_exit = fwb->exit_code();
    if (!fwb->firmware_done())
      res.firmware_message = "firmware " + cfg.firmware.program + " did not return before the simulated-time limit of " +
                             std::to_string(cfg.firmware.time_limit_ms) + " ms";
    else if (fwb->exit_code() != 0)
      res.firmware_message = "firmware " + cfg.firmware.program + " returned " + std::to_string(fwb->exit_code());
  }
  for (const auto& l : board_losses(board, run)) losses.push_back(l);
  if (!fw && !run.finished)
    losses.push_back("only " + std::to_string(pu.frames_done()) + " of " + std::to_string(frames) +
                     " frames finished before the time limit");
  for (const auto& l : losses) log_warning("board", "lost: " + l);
  res.losses = losses;
  res.data_lost = !losses.empty();
  res.stats["data_lost"] = res.data_lost;
  res.stats["losses"] = res.losses;
  for (auto& [n, m] : disparity) res.disparity.push_back(m);
  return res;
}

}  // namespace stereovp::platform
