// The board's firmware side (board_firmware.h, docs/firmware.md).
#include "board_firmware.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <deque>
#include <map>
#include <stdexcept>

#include "bus/register.h"
#include "bus/router.h"
#include "camera/d5m_sensor.h"
#include "cpu/firmware_runner.h"
#include "firmware_loader.h"
#include "golden/errors.h"
#include "i2c/d5m_i2c_slave.h"
#include "i2c/i2c_bus.h"
#include "i2c/i2c_master.h"
#include "irq/irq_controller.h"
#include "logging.h"
#include "regmap_gen.h"
#include "sram/sram_array.h"

namespace stereovp::platform {

using nlohmann::json;
using mem::kNever;
using mem::ps_t;
namespace rm = regmap;
namespace lines = regmap::irq_lines;

namespace {

constexpr int kCamPort[2] = {0, 1};
constexpr int kDispPort = 2, kSpareW = 3, kPuPort[2] = {4, 5}, kVgaPort = 6, kSpareR = 7;
constexpr uint64_t kSpareStartCycles = 64;  // copy engine: enable/disable take effect this much later
// (more than a burst can run past the firmware horizon: depth + 2 cycles)
constexpr uint64_t kSpareLatency = 8;      // cycles from a word's read to its write

ps_t now_ps() { return static_cast<ps_t>(sc_core::sc_time_stamp().value()); }

// Value history of a register the hardware samples at instants: value_at(t) is the value written
// last at a time <= t.
class History {
 public:
  explicit History(uint32_t reset = 0) { v_.push_back({0, reset}); }
  void write(ps_t t, uint32_t x) {
    // The runner synchronises before every write, so writes come in time order.
    if (t < v_.back().first) throw std::logic_error("register history: a write behind the previous one");
    v_.push_back({t, x});
  }
  uint32_t at(ps_t t) const {
    auto it = std::upper_bound(v_.begin(), v_.end(), t, [](ps_t a, const std::pair<ps_t, uint32_t>& b) { return a < b.first; });
    return std::prev(it)->second;
  }
  uint32_t last() const { return v_.back().second; }

 private:
  std::vector<std::pair<ps_t, uint32_t>> v_;
};

uint32_t mask_shift(uint32_t v, uint32_t mask) { return (v & mask) >> bus::Register::shift(mask); }

// One I2C master block with its bus and the camera's two-wire slave on it.
struct I2cSide {
  i2c::I2cBus bus;
  std::unique_ptr<i2c::D5mI2cSlave> slave;
  std::unique_ptr<i2c::I2cMasterCore> core;
};

// Copy engine of the spare ports: reads R3's FIFO and writes W3's, one word every PERIOD cycles,
// rigid (no flow control). Both FIFO sides are closed-form schedules of segments (one per enable),
// declared up to the firmware's horizon.
class CopyEngine {
 public:
  struct Segment {
    uint64_t start, stop, period;  // read edges start + k * period < stop
  };
  std::vector<Segment> segs;
  std::function<uint64_t()> certain_until;  // first edge a future enable/disable could affect
  std::deque<uint32_t> words;               // read words not yet written (index = seq - popped)
  uint64_t popped = 0, reads = 0, underruns = 0, writes = 0, overruns = 0;
  mem::AsyncFifo* rfifo = nullptr;          // R3 (this engine reads it)
  const mem::Clock* clk = nullptr;

  uint64_t next(uint64_t e, uint64_t off) const {
    const uint64_t h = certain_until();
    const bool final = h == kNever && !enabled();  // firmware done: no segment can come any more
    for (const Segment& s : segs) {
      const uint64_t first = s.start + off;
      const uint64_t k = e <= first ? 0 : (e - first + s.period - 1) / s.period;
      const uint64_t read_edge = s.start + k * s.period;
      if (s.stop != kNever) {
        if (read_edge < s.stop) return first + k * s.period;
        continue;
      }
      return read_edge < h ? first + k * s.period : mem::kNotYetKnown;
    }
    return final ? kNever : mem::kNotYetKnown;
  }
  uint64_t horizon() const {
    const uint64_t h = certain_until();
    return h == kNever ? kNever : h == 0 ? 0 : h - 1;
  }
  bool enabled() const { return !segs.empty() && segs.back().stop == kNever; }

  struct Reader : mem::SideSchedule {
    CopyEngine* e;
    std::uint64_t next_request(std::uint64_t x) override { return e->next(x, 0); }
    std::uint64_t horizon() const override { return e->horizon(); }
    void outcome(std::uint64_t, std::uint64_t, bool accepted, std::uint32_t w) override {
      ++e->reads;
      if (!accepted) ++e->underruns;
      e->words.push_back(accepted ? w : 0xDEADDEADu);  // an underrun writes an undefined word
    }
  } reader;
  struct Writer : mem::SideSchedule {
    CopyEngine* e;
    std::uint64_t next_request(std::uint64_t x) override { return e->next(x, kSpareLatency); }
    std::uint64_t horizon() const override { return e->horizon(); }
    std::uint32_t data(std::uint64_t seq) override {
      // The word read kSpareLatency cycles earlier: make sure R3's read side has been evaluated.
      if (seq >= e->popped + e->words.size() && e->rfifo)
        e->rfifo->advance_attached_to(e->clk->edge(e->read_edge_of(seq)) + 1);
      if (seq < e->popped || seq >= e->popped + e->words.size()) return 0xDEADDEADu;
      const uint32_t w = e->words[seq - e->popped];
      while (e->popped < seq) e->words.pop_front(), ++e->popped;
      return w;
    }
    void outcome(std::uint64_t, std::uint64_t, bool accepted, std::uint32_t) override {
      ++e->writes;
      if (!accepted) ++e->overruns;
    }
  } writer;
  uint64_t read_edge_of(uint64_t seq) const {
    for (const Segment& s : segs) {
      const uint64_t n = s.stop == kNever ? ~0ull : (s.stop - s.start + s.period - 1) / s.period;
      if (seq < n) return s.start + seq * s.period;
      seq -= n;
    }
    return kNever - 1;
  }
  CopyEngine() {
    reader.e = this;
    writer.e = this;
  }
};

}  // namespace

struct FirmwareBoard::Impl {
  FirmwareBoard& self;
  FirmwareBoardParts p;
  mem::Controller& engine;
  pu::PuFifoDriver& pu;

