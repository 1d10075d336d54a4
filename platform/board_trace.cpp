#include "board_trace.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "board_firmware.h"
#include "board_report.h"
#include "golden/errors.h"
#include "golden/image_io.h"
#include "trace/writers.h"

namespace stereovp::platform {

using trace::Event;
using trace::Group;
using timing::ps_t;

namespace {

class CameraTrace final : public trace::CameraProbe {
 public:
  CameraTrace(trace::Recorder& rec, int cam) : rec_(rec), cam_(cam), scope_(cam == 0 ? "left" : "right") {
    rec.name_track(trace::kCameras, cam, std::string("camera ") + scope_);
  }
  void frame(const trace::CameraFrame& f) override {
    frames_.push_back(rec_.events().size());
    rec_.add({trace::kCameras, cam_, f.start_ps, f.end_ps, false, "camera", "frame",
              {{"frame", f.frame}, {"outcome", f.outcome}}});
    trace::Signal& fval = rec_.signal("cameras", scope_ + "_fval");
    trace::Signal& lval = rec_.signal("cameras", scope_ + "_lval");
    fval.set(f.start_ps, 1);
    for (int r = 0; r < f.rows; ++r) {  // at the edges the camera used (a jittered PIXCLK's too)
      const std::uint64_t e = f.first_edge + std::uint64_t(r) * f.row_pixclks;
      const ps_t t0 = f.pixclk.edge(e), t1 = f.pixclk.edge(e + f.width_pixclks);
      lval.set(t0, 1);
      lval.set(t1, 0);
      if (rec_.options().lines)
        rec_.add({trace::kCameras, cam_, t0, t1, false, "camera_line", "line", {{"frame", f.frame}, {"row", r}}});
    }
    fval.set(f.end_ps, 0);
  }
  void decided(std::uint64_t frame, const char* outcome) override {
    if (frame < frames_.size()) rec_.event(frames_[frame]).args["outcome"] = outcome;
  }

 private:
  trace::Recorder& rec_;
  int cam_;
  std::string scope_;
  std::vector<std::size_t> frames_;  // event index of each frame
};

class PuTrace final : public trace::PuProbe {
 public:
  PuTrace(trace::Recorder& rec, const timing::Clock& clk) : rec_(rec), clk_(clk) {
    rec.name_track(trace::kPu, 0, "frames");
    rec.name_track(trace::kPu, 1, "stalls");
  }
  void frame(std::uint64_t index, ps_t start, ps_t done, std::uint64_t cycles, std::uint64_t stalls) override {
    flush_stall();
    const ps_t end = clk_.edge(clk_.at_or_after(done) + 1);  // through the done edge's cycle
    rec_.add({trace::kPu, 0, start, end, false, "pu", "frame", {{"frame", index}, {"cycles", cycles}, {"stalls", stalls}}});
    rec_.signal("pu", "busy").set(start, 1);
    rec_.signal("pu", "busy").set(end, 0);
    rec_.signal("pu", "done").set(done, 1);
    rec_.signal("pu", "done").set(end, 0);
  }
  void stall(ps_t t0, ps_t t1) override {
    if (open_ && t0 == stall_end_) {
      stall_end_ = t1;
      ++stall_cycles_;
      return;
    }
    flush_stall();
    open_ = true;
    stall_begin_ = t0;
    stall_end_ = t1;
    stall_cycles_ = 1;
  }
  void flush_stall() {
    if (!open_) return;
    open_ = false;
    rec_.add({trace::kPu, 1, stall_begin_, stall_end_, false, "pu_stall", "stall", {{"cycles", stall_cycles_}}});
    rec_.signal("pu", "stall").set(stall_begin_, 1);
    rec_.signal("pu", "stall").set(stall_end_, 0);
  }

 private:
  trace::Recorder& rec_;
  timing::Clock clk_;
  bool open_ = false;
  ps_t stall_begin_ = 0, stall_end_ = 0;
  std::uint64_t stall_cycles_ = 0;
};

class VgaTrace final : public trace::VgaProbe {
 public:
  explicit VgaTrace(trace::Recorder& rec) : rec_(rec) { rec.name_track(trace::kVga, 0, "frames"); }
  void underflow(std::uint64_t frame, unsigned x, unsigned y, ps_t t) override {
    rec_.add({trace::kVga, 1, t, t, true, "vga", "underflow", {{"frame", frame}, {"x", x}, {"y", y}}});
    rec_.name_track(trace::kVga, 1, "underflows");
  }

