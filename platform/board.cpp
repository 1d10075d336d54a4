// The DE2-70 top (board.h). One run of the board per process: SystemC elaborates once.
#include "board.h"

#include "board_firmware.h"
#include "logging.h"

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

namespace {

// Controller ports (docs/platform.md): write W0 left camera, W1 right camera, W2 disparity,
// W3 spare; read R0 PU left, R1 PU right, R2 VGA, R3 spare.
constexpr int kCamPort[2] = {0, 1};
constexpr int kDispPort = 2;
constexpr int kPuPort[2] = {4, 5};
constexpr int kVgaPort = 6;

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
  uint32_t display_base(const std::string& mode) const {
    if (mode == "disparity") return latest_disp < 0 ? disp_base[0] : disp_base[size_t(latest_disp) % disp_base.size()];
    const Camera& k = cam[mode == "left" ? 0 : 1];
    const Buf* best = nullptr;
    for (const Buf& b : k.bufs)
      if (b.has_frame && (!best || b.frame > best->frame)) best = &b;
    return best ? best->base : k.bufs[0].base;
  }

 private:
  std::map<std::pair<int, uint32_t>, uint32_t> pu_frame_tag_;
  std::map<std::pair<int, uint32_t>, ps_t> pu_complete_ps_;
};

struct Source {
  std::unique_ptr<camera::ImageSource> src;
  std::string name;
};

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