  bus::Router router{"mmio"};
  irq::IrqController irq{"irq"};
  bus::RegisterBlock board_regs{"board_regs", rm::kType_board};
  std::array<std::unique_ptr<bus::RegisterBlock>, 2> i2c_regs, camif_regs;
  bus::RegisterBlock memctrl_regs{"memctrl_regs", rm::kType_memctrl};
  bus::RegisterBlock pu_regs{"pu_regs", rm::kType_pu};
  bus::RegisterBlock vga_regs{"vga_regs", rm::kType_vga};
  bus::RegisterBlock spare_regs{"spare_regs", rm::kType_spare};
  std::array<I2cSide, 2> i2c;
  std::unique_ptr<cpu::FirmwareRunner> runner;

  // Spare ports: the copy engine between R3 and W3.
  mem::AsyncFifo *spare_w = nullptr, *spare_r = nullptr;
  CopyEngine copy;

  // Register state the hardware samples at instants.
  std::array<History, mem::kPorts> port_base;
  std::array<History, 2> capture;
  History threshold, width, height, continuous, display{rm::kType_vga.regs[0].reset};
  // PU frame n may start from releases[n].t (START, or each frame in continuous mode), with the
  // WIDTH/HEIGHT checked and latched then.
  struct Release {
    ps_t t;
    int width, height;
  };
  std::vector<Release> releases;
  ps_t continuous_since = kNever;
  uint32_t pu_errors = 0, err_sticky = 0;
  std::array<uint64_t, mem::kPorts> seen_loss{};
  uint64_t writes_behind = 0, pu_starts_late = 0;

  // Cameras: frame starts and gate outcomes, for counters read at an instant.
  // Frames as the observer announces them (ahead of time); the gate's decision once taken.
  struct CamFrame {
    ps_t start;
    bool decided;
    camera::CameraModule::Skip skip;
  };
  std::array<std::vector<CamFrame>, 2> cam_frames;
  std::array<std::string, 2> bad_config_reason;
  // Torn detection: tag of the first word of each (camera, PU frame).
  std::array<std::map<uint32_t, mem::SramTag>, 2> first_tag;
  std::map<uint32_t, uint64_t> torn_words;
  std::map<uint32_t, FirmwareBoard::DispFrame> disp_frames;

  Impl(FirmwareBoard& s, const FirmwareBoardParts& parts)
      : self(s), p(parts), engine(parts.memctrl.engine()), pu(parts.pu.driver()) {}

  ps_t ctrl_time() const { return p.ctrl.edge(engine.cycle()); }

  static uint64_t frame_end(uint32_t base, const mem::AddrGenConfig& g) {
    return uint64_t(base) + uint64_t(g.lines_per_frame ? g.lines_per_frame - 1 : 0) * g.line_stride + g.words_per_line;
  }

  // Runs the controller and the PU up to t (register accesses that must see the hardware then).
  void catch_up(ps_t t) {
    p.memctrl.run_until(t);
    pu.advance();
    if (ctrl_time() > t + p.ctrl.edge(8) - p.ctrl.edge(0)) {
      ++writes_behind;
      log_debug("board", "register access at " + std::to_string(double(t) / 1e6) + " us finds the controller at " +
                             std::to_string(double(ctrl_time()) / 1e6) + " us");
    }
  }

  void poll_losses() {
    for (int q = 0; q < mem::kPorts; ++q) {
      mem::AsyncFifo* f = p.fifo[size_t(q)];
      if (!f) continue;
      const auto& st = f->stats();
      const bool rd = mem::is_read_port(q);
      const mem::LossCounter& lc = rd ? st.underflow : st.overflow;
      if (lc.count > seen_loss[size_t(q)]) {
        seen_loss[size_t(q)] = lc.count;
        err_sticky |= rd ? rm::memctrl::ERR_STATUS_UNDERFLOW_MASK & (1u << (12 + q - 4))
                         : rm::memctrl::ERR_STATUS_OVERFLOW_MASK & (1u << q);
        irq.raise(__builtin_ctz(lines::MEMCTRL_ERROR), std::max(lc.last_ps, now_ps()));
      }
    }
  }