 private:
  trace::Recorder& rec_;
};

// The monitor's frames and sync signals, from the VGA timing (the frames it showed).
void add_vga_frames(trace::Recorder& rec, const vga::VgaScanout& s) {
  const vga::VgaTiming& t = s.timing();
  trace::Signal& vsync = rec.signal("vga", "vsync");
  trace::Signal& active = rec.signal("vga", "active");
  for (std::uint64_t f = 0; f < s.frames_shown(); ++f) {
    const vga::Interval fr = t.frame(f), vs = t.vsync(f);
    rec.add({trace::kVga, 0, fr.begin_ps, fr.end_ps, false, "vga", "frame", {{"frame", f}}});
    for (unsigned l = 0; l < vga::VgaTiming::kVActive; ++l) {
      const vga::Interval a = t.active(f, l);
      active.set(a.begin_ps, 1);
      active.set(a.end_ps, 0);
    }
    vsync.set(vs.begin_ps, 1);
    vsync.set(vs.end_ps, 0);
  }
}

}  // namespace

struct BoardTrace::Probes {
  std::array<std::unique_ptr<CameraTrace>, 2> cam;
  std::unique_ptr<PuTrace> pu;
  std::unique_ptr<VgaTrace> vga;
};

void check_trace_paths(const TraceRequest& req) {
  for (const std::string& p : {req.timeline, req.vcd})
    if (!p.empty()) golden::check_writable(p);
  if (!req.timeline.empty() && req.timeline == req.vcd)
    throw InputError("--trace and --vcd name the same file '" + req.timeline + "'");
}

void trace_memory(trace::Recorder& rec, mem::Controller& ctrl, const std::array<mem::AsyncFifo*, mem::kPorts>& fifos) {
  std::vector<std::string> names;
  for (int p = 0; p < mem::kPorts; ++p) names.push_back(stats_port_name(p));
  ctrl.set_probe(rec.set_controller(ctrl.config().clk, names));
  for (int p = 0; p < mem::kPorts; ++p) {
    mem::AsyncFifo* f = fifos[size_t(p)];
    if (f) f->set_probe(rec.add_fifo(p, names[size_t(p)], f->config().depth, f->clock(mem::AsyncFifo::kWrite)));
  }
}

BoardTrace::BoardTrace(const TraceRequest& req, De2_70& board, BoardControl& control)
    : req_(req), board_(board), rec_(req.options), probes_(std::make_unique<Probes>()) {
  if (FirmwareBoard* fw = control.firmware_board()) firmware_ = std::make_unique<FirmwareTrace>(rec_, fw->trace_targets());
  trace_memory(rec_, board.engine(), board.fifos());
  for (int c = 0; c < 2; ++c) {
    probes_->cam[size_t(c)] = std::make_unique<CameraTrace>(rec_, c);
    board.camera(c).set_probe(probes_->cam[size_t(c)].get());
  }
  probes_->pu = std::make_unique<PuTrace>(rec_, board.config().puclk);
  board.pu().set_probe(probes_->pu.get());
  probes_->vga = std::make_unique<VgaTrace>(rec_);
  board.vga().scanout().set_probe(probes_->vga.get());
}

BoardTrace::~BoardTrace() {
  // The models outlive this recorder only until the board is torn down; no call comes after the run.
  board_.engine().set_probe(nullptr);
  for (mem::AsyncFifo* f : board_.fifos())
    if (f) f->set_probe(nullptr);
  for (int c = 0; c < 2; ++c) board_.camera(c).set_probe(nullptr);
  board_.pu().set_probe(nullptr);
  board_.vga().scanout().set_probe(nullptr);
}

void BoardTrace::add_faults(const nlohmann::json& records) {
  bool any = false;
  for (const nlohmann::json& r : records) {
    if (!r.value("applied", false) || !r["time_us"].is_number()) continue;
    const ps_t t = ps_t(std::llround(r["time_us"].get<double>() * 1e6));
    rec_.add({trace::kFaults, 0, t, t, true, "fault", r["type"].get<std::string>(),
              {{"type", r["type"]}, {"place", r["place"]}, {"time_us", r["time_us"]}, {"config", r["config"]}}});
    any = true;
  }
  if (any) rec_.name_track(trace::kFaults, 0, "faults");
}

void BoardTrace::write(ps_t simulated_ps) {
  probes_->pu->flush_stall();
  add_vga_frames(rec_, board_.vga().scanout());
  if (firmware_) firmware_->finish();
  rec_.other_data = req_.other_data;
  rec_.other_data["simulated_us"] = trace::format_us(simulated_ps);
  if (!req_.timeline.empty()) trace::write_timeline(rec_, req_.timeline);
  if (!req_.vcd.empty()) trace::write_vcd(rec_, req_.vcd);
}

}  // namespace stereovp::platform