BoardResult run_board(const json& cfg, const std::string& vga_png_pattern, bool progress) {
  const auto wall0 = std::chrono::steady_clock::now();
  configure_logging(cfg);
  const int frames = cfg["frames"].get<int>();
  const int arch = cfg["pu"]["arch"].get<int>();
  const int threshold = cfg["pu"]["threshold"].get<int>();
  const std::string core = cfg["pu"]["core"].get<std::string>();
  const auto& spec = golden::arch_spec(arch);
  const unsigned depth = cfg["memory"]["fifo_depth"].get<unsigned>();
  const int binning = cfg["camera"]["binning"].get<int>();
  const std::string program = cfg["firmware"]["program"];
  const bool fw = !program.empty();  // with firmware, the registers run the board (board_firmware.h)
  if (binning != 1 && binning != 2 && binning != 4)
    throw InputError("configuration key 'camera.binning' = " + std::to_string(binning) + " is not 1, 2 or 4");

  // ---------------------------------------------------------------- sources
  Source src[2];
  const std::string lpath = cfg["input"]["left"], rpath = cfg["input"]["right"];
  if (lpath.empty() != rpath.empty()) throw InputError("give both a left and a right image, or neither");
  if (lpath.empty()) {
    golden::SceneParams sp;
    sp.seed = cfg["input"]["scene_seed"].get<uint64_t>();
    sp.width = cfg["input"]["scene_width"].get<int>();
    sp.height = cfg["input"]["scene_height"].get<int>();
    sp.range = spec.range;
    const golden::Scene scene = golden::make_scene(sp);
    src[0] = {camera::still_image_source(scene.left, "built-in scene (left)"), "built-in scene"};
    src[1] = {camera::still_image_source(scene.right, "built-in scene (right)"), "built-in scene"};
  } else {
    src[0] = {camera::open_image_source(lpath, "left"), lpath};
    src[1] = {camera::open_image_source(rpath, "right"), rpath};
  }
  const cv::Size size = src[0].src->size();
  if (size != src[1].src->size())
    throw InputError("left images are " + std::to_string(size.width) + "x" + std::to_string(size.height) +
                     ", right images " + std::to_string(src[1].src->size().width) + "x" +
                     std::to_string(src[1].src->size().height));
  const int W = size.width, H = size.height;
  if (W < spec.window || H < spec.window)
    throw InputError("images " + std::to_string(W) + "x" + std::to_string(H) + " are smaller than the " +
                     std::to_string(spec.window) + "x" + std::to_string(spec.window) + " window");
  if (W > pu::kPuMaxWidth)
    throw InputError("images are " + std::to_string(W) + " pixels wide; the processing unit's line buffers hold " +
                     std::to_string(pu::kPuMaxWidth));

  // ---------------------------------------------------------------- clocks
  const Clock ctrl = Clock::mhz(cfg["clocks"]["sram_mhz"].get<double>());
  const Clock puclk = Clock::mhz(cfg["clocks"]["pu_mhz"].get<double>());
  const double cam_hz = cfg["clocks"]["camera_mhz"].get<double>() * 1e6;
  const double xclkin = cfg["camera"]["xclkin_mhz"].get<double>() * 1e6;
  vga::VgaModuleConfig vc;
  // The first visible frame starts after one vertical blanking, as after power-up.
  vc.scanout.timing = vga::VgaTiming::config_mhz(cfg["clocks"]["vga_mhz"].get<double>(), 0,
                                                 uint64_t(vga::VgaTiming::kHTotal) *
                                                     (vga::VgaTiming::kVTotal - vga::VgaTiming::kVActive));
  const std::string display = cfg["vga"]["display"];
  vc.scanout.mode = vga::parse_display_mode(display);
  vc.scanout.num_disparities = unsigned(spec.range);
  vc.scanout.false_colour = cfg["vga"]["false_colour"].get<bool>();
  if (cfg["vga"]["screenshots"].get<bool>() && !vga_png_pattern.empty()) vc.scanout.png_pattern = vga_png_pattern;
  vc.scanout.retain_captures = false;
  // With firmware the controller may lag SystemC time (it never decides past the firmware's
  // horizon), so the VGA must not evaluate its FIFO at SystemC time; the controller's flag
  // queries evaluate the reads instead.
  vc.flush = !fw;
  // Every frame the monitor shows during the run (a bound well above the run's length).
  for (uint64_t f = 0; f < uint64_t(frames) * 4 + 8; ++f) vc.scanout.capture_frames.insert(f);
  const Clock vgaclk = vga::VgaTiming(vc.scanout.timing).clock();

  // ---------------------------------------------------------------- SRAM layout
  FrameBuffers fb;
  fb.double_buffered = cfg["memory"]["layout"] == "double";
  // Lines are at least one VGA line (160 words) apart and buffers at least 480 lines long, so the
  // VGA's fixed 640x480 window never reads past a buffer: narrower or shorter images are shown
  // at the top left, padded with whatever the padding words hold (zero from power-up).
  const uint32_t wpl = uint32_t((W + 3) / 4);
  const uint32_t stride = std::max<uint32_t>(wpl, vga::VgaTiming::kWordsPerLine);
  fb.frame_words = wpl * uint32_t(H);
  const uint32_t S = stride * std::max<uint32_t>(uint32_t(H), vga::VgaTiming::kVActive);
  const uint32_t total = mem::SramArray::kWords;
  int disp_buffers = 1;
  if (fw) fb.double_buffered = false;
  if (fb.double_buffered) {
    if (6ull * S <= total) disp_buffers = 2;
    else if (5ull * S > total)
      throw InputError("double-buffered frames of " + std::to_string(W) + "x" + std::to_string(H) + " need " +
                       std::to_string(5ull * S * 4) + " bytes; the SSRAM holds " + std::to_string(total * 4ull));
    for (int c = 0; c < 2; ++c)
      fb.cam[c].bufs = {FrameBuffers::Buf{uint32_t(2 * c) * S}, FrameBuffers::Buf{uint32_t(2 * c + 1) * S}};
    for (int d = 0; d < disp_buffers; ++d) fb.disp_base.push_back(uint32_t(4 + d) * S);
  } else {
    if (3ull * S > total)
      throw InputError("frames of " + std::to_string(W) + "x" + std::to_string(H) + " need " +
                       std::to_string(3ull * S * 4) + " bytes; the SSRAM holds " + std::to_string(total * 4ull));
    for (int c = 0; c < 2; ++c) fb.cam[c].bufs = {FrameBuffers::Buf{uint32_t(c) * S}};
    fb.disp_base = {2 * S};
  }

  // ---------------------------------------------------------------- modules
  mem::Ssram sram("sram", ctrl.mhz_value(), /*shadow_tags=*/true);
  camera::CameraModule::Config camcfg[2];
  std::unique_ptr<camera::CameraModule> cam[2];
  for (int c = 0; c < 2; ++c) {
    const json& cj = cfg["camera"][c == 0 ? "left" : "right"];
    camcfg[c].sensor.xclkin_hz = xclkin;
    camcfg[c].sensor.read_noise_sigma = cfg["camera"]["read_noise_sigma"].get<double>();
    camcfg[c].sensor.noise_seed = cfg["camera"]["noise_seed"].get<uint64_t>() + uint64_t(c);
    camcfg[c].pixclk_hz = cam_hz;
    camcfg[c].phase_ps = ps_t(std::llround(cj["phase_us"].get<double>() * 1e6));
    cam[c] = std::make_unique<camera::CameraModule>(c == 0 ? "camera_left" : "camera_right", camcfg[c], *src[c].src);
    if (fw) continue;  // the firmware configures the sensors over I2C
    configure_sensor(cam[c]->sensor(), W, H, binning, cj["vertical_offset"].get<int>(), xclkin, cam_hz);
    const double got = camera::pixclk_hz(cam[c]->sensor().registers(), xclkin);
    if (std::fabs(got - cam_hz) > 1.0) throw InputError("camera PIXCLK from the PLL is " + std::to_string(got) + " Hz");
    camera::D5mSensor::check_source_fits(camera::compute_geometry(cam[c]->sensor().registers()), camcfg[c].sensor,
                                         size);
  }
  auto fifo_cfg = [&](const std::string& name, Clock w, Clock r) { return AsyncFifo::Config{name, depth, 32, w, r}; };
  AsyncFifo f_cam0(fifo_cfg("fifo_cam_left", cam[0]->pixclk(), ctrl));
  AsyncFifo f_cam1(fifo_cfg("fifo_cam_right", cam[1]->pixclk(), ctrl));
  AsyncFifo f_disp(fifo_cfg("fifo_disparity", puclk, ctrl));
  AsyncFifo f_pul(fifo_cfg("fifo_pu_left", ctrl, puclk));
  AsyncFifo f_pur(fifo_cfg("fifo_pu_right", ctrl, puclk));
  AsyncFifo f_vga(fifo_cfg("fifo_vga", ctrl, vgaclk));
  cam[0]->attach(f_cam0);
  cam[1]->attach(f_cam1);

  mem::CtrlConfig cc;
  cc.clk = ctrl;
  cc.policy = mem::parse_policy(cfg["memory"]["policy"]);
  cc.read_stop = mem::parse_read_stop(cfg["memory"]["read_stop"]);
  cc.write_threshold = cfg["memory"]["request_write_threshold"].get<unsigned>();
  cc.read_threshold = cfg["memory"]["request_read_threshold"].get<unsigned>();
  cc.max_burst = cfg["memory"]["burst_length"].get<unsigned>();
  cc.fp_length = cc.max_burst;
  for (int p = 0; p < mem::kPorts; ++p) cc.ports[size_t(p)] = mem::AddrGenConfig{0, wpl, stride, uint32_t(H), true};
  cc.ports[size_t(kVgaPort)] =
      mem::AddrGenConfig{0, vga::VgaTiming::kWordsPerLine, stride, vga::VgaTiming::kVActive, true};
  cc.ports[3].enable = cc.ports[7].enable = false;  // spare ports: unbound without firmware traffic
  // With firmware every port starts disabled (the reset state of the registers) and the spare
  // ports get FIFOs to the copy engine.
  std::unique_ptr<AsyncFifo> f_spare_w, f_spare_r;
  if (fw) {
    // R2 (VGA) comes out of reset scanning 640x480 from word 0, so the monitor shows the SSRAM
    // from power-up without underflowing; every other port waits for the firmware.
    for (auto& pc : cc.ports) pc.enable = false;
    cc.ports[size_t(kVgaPort)] = mem::AddrGenConfig{0, vga::VgaTiming::kWordsPerLine, vga::VgaTiming::kWordsPerLine,
                                                    vga::VgaTiming::kVActive, true};
    f_spare_w = std::make_unique<AsyncFifo>(fifo_cfg("fifo_spare_write", ctrl, ctrl));
    f_spare_r = std::make_unique<AsyncFifo>(fifo_cfg("fifo_spare_read", ctrl, ctrl));
  }
  std::array<AsyncFifo*, mem::kPorts> ports{&f_cam0, &f_cam1, &f_disp, f_spare_w.get(), &f_pul, &f_pur, &f_vga, f_spare_r.get()};
  mem::MemCtrl memctrl("memctrl", cc, ports);
  memctrl.socket.bind(sram.socket);
  mem::Controller& engine = memctrl.engine();

  pu::PuFifoDriver::Config pc;
  pc.arch = arch;
  pc.core = core;
  pc.clk = puclk;
  pc.width = W;
  pc.height = H;
  pc.threshold = threshold;
  pu::PuModule pum("pu", pc, &f_pul, &f_pur, &f_disp);
  pu::PuFifoDriver& pu = pum.driver();

  vga::VgaModule vgam("vga", vc);
  vgam.attach(f_vga);

  std::unique_ptr<FirmwareBoard> fwb;
  if (fw) {
    const uint32_t switches = cfg["board"]["switches"].get<uint32_t>() | uint32_t(threshold);
    fwb = std::make_unique<FirmwareBoard>(
        FirmwareBoardParts{sram, {cam[0].get(), cam[1].get()}, ports, memctrl, pum, vgam, ctrl, puclk, W, H, spec,
                           cam_hz, xclkin, camcfg[0].sensor, switches, uint32_t(frames)},
        program, cfg["firmware"]["quantum_us"].get<double>(), cfg["firmware"]["watchdog_s"].get<double>());
  }

  // ---------------------------------------------------------------- bookkeeping hooks
  struct PuFrameCheck {
    uint64_t torn_words = 0;
  };
  std::map<uint32_t, PuFrameCheck> pu_checks;
  uint64_t torn_frames = 0, display_tears = 0, vga_frame_tag = ~0ull;
  bool vga_frame_torn = false;
  std::map<int, cv::Mat> disparity;
  std::vector<int> pending_dump;
  const mem::EdgeCalc ctrl_edges(ctrl);  // asked at every step: no divisions
  auto ctrl_time = [&] { return ctrl_edges.edge(engine.cycle()); };

  for (int c = 0; c < 2; ++c) cam[c]->set_controller_time(ctrl_time);
  // Camera frames completed in SRAM: FrameBuffers::assign can turn from kNever into a buffer
  // only after one more (the gates below skip asking it again until then).
  uint64_t cam_frames_written[2] = {0, 0};
  for (int c = 0; c < 2 && !fw; ++c) {
    cam[c]->set_capture_gate([&fb, c](uint64_t f, ps_t t) {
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
    engine.set_hooks(kCamPort[c], w);
    mem::PortHooks r;
    // Asked at every controller decision on this port; once frame n has a buffer its answer is fixed.
    r.frame_ready = [&fb, &written = cam_frames_written[c], c, known = uint32_t(0), t = kNever,
                     seen = ~uint64_t(0)](uint32_t n) mutable {
      if (n != known || (t == kNever && seen != written)) t = fb.assign(c, n), known = n, seen = written;
      return t;
    };
    r.base_of_frame = [&fb, c](uint32_t n) { return fb.read_base(c, n); };
    // Per word read: the expected tag of PU frame n (a map look-up, fixed once assigned) is kept.
    r.word_read = [&, c, tag_of = ~uint32_t(0), want = uint32_t(0)](uint32_t addr, uint32_t n, uint64_t e) mutable {
      const mem::SramTag tag = addr < mem::SramArray::kWords ? sram.array().tag(addr) : mem::SramTag{};
      bool torn = tag.port != kCamPort[c];
      if (!torn) {
        if (n != tag_of) want = fb.expected_tag(c, n), tag_of = n;
        torn = tag.frame != want;
      }
      if (torn) {
        auto& chk = pu_checks[n];
        if (chk.torn_words++ == 0) {
          ++torn_frames;
          log_warning("board", "PU frame " + std::to_string(n) + " reads a torn " + (c == 0 ? "left" : "right") +
                                   " frame (word of camera frame " + std::to_string(tag.frame) + ", expected " +
                                   std::to_string(fb.expected_tag(c, n)) + ")");
        }
      }
      if (++fb.cam[c].words_read_in_frame == fb.frame_words) {
        fb.cam[c].words_read_in_frame = 0;
        fb.read_done(c, n, ctrl.edge(e + 1));
      }
    };
    engine.set_hooks(kPuPort[c], r);
  }
  {
    mem::PortHooks d;
    d.base_of_frame = [&](uint32_t n) { return fw ? fwb->disparity_base(n) : fb.disp_base[n % fb.disp_base.size()]; };
    d.frame_written = [&](uint32_t n, uint64_t) { pending_dump.push_back(int(n)); };
    engine.set_hooks(kDispPort, d);
    mem::PortHooks v;
    v.base_of_frame = [&](uint32_t) {
      vga_frame_tag = ~0ull;
      vga_frame_torn = false;
      return fw ? fwb->port_base_now(kVgaPort) : fb.display_base(display);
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
    engine.set_hooks(kVgaPort, v);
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
  pum.on_frame_done([&](const pu::PuFrameRecord& f) {
    if (fwb) fwb->pu_frame_done(f);
    log_info("pu", "frame " + std::to_string(f.index) + " done: " + std::to_string(f.done_edge - f.start_edge + 1) +
                       " cycles, " + std::to_string(f.stall_cycles) + " stall cycles");
  });
  pu.set_controller_final([&] {
    return std::max({ctrl_time(), f_pul.last_direct_ps(AsyncFifo::kWrite), f_pur.last_direct_ps(AsyncFifo::kWrite),
                     f_disp.last_direct_ps(AsyncFifo::kRead)});
  });
  // Dump each disparity frame from SRAM once its last burst has landed (before the next step).
  auto dump = [&] {
    for (int n : pending_dump) {
      if (!fw && n >= frames) continue;
      FirmwareBoard::DispFrame g{fb.disp_base.empty() ? 0 : fb.disp_base[size_t(n) % fb.disp_base.size()], wpl, stride, uint32_t(H)};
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
  // Idle jumps of the controller stop where a producer/consumer has not declared further.
  // Asked before every controller step: edge times without divisions (mem::EdgeCalc).
  const mem::EdgeCalc pu_edges(puclk), cam_edges[2] = {mem::EdgeCalc(cam[0]->pixclk()), mem::EdgeCalc(cam[1]->pixclk())},
      vga_edges(vgaclk);
  // A horizon changes only when its module declares further (far less often than the controller
  // steps): each source keeps its last horizon and the limit computed from it.
  struct LimitMemo {
    uint64_t horizon = kNever, limit = kNever;  // kNever maps to kNever: a valid initial entry
  };
  LimitMemo memo[4];
  auto limit_from = [&](LimitMemo& m, const mem::EdgeCalc& c, uint64_t horizon_edge) -> uint64_t {
    if (horizon_edge == m.horizon) return m.limit;
    m.horizon = horizon_edge;
    const ps_t t = c.edge(horizon_edge + 1);
    // A few cycles of margin: a decision at cycle x looks at flags up to x + 2.
    const uint64_t k = ctrl.at_or_after(t + 1);
    return m.limit = k > 4 ? k - 4 : 0;
  };
  // The PU's horizon moves on at most every controller step, by one edge: its limit
  // k(h) - 4, k(h) = ctrl.at_or_after(pu.edge(h + 1) + 1), in closed form where that is exact. With a
  // PU period of whole picoseconds P (edge(h) = phase + h * P) that is a whole number S of
  // controller cycles (P * hz / 1e12), k(h + 1) = k(h) + S for every h whose edge lies after the
  // controller's phase, so k(h) = k(0) + h * S (checked against the general form below).
  const unsigned __int128 pu_period_x_hz = (unsigned __int128)(mem::kPsPerSecond / puclk.hz) * ctrl.hz;
  const bool pu_linear = mem::kPsPerSecond % puclk.hz == 0 && pu_period_x_hz % mem::kPsPerSecond == 0 &&
                         pu_edges.edge(1) + 1 > ctrl.phase_ps;
  const uint64_t pu_k0 = ctrl.at_or_after(pu_edges.edge(1) + 1),
                 pu_step = pu_linear ? uint64_t(pu_period_x_hz / mem::kPsPerSecond) : 0;
  auto pu_limit = [&](uint64_t h) -> uint64_t {
    if (!pu_linear) return limit_from(memo[0], pu_edges, h);
    const uint64_t k = pu_k0 + h * pu_step;
    return k > 4 ? k - 4 : 0;
  };
  for (uint64_t h = 0; pu_linear && h < 64; ++h) {
    LimitMemo m;
    if (pu_limit(h) != limit_from(m, pu_edges, h)) throw std::logic_error("board: PU step limit closed form differs");
  }
  memctrl.set_step_limit([&]() -> uint64_t {
    if (!pending_dump.empty()) dump();
    pu.advance();
    uint64_t lim = pu_limit(pu.next_edge() ? pu.next_edge() - 1 : 0);
    lim = std::min(lim, limit_from(memo[1], cam_edges[0], cam[0]->horizon_edge()));
    lim = std::min(lim, limit_from(memo[2], cam_edges[1], cam[1]->horizon_edge()));
    lim = std::min(lim, limit_from(memo[3], vga_edges, vgam.scanout().horizon()));
    if (fwb) lim = fwb->limit_step(lim);
    return lim;
  });
  memctrl.set_quantum(ps_t(20) * 1000000);  // 20 us of temporal decoupling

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
  const sc_core::sc_time limit = fw ? sc_core::sc_time(cfg["firmware"]["time_limit_ms"].get<double>(), sc_core::SC_MS)
                                    : sc_core::sc_time(std::max(1.0, 20.0 * frames * std::max(frame_s, 0.03)), sc_core::SC_SEC);
  sc_core::sc_start(limit);
  if (tty) std::fprintf(stderr, "\n");
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  const double sim_s = double(now_ps()) / 1e12;

  // ---------------------------------------------------------------- stats
  BoardResult res;
  json& st = res.stats;
  const char* names[] = {"camera_left", "camera_right", "disparity", "spare_write",
                         "pu_left",     "pu_right",     "vga",       "spare_read"};
  // Per port: the controller's own export (words, bursts, MB/s, FIFO counters with first/last loss).
  const json ctrl_json = mem::controller_stats_json(engine, sim_s);
  for (int p = 0; p < mem::kPorts; ++p) st["ports"][names[p]] = ctrl_json["ports"][size_t(p)];
  for (int c = 0; c < 2; ++c) {
    const auto& cs = cam[c]->stats();
    const auto& g = cam[c]->geometry();
    st["cameras"][c == 0 ? "left" : "right"] = {
        {"frames_started", cs.frames_started},
        {"frames_captured", cs.frames_captured},
        {"frames_dropped_by_design", cs.frames_dropped_by_design},
        {"frames_skipped_disabled", cs.frames_skipped_disabled},
        {"frames_with_overflow", cs.frames_with_overflow},
        {"words_written", cs.words_written},
        {"words_lost", cs.words_lost},
        {"pixclk_mhz", cam_hz / 1e6},
        {"frame_pixclks", g.frame_pixclks},
        {"row_pixclks", g.row_pixclks},
        {"fps", cam_hz / double(g.frame_pixclks)},
        {"source", src[c].name}};
  }
  uint64_t pu_cycles = 0;
  json pf = json::array();
  for (const auto& f : pu.frames()) {
    pu_cycles += f.done_edge - f.start_edge + 1;
    pf.push_back({{"frame", f.index}, {"start_us", double(puclk.edge(f.start_edge)) / 1e6},
                  {"cycles", f.done_edge - f.start_edge + 1}, {"stall_cycles", f.stall_cycles},
                  {"threshold", f.threshold}, {"width", f.width}, {"height", f.height},
                  {"torn_words", pu_checks.count(uint32_t(f.index)) ? pu_checks[uint32_t(f.index)].torn_words : 0}});
  }
  const double pu_fps = pu.frames_done() && pu_cycles ? double(pu.frames_done()) * double(puclk.hz) / double(pu_cycles) : 0;
  st["pu"] = json{{"arch", arch},
              {"core", core},
              {"threshold", threshold},
              {"frames", pu.frames_done()},
              {"cycles", pu_cycles},
              {"stall_cycles", pu.stall_cycles()},
              {"busy_cycles", pu.busy_cycles()},
              {"torn_frames", torn_frames},
              {"simulated_fps", pu_fps},
              {"simulated_mpds", pu_fps * W * H * spec.range / 1e6},
              {"per_frame", pf}};
  st["vga"] = vgam.scanout().stats().to_json();
  st["vga"]["display_tears"] = display_tears;
  st["memory"] = {{"layout", fb.double_buffered ? "double" : "single"},
                  {"policy", ctrl_json["policy"]},
                  {"read_stop", ctrl_json["read_stop"]},
                  {"line_stride_words", stride},
                  {"buffer_words", S},
                  {"disparity_buffers", fb.disp_base.size()},
                  {"frame_bytes", uint64_t(S) * 4},
                  {"controller_busy_fraction", engine.cycle() ? double(engine.busy_cycles()) / double(engine.cycle()) : 0.0},
                  {"controller_cycles", engine.cycle()},
                  {"controller_decisions", engine.decisions()},
                  {"controller_waits", memctrl.waits()},
                  {"bus_errors", memctrl.bus_errors()},
                  {"timing_mismatches", memctrl.timing_mismatches()},
                  {"sram_errors", sram.stats().errors()}};
  st["image"] = {{"width", W}, {"height", H}};
  st["simulated_s"] = sim_s;
  st["wall_s"] = wall;
  st["sim_to_wall"] = wall > 0 ? sim_s / wall : 0.0;
  st["finished"] = pu.frames_done() >= uint64_t(frames);

  // ---------------------------------------------------------------- losses
  auto lost = [&](const std::string& what) {
    log_warning("board", "lost: " + what);
    res.losses.push_back(what);
    res.data_lost = true;
  };
  for (int p = 0; p < mem::kPorts; ++p) {
    AsyncFifo* f = ports[size_t(p)];
    if (!f) continue;
    if (f->stats().overflow.count) lost(f->config().name + ": " + std::to_string(f->stats().overflow.count) + " overflows");
    if (f->stats().underflow.count) lost(f->config().name + ": " + std::to_string(f->stats().underflow.count) + " underflows");
    if (engine.port_stats()[size_t(p)].late) lost(mem::port_name(p) + ": " + std::to_string(engine.port_stats()[size_t(p)].late) + " late read words");
  }
  if (fwb) {
    torn_frames = fwb->torn_frames();
    st["pu"]["torn_frames"] = torn_frames;
    st["firmware"] = fwb->stats();
    st["firmware"]["program"] = program;
    for (const auto& l : fwb->losses()) lost(l);
    st["finished"] = fwb->firmware_done();
    res.firmware_failed = fwb->failed();
    res.firmware_exit = fwb->exit_code();
    if (!fwb->crash().empty())
    {
      char at[64];
      std::snprintf(at, sizeof at, " in its own code at %.3f us simulated", fwb->finish_us());
      res.firmware_message = "firmware " + program + " crashed: " + fwb->crash() + at + "; the board stopped there";
    }
    else if (!fwb->firmware_done())
      res.firmware_message = "firmware " + program + " did not return before the simulated-time limit of " +
                             std::to_string(cfg["firmware"]["time_limit_ms"].get<double>()) + " ms";
    else if (fwb->exit_code() != 0)
      res.firmware_message = "firmware " + program + " returned " + std::to_string(fwb->exit_code());
  }
  if (torn_frames) lost(std::to_string(torn_frames) + " torn processing-unit frames");
  if (memctrl.bus_errors()) lost(std::to_string(memctrl.bus_errors()) + " bus errors");
  if (!fw && !st["finished"].get<bool>()) lost("only " + std::to_string(pu.frames_done()) + " of " + std::to_string(frames) + " frames finished before the time limit");
  st["data_lost"] = res.data_lost;
  st["losses"] = res.losses;
  for (auto& [n, m] : disparity) res.disparity.push_back(m);
  return res;
}

}  // namespace stereovp::platform