  // ---------------------------------------------------------------- processing unit
  uint64_t frames_done_by(ps_t t) const {
    uint64_t n = 0;
    for (const auto& f : pu.frames())
      if (p.puclk.edge(f.done_edge) <= t) ++n;
    return n;
  }
  ps_t release_time(uint32_t n) {
    if (n < releases.size()) return releases[n].t;
    if (continuous_since != kNever && n == releases.size()) {
      // The next frame of continuous mode: checked like a START (a port re-enabled with another
      // geometry ends continuous mode with ERR_GEOMETRY).
      if (!geometry_ok()) {
        continuous_since = kNever;
        pu_regs.reg("CTRL").set(0);
        return kNever;
      }
      releases.push_back({continuous_since, int(width.last()), int(height.last())});
      return continuous_since;
    }
    return kNever;
  }
  // WIDTH/HEIGHT in range and what the PU ports' line geometry holds; else ERR_GEOMETRY.
  bool geometry_ok() {
    const uint32_t w = width.last(), h = height.last();
    const uint32_t wpl = (w + 3) / 4;
    bool geom = int(w) >= p.spec.window && w <= uint32_t(pu::kPuMaxWidth) && int(h) >= p.spec.window;
    for (int q : {kPuPort[0], kPuPort[1], kDispPort}) {
      const auto& g = engine.config().ports[size_t(q)];
      geom = geom && g.enable && g.words_per_line == wpl && g.lines_per_frame == h;
    }
    if (!geom) {
      pu_errors |= rm::pu::STATUS_ERR_GEOMETRY_MASK;
      log_warning("pu", "frame refused: WIDTH " + std::to_string(w) + " x HEIGHT " + std::to_string(h) +
                            " out of range or not the ports' line geometry");
    }
    return geom;
  }
  // START / CONTINUOUS checks (regmap: PU.STATUS error bits); true if the PU may run.
  bool pu_checks(ps_t t) {
    for (int q : {kPuPort[0], kPuPort[1], kDispPort})
      if (!engine.config().ports[size_t(q)].enable) {
        pu_errors |= rm::pu::STATUS_ERR_NO_BUFFERS_MASK;
        log_warning("pu", "START refused: port " + mem::port_name(q) + " has no buffer configured (not enabled)");
        return false;
      }
    if (!geometry_ok()) return false;
    if (releases.size() > frames_done_by(t) || continuous_since != kNever) {
      pu_errors |= rm::pu::STATUS_ERR_START_BUSY_MASK;
      log_warning("pu", "START refused: a frame is running or about to start");
      return false;
    }
    return true;
  }

  void build_pu() {
    pu_regs.reg("CTRL").on_write([this](uint32_t v, uint32_t old, ps_t t) {
      catch_up(t);
      const bool cont = v & rm::pu::CTRL_CONTINUOUS_MASK, was = old & rm::pu::CTRL_CONTINUOUS_MASK;
      uint32_t stored = v & rm::pu::CTRL_CONTINUOUS_MASK;  // START reads 0
      if (cont && !was) {
        if (pu_checks(t)) continuous_since = t;
        else stored = 0;
      } else if (!cont && was) {
        continuous_since = kNever;
      }
      if ((v & rm::pu::CTRL_START_MASK) && (cont || was)) {
        pu_errors |= rm::pu::STATUS_ERR_START_BUSY_MASK;  // continuous mode releases the frames itself
        log_warning("pu", "START refused: the processing unit runs in continuous mode");
      } else if ((v & rm::pu::CTRL_START_MASK) && pu_checks(t)) {
        releases.push_back({t, int(width.last()), int(height.last())});
        // The core sees the release through its synchronizer: at the first edge e with
        // t < edge(e - 3). If the PU was already simulated past that edge (it runs with the
        // controller's bursts, docs/firmware.md), the frame starts at its next edge: counted.
        const uint64_t e = p.puclk.at_or_after(t + 1) + 3;
        if (pu.next_edge() > e && !pu.running()) {
          ++pu_starts_late;
          log_debug("board", "PU START at " + std::to_string(double(t) / 1e6) + " us seen " +
                                 std::to_string(pu.next_edge() - e) + " PU cycles late");
        }
      }
      pu_regs.reg("CTRL").set(stored);
      return true;
    });
    pu_regs.reg("THRESHOLD").on_write([this](uint32_t v, uint32_t, ps_t t) { threshold.write(t, v); return true; });
    pu_regs.reg("WIDTH").on_write([this](uint32_t v, uint32_t, ps_t t) { width.write(t, v); return true; });
    pu_regs.reg("HEIGHT").on_write([this](uint32_t v, uint32_t, ps_t t) { height.write(t, v); return true; });
    pu_regs.reg("STATUS").on_read([this](ps_t t) {
      catch_up(t);
      const bool busy = releases.size() > frames_done_by(t) || continuous_since != kNever;
      return (busy ? rm::pu::STATUS_BUSY_MASK : 0u) | pu_errors;
    });
    pu_regs.reg("ERR_CLEAR").on_write([this](uint32_t v, uint32_t, ps_t) {
      pu_errors &= ~v;
      return true;
    });
    pu_regs.reg("FRAME_COUNT").on_read([this](ps_t t) {
      catch_up(t);
      return uint32_t(frames_done_by(t));
    });
    auto last = [this](ps_t t) -> const pu::PuFrameRecord* {
      catch_up(t);
      const uint64_t n = frames_done_by(t);
      return n ? &pu.frames()[n - 1] : nullptr;
    };
    pu_regs.reg("LAST_CYCLES").on_read([last](ps_t t) {
      const auto* f = last(t);
      return f ? uint32_t(f->done_edge - f->start_edge + 1) : 0u;
    });
    pu_regs.reg("LAST_STALLS").on_read([last](ps_t t) {
      const auto* f = last(t);
      return f ? uint32_t(f->stall_cycles) : 0u;
    });
    pu_regs.reg("CAPS").set(uint32_t(p.spec.window) | uint32_t(p.spec.range) << 8 | uint32_t(p.spec.id) << 16);

    // The core starts frame n once it is released, seen through a 3-cycle synchronizer, and
    // samples WIDTH/HEIGHT/THRESHOLD as they were at that instant.
    pu.set_start_gate([this](uint64_t edge, uint64_t n) {
      if (edge < 3) return false;
      const ps_t r = release_time(uint32_t(n));
      return r != kNever && r < p.puclk.edge(edge - 3);
    });
    pu.set_frame_params([this](uint64_t edge, uint64_t n) {
      const ps_t t = p.puclk.edge(edge >= 3 ? edge - 3 : 0);
      const Release& r = releases.at(size_t(n));
      return pu::PuFifoDriver::FrameParams{r.width, r.height, int(threshold.at(t))};
    });
    pu.set_frame_limit(0);
    irq.set_predictor(__builtin_ctz(lines::PU_DONE), [this]() -> ps_t {
      const bool work = pu.running() || releases.size() > pu.frames_started() || continuous_since != kNever;
      return work ? p.puclk.edge(pu.next_edge()) : kNever;
    });
  }

  // ---------------------------------------------------------------- memory controller
  void build_memctrl() {
    memctrl_regs.reg("CTRL").set(uint32_t(engine.config().policy == mem::Policy::kSelfInitiating ? 0
                                          : engine.config().policy == mem::Policy::kRequest      ? 1
                                                                                                  : 2));
    memctrl_regs.reg("CTRL").on_write([this](uint32_t v, uint32_t, ps_t t) {
      const uint32_t pol = mask_shift(v, rm::memctrl::CTRL_POLICY_MASK);
      if (pol > 2) return false;
      catch_up(t);
      engine.set_policy(pol == 0 ? mem::Policy::kSelfInitiating : pol == 1 ? mem::Policy::kRequest : mem::Policy::kFixedPriority);
      return true;
    });
    memctrl_regs.reg("ERR_STATUS").on_read([this](ps_t t) {
      catch_up(t);
      poll_losses();
      return err_sticky;
    });
    memctrl_regs.reg("ERR_CLEAR").on_write([this](uint32_t v, uint32_t, ps_t t) {
      catch_up(t);
      poll_losses();
      err_sticky &= ~v;
      return true;
    });
    memctrl_regs.reg("CYCLES").on_read([this](ps_t t) {
      catch_up(t);
      return uint32_t(engine.cycle());
    });
    memctrl_regs.reg("BUSY_CYCLES").on_read([this](ps_t t) {
      catch_up(t);
      return uint32_t(engine.busy_cycles());
    });
    {
      // Power-up state of R2 (board.cpp): enabled with the VGA's geometry at base 0.
      const auto& g = engine.config().ports[size_t(kVgaPort)];
      memctrl_regs.reg("PORT6_WORDS_PER_LINE").set(g.words_per_line);
      memctrl_regs.reg("PORT6_STRIDE").set(g.line_stride);
      memctrl_regs.reg("PORT6_LINES").set(g.lines_per_frame);
      memctrl_regs.reg("PORT6_CTRL").set(g.enable ? rm::memctrl::PORT_CTRL_ENABLE_MASK : 0);
    }
    for (int q = 0; q < mem::kPorts; ++q) {
      const std::string n = "PORT" + std::to_string(q) + "_";
      memctrl_regs.reg(n + "BASE").on_write([this, q](uint32_t v, uint32_t, ps_t t) {
        // An enabled port's next frame must stay inside the SSRAM with its latched geometry.
        const auto& g = engine.config().ports[size_t(q)];
        if (g.enable && frame_end(v, g) > mem::SramArray::kWords) {
          log_warning("memctrl", "port " + mem::port_name(q) + " BASE " + std::to_string(v) +
                                     " refused: its frame would leave the SSRAM");
          return false;
        }
        port_base[size_t(q)].write(t, v);
        return true;
      });
      memctrl_regs.reg(n + "CTRL").on_write([this, q, n](uint32_t v, uint32_t old, ps_t t) {
        const bool en = v & rm::memctrl::PORT_CTRL_ENABLE_MASK, was = old & rm::memctrl::PORT_CTRL_ENABLE_MASK;
        if (en == was) return true;
        catch_up(t);
        if (!en) {
          engine.disable_port(q);
          return true;
        }
        mem::AddrGenConfig g;
        g.base = port_base[size_t(q)].at(t);
        g.words_per_line = memctrl_regs.reg(n + "WORDS_PER_LINE").value();
        g.line_stride = memctrl_regs.reg(n + "STRIDE").value();
        g.lines_per_frame = memctrl_regs.reg(n + "LINES").value();
        if (g.words_per_line == 0 || g.lines_per_frame == 0 || g.line_stride < g.words_per_line ||
            frame_end(g.base, g) > mem::SramArray::kWords) {
          log_warning("memctrl", "port " + mem::port_name(q) + " enable refused: geometry (words/line " +
                                     std::to_string(g.words_per_line) + ", stride " + std::to_string(g.line_stride) +
                                     ", lines " + std::to_string(g.lines_per_frame) + ", base " +
                                     std::to_string(g.base) + ") is empty or leaves the SSRAM");
          return false;
        }
        engine.enable_port(q, g);
        return true;
      });
      memctrl_regs.reg(n + "WORDS").on_read([this, q](ps_t t) {
        catch_up(t);
        return uint32_t(engine.port_stats()[size_t(q)].words);
      });
      memctrl_regs.reg(n + "FRAMES").on_read([this, q](ps_t t) {
        catch_up(t);
        return engine.addr_gen(q).frame();
      });
      memctrl_regs.reg(n + "HIGH_WATER").on_read([this, q](ps_t t) {
        catch_up(t);
        mem::AsyncFifo* f = p.fifo[size_t(q)];
        return f ? uint32_t(f->stats().high_water) : 0u;
      });
    }

    // Frame hooks: bases from the registers, as they were when the frame's first word is decided.
    auto base_at = [this](int q) { return port_base[size_t(q)].at(ctrl_time()); };
    for (int c = 0; c < 2; ++c) {
      mem::PortHooks w;
      w.base_of_frame = [base_at, c](uint32_t) { return base_at(kCamPort[c]); };
      engine.set_hooks(kCamPort[c], w);
      mem::PortHooks r;
      r.frame_ready = [this](uint32_t n) { return release_time(n); };
      r.base_of_frame = [base_at, c](uint32_t) { return base_at(kPuPort[c]); };
      r.word_read = [this, c](uint32_t addr, uint32_t n, uint64_t) {
        const mem::SramTag tag = addr < mem::SramArray::kWords ? p.sram.array().tag(addr) : mem::SramTag{};
        auto it = first_tag[size_t(c)].find(n);
        if (it == first_tag[size_t(c)].end()) {
          first_tag[size_t(c)][n] = tag;
          // Words no camera wrote (power-up contents) or of the other camera are torn from the start.
          if (tag.port != kCamPort[c]) note_torn(n, c, tag);
          if (first_tag[size_t(c)].size() > 8) first_tag[size_t(c)].erase(first_tag[size_t(c)].begin());
        } else if (it->second.port != tag.port || it->second.frame != tag.frame) {
          note_torn(n, c, tag);
        }
      };
      engine.set_hooks(kPuPort[c], r);
    }
    // W2 (disparity) and R2 (VGA) hooks are the board's (it dumps frames and watches display
    // tearing); they take their bases from disparity_base() and port_base_now().
    for (int q : {kSpareW, kSpareR}) {
      mem::PortHooks s;
      s.base_of_frame = [base_at, q](uint32_t) { return base_at(q); };
      engine.set_hooks(q, s);
    }
  }
  std::map<uint32_t, bool> torn_frame_seen;
  void note_torn(uint32_t n, int c, const mem::SramTag& tag) {
    ++torn_words[n];
    if (!torn_frame_seen[n]) {
      torn_frame_seen[n] = true;
      ++self.torn_frames_;
      log_warning("board", "PU frame " + std::to_string(n) + " reads a torn " + (c == 0 ? "left" : "right") +
                               " frame (a word of " +
                               (tag.port == mem::SramTag::kNoPort ? std::string("no camera frame")
                                                                  : "port " + std::to_string(tag.port) + " frame " +
                                                                        std::to_string(tag.frame)) +
                               ")");
    }
  }

  // ---------------------------------------------------------------- cameras and I2C
  // The capture decision for a frame starting at t (the latest frame begun: its geometry is the
  // sensor's latched one): capture enable then, and settings the board can take.
  camera::CameraModule::Skip decide(int c, ps_t t, std::string* why_out) const {
    using Skip = camera::CameraModule::Skip;
    if (!capture[size_t(c)].at(t)) return Skip::kDisabled;
    camera::CameraModule& cam = *p.cam[size_t(c)];
    std::string why;
    const double f_hz = camera::pixclk_hz(cam.sensor().registers(), p.xclkin_hz);
    if (std::abs(f_hz - p.pixclk_hz) > 1.0) {
      why = "the sensor's PLL gives a PIXCLK of " + std::to_string(f_hz / 1e6) + " MHz, the board runs at " +
            std::to_string(p.pixclk_hz / 1e6) + " MHz";
    } else {
      try {
        camera::D5mSensor::check_source_fits(cam.geometry(), p.sensor_options, cv::Size(p.width, p.height));
        const auto& g = cam.geometry();
        if (g.width / 2 != p.width || g.height / 2 != p.height)
          why = "the sensor delivers " + std::to_string(g.width / 2) + "x" + std::to_string(g.height / 2) +
                " gray pixels, the scene is " + std::to_string(p.width) + "x" + std::to_string(p.height);
      } catch (const InputError& e) {
        why = e.what();
      }
    }
    if (why_out) *why_out = why;
    return why.empty() ? Skip::kNone : Skip::kBadConfig;
  }

  void build_cameras() {
    for (int c = 0; c < 2; ++c) {
      const char* side = c == 0 ? "left" : "right";
      camera::CameraModule& cam = *p.cam[size_t(c)];
      camif_regs[size_t(c)] = std::make_unique<bus::RegisterBlock>((std::string("camif_") + side + "_regs").c_str(), rm::kType_camif);
      bus::RegisterBlock& r = *camif_regs[size_t(c)];
      r.reg("CTRL").on_write([this, c](uint32_t v, uint32_t, ps_t t) {
        log_debug(c == 0 ? "camera_left" : "camera_right", "CAPTURE = " + std::to_string(v & 1) + " at " + std::to_string(double(t) / 1e6) + " us");
        capture[size_t(c)].write(t, v & rm::camif::CTRL_CAPTURE_MASK);
        return true;
      });
      // Counters at time t: frames started by t, with the gate's decision, or -- for a frame
      // that started but whose gate has not run yet -- the decision it will take.
      auto count = [this, c](ps_t t, int what) {
        uint32_t n = 0;
        for (const CamFrame& f : cam_frames[size_t(c)])
          if (f.start <= t) {
            const auto skip = f.decided ? f.skip : decide(c, f.start, nullptr);
            if (what == 0) ++n;
            else if (what == 1 && skip == camera::CameraModule::Skip::kNone) ++n;
            else if (what == 2 && skip != camera::CameraModule::Skip::kNone) ++n;
          }
        return n;
      };
      r.reg("FRAMES_STARTED").on_read([count](ps_t t) { return count(t, 0); });
      r.reg("FRAMES_CAPTURED").on_read([count](ps_t t) { return count(t, 1); });
      r.reg("FRAMES_SKIPPED").on_read([count](ps_t t) { return count(t, 2); });
      r.reg("FRAMES_OVERFLOW").on_read([this, &cam](ps_t t) {
        catch_up(t);
        return uint32_t(cam.stats().frames_with_overflow);
      });
      r.reg("GEOMETRY").on_read([&cam](ps_t) {
        const camera::D5mGeometry g = camera::compute_geometry(cam.sensor().registers());
        return uint32_t(g.width / 2) | uint32_t(g.height / 2) << 16;
      });
      r.reg("FRAME_US").on_read([this, &cam](ps_t) {
        const camera::D5mGeometry g = camera::compute_geometry(cam.sensor().registers());
        return uint32_t(double(g.frame_pixclks) / p.pixclk_hz * 1e6);
      });

      // Capture gate at FVAL rising: the interface's enable, and settings the board can take.
      cam.set_capture_gate([this, c](uint64_t f, ps_t t) {
        using Skip = camera::CameraModule::Skip;
        std::string why;
        const Skip s = decide(c, t, &why);
        if (s == Skip::kBadConfig && why != bad_config_reason[size_t(c)])
          log_warning(c == 0 ? "camera_left" : "camera_right", "frame " + std::to_string(f) + " not captured: " + why);
        bad_config_reason[size_t(c)] = why;
        auto& frames = cam_frames[size_t(c)];
        if (f < frames.size()) frames[size_t(f)].decided = true, frames[size_t(f)].skip = s;
        log_debug(c == 0 ? "camera_left" : "camera_right",
                  "frame " + std::to_string(f) + " at " + std::to_string(double(t) / 1e6) + " us: " +
                      (s == Skip::kNone ? "captured" : s == Skip::kDisabled ? "capture off" : "bad settings"));
        return s;
      });
      cam.set_frame_observer([this, c](uint64_t, ps_t start, ps_t end) {
        cam_frames[size_t(c)].push_back({start, false, camera::CameraModule::Skip::kNone});
        irq.raise(__builtin_ctz(c == 0 ? lines::CAM_LEFT_FRAME_START : lines::CAM_RIGHT_FRAME_START), start);
        irq.raise(__builtin_ctz(c == 0 ? lines::CAM_LEFT_FRAME_END : lines::CAM_RIGHT_FRAME_END), end);
      });
      for (uint32_t l : {c == 0 ? lines::CAM_LEFT_FRAME_START : lines::CAM_RIGHT_FRAME_START,
                         c == 0 ? lines::CAM_LEFT_FRAME_END : lines::CAM_RIGHT_FRAME_END})
        irq.set_predictor(__builtin_ctz(l), [&cam] { return cam.next_frame_start_ps(); });

      // I2C master on this camera's header, the sensor's two-wire slave on its bus.
      I2cSide& s = i2c[size_t(c)];
      s.slave = std::make_unique<i2c::D5mI2cSlave>(cam.sensor().registers());
      s.bus.attach(s.slave.get());
      s.core = std::make_unique<i2c::I2cMasterCore>(s.bus, p.ctrl.hz);
      const int line = __builtin_ctz(c == 0 ? lines::I2C_LEFT : lines::I2C_RIGHT);
      s.core->set_irq([this, line](ps_t when) { irq.raise(line, when); });
      irq.set_predictor(line, [this, c]() -> ps_t {
        const ps_t b = i2c[size_t(c)].core->busy_until();
        return b > now_ps() ? b : kNever;
      });
      i2c_regs[size_t(c)] = std::make_unique<bus::RegisterBlock>((std::string("i2c_") + side + "_regs").c_str(), rm::kType_i2c);
      bus::RegisterBlock& ir = *i2c_regs[size_t(c)];
      i2c::I2cMasterCore* core = s.core.get();
      ir.reg("PRESCALE").on_write([core](uint32_t v, uint32_t, ps_t t) { core->write_prescale(v, t); return true; });
      ir.reg("PRESCALE").on_read([core](ps_t) { return core->read_prescale(); });
      ir.reg("CTRL").on_write([core](uint32_t v, uint32_t, ps_t t) { core->write_ctrl(v, t); return true; });
      ir.reg("CTRL").on_read([core](ps_t) { return core->read_ctrl(); });
      ir.reg("TXR").on_write([core](uint32_t v, uint32_t, ps_t t) { core->write_txr(v, t); return true; });
      ir.reg("RXR").on_read([core](ps_t t) { return core->read_rxr(t); });
      ir.reg("CMD").on_write([core](uint32_t v, uint32_t, ps_t t) { core->write_cmd(v, t); return true; });
      ir.reg("STATUS").on_read([core](ps_t t) { return core->read_status(t); });
    }
  }

  // ---------------------------------------------------------------- VGA, board, spare
  void build_vga() {
    vga_regs.reg("DISPLAY").on_write([this](uint32_t v, uint32_t, ps_t t) {
      if (mask_shift(v, rm::vga::DISPLAY_SOURCE_MASK) > 2) return false;
      display.write(t, v);
      return true;
    });
    vga_regs.reg("FRAME_COUNT").on_read([this](ps_t t) {
      catch_up(t);
      return uint32_t(p.vga.scanout().frames_shown());
    });
    vga_regs.reg("UNDERFLOWS").on_read([this](ps_t t) {
      catch_up(t);
      return uint32_t(p.vga.scanout().stats().underflows);
    });
    const vga::VgaTiming timing(p.vga.scanout().config().timing);
    p.vga.scanout().set_display_selector([this, timing](uint64_t f) {
      const uint32_t v = display.at(timing.time(f, 0, 0));
      const uint32_t src = mask_shift(v, rm::vga::DISPLAY_SOURCE_MASK);
      return vga::VgaScanout::FrameDisplay{src == 0 ? vga::DisplayMode::kDisparity
                                           : src == 1 ? vga::DisplayMode::kLeft
                                                      : vga::DisplayMode::kRight,
                                           (v & rm::vga::DISPLAY_FALSE_COLOUR_MASK) != 0,
                                           (v & rm::vga::DISPLAY_ENABLE_MASK) != 0};
    });
  }

  void build_board() {
    board_regs.reg("SWITCHES").set(p.switches);
    board_regs.reg("SCENE_SIZE").set(uint32_t(p.width) | uint32_t(p.height) << 16);
    board_regs.reg("FRAMES").set(p.frames);
    board_regs.reg("TIME_US").on_read([](ps_t t) { return uint32_t(t / 1000000); });
    board_regs.reg("TORN_FRAMES").on_read([this](ps_t t) {
      catch_up(t);
      return uint32_t(self.torn_frames_);
    });
  }

  void build_spare() {
    copy.clk = &p.ctrl;
    copy.certain_until = [this]() -> uint64_t {
      const ps_t h = runner ? runner->horizon() : 0;
      return h == kNever ? kNever : p.ctrl.at_or_after(h) + kSpareStartCycles;
    };
    spare_w = p.fifo[size_t(kSpareW)];
    spare_r = p.fifo[size_t(kSpareR)];
    if (!spare_w || !spare_r) throw std::logic_error("board: the spare ports need their FIFOs");
    spare_w->attach(mem::AsyncFifo::kWrite, &copy.writer);
    spare_r->attach(mem::AsyncFifo::kRead, &copy.reader);
    copy.rfifo = spare_r;
    spare_regs.reg("CTRL").on_write([this](uint32_t v, uint32_t old, ps_t t) {
      const bool en = v & rm::spare::CTRL_ENABLE_MASK, was = old & rm::spare::CTRL_ENABLE_MASK;
      if (en == was) return true;
      catch_up(t);
      const uint64_t e = p.ctrl.at_or_after(t) + kSpareStartCycles;
      if (en) {
        const uint32_t period = spare_regs.reg("PERIOD").value();
        if (period < 2) return false;
        if (!copy.segs.empty() && copy.segs.back().stop > e) return false;
        copy.segs.push_back({e, kNever, period});
      } else {
        CopyEngine::Segment& s = copy.segs.back();
        s.stop = std::max(e, s.start);
      }
      return true;
    });
    spare_regs.reg("WORDS").on_read([this](ps_t t) {
      catch_up(t);
      spare_w->advance_attached_to(t);
      return uint32_t(copy.writes - copy.overruns);
    });
    spare_regs.reg("UNDERRUNS").on_read([this](ps_t t) {
      catch_up(t);
      spare_r->advance_attached_to(t);
      return uint32_t(copy.underruns);
    });
    spare_regs.reg("OVERRUNS").on_read([this](ps_t t) {
      catch_up(t);
      spare_w->advance_attached_to(t);
      return uint32_t(copy.overruns);
    });
  }
};

FirmwareBoard::FirmwareBoard(const FirmwareBoardParts& parts, const std::string& program, double quantum_us,
                             double watchdog_s)
    : impl_(std::make_unique<Impl>(*this, parts)) {
  const FirmwareProgram firmware = find_firmware(program);  // a built-in or a shared object
  Impl& m = *impl_;
  m.build_board();
  m.build_memctrl();
  m.build_pu();
  m.build_cameras();
  m.build_vga();
  m.build_spare();

  cpu::FirmwareRunner::Config rc;
  rc.program = program;
  rc.quantum = sc_core::sc_time(quantum_us, sc_core::SC_US);
  rc.watchdog_s = watchdog_s;
  rc.irq_status_addr = rm::kIrqBase + rm::irq::STATUS;
  rc.volatile_read = [](uint32_t addr) {
    for (const auto& b : rm::kBlocks)
      if (addr >= b.base && addr < b.base + rm::kBlockSize)
        for (std::size_t i = 0; i < b.type->num_regs; ++i)
          if (b.type->regs[i].offset == addr - b.base) return b.type->regs[i].is_volatile;
    return true;  // unmapped: the error response is the same either way
  };
  rc.log = [](int level, const std::string& msg) {
    if (level <= 0) log_debug("firmware", msg);
    else if (level == 1) log_info("firmware", msg);
    else log_warning("firmware", msg);
  };
  m.runner = std::make_unique<cpu::FirmwareRunner>("cpu", firmware.entry, rc, m.irq);
  m.runner->socket.bind(m.router.target);

  // The MMIO map, one block per register-map instance, in the generated order.
  for (const auto& b : rm::kBlocks) {
    const std::string n = b.name;
    bus::RegisterBlock* blk = n == "board"        ? &m.board_regs
                              : n == "irq"        ? &m.irq.block()
                              : n == "i2c_left"   ? m.i2c_regs[0].get()
                              : n == "i2c_right"  ? m.i2c_regs[1].get()
                              : n == "camif_left" ? m.camif_regs[0].get()
                              : n == "camif_right"? m.camif_regs[1].get()
                              : n == "memctrl"    ? &m.memctrl_regs
                              : n == "pu"         ? &m.pu_regs
                              : n == "vga"        ? &m.vga_regs
                              : n == "spare"      ? &m.spare_regs
                                                  : nullptr;
    if (!blk) throw std::logic_error("board: no model for register-map block " + n);
    blk->on_error = [n](const std::string& what) { log_debug("bus", n + ": " + what); };
    m.router.map(blk->socket, b.base, rm::kBlockSize, n);
  }
}

FirmwareBoard::~FirmwareBoard() = default;

uint64_t FirmwareBoard::limit_step(uint64_t limit) {
  Impl& m = *impl_;
  m.poll_losses();
  const ps_t h = m.runner->horizon();
  if (h == kNever) return limit;
  return std::min(limit, m.p.ctrl.at_or_after(h));
}

void FirmwareBoard::pu_frame_done(const pu::PuFrameRecord& f) {
  impl_->irq.raise(__builtin_ctz(lines::PU_DONE), impl_->p.puclk.edge(f.done_edge));
}

uint32_t FirmwareBoard::disparity_base(uint32_t n) {
  Impl& m = *impl_;
  const auto& g = m.engine.addr_gen(kDispPort).config();
  m.disp_frames[n] = {m.port_base[size_t(kDispPort)].at(m.ctrl_time()), g.words_per_line, g.line_stride, g.lines_per_frame};
  return m.disp_frames[n].base;
}

uint32_t FirmwareBoard::port_base_now(int port) const {
  return impl_->port_base[size_t(port)].at(impl_->ctrl_time());
}

FirmwareBoard::DispFrame FirmwareBoard::disparity_frame(uint32_t n) const {
  auto it = impl_->disp_frames.find(n);
  return it == impl_->disp_frames.end() ? DispFrame{} : it->second;
}

bool FirmwareBoard::firmware_done() const { return impl_->runner->finished(); }
int FirmwareBoard::exit_code() const { return impl_->runner->exit_code(); }
const std::string& FirmwareBoard::crash() const { return impl_->runner->crash(); }
double FirmwareBoard::finish_us() const { return double(impl_->runner->finish_ps()) / 1e6; }
bool FirmwareBoard::failed() const { return !firmware_done() || exit_code() != 0; }

bool FirmwareBoard::quiescent() {
  Impl& m = *impl_;
  if (m.runner->finished() && m.continuous_since != kNever) {
    // Nobody is left to stop it: release no further frame (the frame running still finishes).
    log_warning("pu", "the firmware returned with the processing unit in continuous mode: no further frames");
    m.continuous_since = kNever;
  }
  return !m.pu.running() && m.releases.size() <= m.pu.frames_done() && m.continuous_since == kNever;
}

json FirmwareBoard::stats() const {
  const Impl& m = *impl_;
  const auto& rs = m.runner->stats();
  json j;
  j["program"] = m.runner ? std::string(m.runner->name()) : "";
  j["finished"] = m.runner->finished();
  j["exit_code"] = m.runner->exit_code();
  j["finish_us"] = double(m.runner->finish_ps()) / 1e6;
  if (!m.runner->crash().empty()) j["crash"] = m.runner->crash();  // then finish_us is the crash's time
  j["reads"] = rs.reads;
  j["writes"] = rs.writes;
  j["bus_errors_seen"] = rs.bus_errors;
  j["syncs"] = rs.syncs;
  j["irq_waits"] = rs.irq_waits;
  j["irq_timeouts"] = rs.irq_timeouts;
  j["errors_logged"] = rs.errors_logged;
  j["writes_behind_controller"] = m.writes_behind;
  j["pu_starts_late"] = m.pu_starts_late;
  json blocks = json::object();
  auto put = [&](const std::string& n, const bus::RegisterBlock& b) {
    const auto& s = b.stats();
    blocks[n] = {{"reads", s.reads}, {"writes", s.writes}, {"address_errors", s.address_errors},
                 {"command_errors", s.command_errors}, {"burst_errors", s.burst_errors},
                 {"byte_enable_errors", s.byte_enable_errors}, {"refused_writes", s.refused_writes}};
  };
  put("board", m.board_regs);
  put("irq", const_cast<irq::IrqController&>(m.irq).block());
  put("i2c_left", *m.i2c_regs[0]);
  put("i2c_right", *m.i2c_regs[1]);
  put("camif_left", *m.camif_regs[0]);
  put("camif_right", *m.camif_regs[1]);
  put("memctrl", m.memctrl_regs);
  put("pu", m.pu_regs);
  put("vga", m.vga_regs);
  put("spare", m.spare_regs);
  j["bus"] = {{"transactions", m.router.transactions()}, {"unmapped", m.router.unmapped()}, {"blocks", blocks}};
  json irqs = json::object();
  for (const auto& f : rm::kFieldSet_irq_lines) {
    std::string name = f.name;
    for (char& ch : name) ch = char(std::tolower(static_cast<unsigned char>(ch)));
    irqs[name] = {{"raised", m.irq.stats().raised[f.lsb]}, {"overruns", m.irq.stats().overruns[f.lsb]}};
  }
  j["irq"] = irqs;
  for (int c = 0; c < 2; ++c) {
    const auto& mc = m.i2c[size_t(c)].core->counters();
    const auto& bc = m.i2c[size_t(c)].bus.counters();
    j["i2c"][c == 0 ? "left" : "right"] = {{"commands", mc.commands}, {"ignored_commands", mc.ignored_commands},
                                           {"nacks", mc.nacks}, {"overspeed_commands", mc.overspeed_commands},
                                           {"bytes_written", mc.bytes_written}, {"bytes_read", mc.bytes_read},
                                           {"bus_time_us", double(mc.bus_time_ps) / 1e6},
                                           {"transfers", bc.transfers}, {"address_nacks", bc.address_nacks},
                                           {"scl_khz", m.i2c[size_t(c)].core->scl_hz() / 1e3}};
  }
  j["spare"] = {{"segments", m.copy.segs.size()}, {"reads", m.copy.reads}, {"underruns", m.copy.underruns},
                {"writes", m.copy.writes}, {"overruns", m.copy.overruns}};
  j["leds"] = m.board_regs.reg("LEDS").value();
  j["switches"] = m.p.switches;
  j["pu_frames_released"] = m.releases.size();
  for (int c = 0; c < 2; ++c) {
    uint64_t bad = 0;
    for (const auto& f : m.cam_frames[size_t(c)]) bad += f.skip == camera::CameraModule::Skip::kBadConfig;
    j["camera_frames_bad_config"][c == 0 ? "left" : "right"] = bad;
  }
  return j;
}

std::vector<std::string> FirmwareBoard::losses() const {
  std::vector<std::string> v;
  const Impl& m = *impl_;
  if (m.copy.underruns) v.push_back("spare copy engine: " + std::to_string(m.copy.underruns) + " words due while R3's FIFO was empty");
  if (m.copy.overruns) v.push_back("spare copy engine: " + std::to_string(m.copy.overruns) + " words lost at W3's full FIFO");
  for (const auto& f : rm::kFieldSet_irq_lines)
    if (m.irq.stats().overruns[f.lsb])
      v.push_back(std::string("interrupt ") + f.name + ": " + std::to_string(m.irq.stats().overruns[f.lsb]) +
                  " events while still pending");
  return v;
}

}  // namespace stereovp::platform
