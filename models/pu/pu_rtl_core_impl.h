#pragma once
// PuCore on one Verilated instance of rtl/pu/pu_arch.v, for any Verilated class V built from it
// (with TRACE): the five architectures of stereovp_pu_arch<N> (pu_rtl_core.cpp) and the test
// builds of other parameter settings (tests/rtl: the non-pipelined PU, PIPELINE = 0).
// Include V's header before this one, and nothing SystemC-related before either.
#include <memory>
#include <stdexcept>
#include <string>

#include "verilated.h"
#include "verilated_vcd_c.h"

#include "pu/pu_core.h"

namespace stereovp::pu {

template <class V>
class RtlPuCore final : public PuCore {
 public:
  explicit RtlPuCore(int arch) : arch_(arch), ctx_(std::make_unique<VerilatedContext>()) {
    ctx_->randReset(0);
    m_ = std::make_unique<V>(ctx_.get(), "pu");
    m_->clk = 0;
    m_->eval();
  }
  ~RtlPuCore() override {
    close_waveform();
    m_->final();
  }

  void set_inputs(const PuInputs& in) override {
    m_->rst = in.rst;
    m_->start = in.start;
    m_->width = in.width;
    m_->height = in.height;
    m_->threshold = in.threshold;
    m_->l_empty = in.l_empty;
    m_->l_rdata = in.l_rdata;
    m_->r_empty = in.r_empty;
    m_->r_rdata = in.r_rdata;
    m_->o_full = in.o_full;
    m_->eval();
    if (vcd_) dump_fall();  // clk low and the next edge's inputs: between two rising edges
  }

  PuOutputs outputs() const override {
    PuOutputs o;
    o.busy = m_->busy;
    o.done = m_->done;
    o.frame_count = m_->frame_count;
    o.stall_count = m_->stall_count;
    o.l_rinc = m_->l_rinc;
    o.r_rinc = m_->r_rinc;
    o.o_winc = m_->o_winc;
    o.o_wdata = m_->o_wdata;
    return o;
  }

  void clock() override {
    if (vcd_ && fall_pending_) settle_fall();  // two edges without set_inputs between them
    m_->clk = 1;
    m_->eval();
    if (vcd_) dump_rise();
    // Back to clk low; the falling edge has no logic, so it is settled by the next set_inputs()
    // (one eval per half cycle saved), which also dumps it when a waveform is open.
    m_->clk = 0;
    ++edge_;
  }

  PuOutputs step(const PuInputs& in) override {  // PuCore::step without the virtual calls
    set_inputs(in);
    const PuOutputs o = outputs();
    clock();
    return o;
  }

  int arch() const override { return arch_; }

  // Edge by edge as step(), with only the head words written per edge (the flags are low for the
  // whole run) and no PuInputs/PuOutputs copies: the driver's run-ahead without a virtual call
  // per edge. With a waveform open every edge is dumped as step() dumps it.
  void run_settled(SettledRun& s) override {
    if (!m_->busy || s.max_reads == 0 || s.max_writes == 0)
      throw std::logic_error("RtlPuCore: settled run outside a frame or with nothing settled");
    s.read_edges.clear();
    s.write_edges.clear();
    s.write_words.clear();
    s.frame_ended = false;
    m_->rst = m_->start = m_->l_empty = m_->r_empty = m_->o_full = 0;
    const uint32_t frames = m_->frame_count;
    uint64_t e = 0, reads = 0;
    while (e < s.max_edges) {
      m_->l_rdata = s.l_words[reads];
      m_->r_rdata = s.r_words[reads];
      m_->eval();
      if (vcd_) dump_fall();
      if (!m_->busy) throw std::logic_error("RtlPuCore: an edge of a settled run was not busy");
      const bool winc = m_->o_winc;
      if (m_->l_rinc) s.read_edges.push_back(e), ++reads;
      if (winc) s.write_edges.push_back(e), s.write_words.push_back(m_->o_wdata);
      clock();
      ++e;
      if (winc && m_->frame_count != frames) {  // the frame's last word (stereo_pu.v: frames counts at winc)
        s.frame_ended = true;
        break;
      }
      if (reads == s.max_reads || s.write_edges.size() == s.max_writes) break;  // a flag needs looking up
    }
    s.edges = e;
  }

  // stereo_pu.v: every register is written only under rst, init (start & ~busy), en (needs
  // stepping), push (l_rinc: needs en), or, in the sequencing block, stepping or pend (busy).
  // So with rst and start low and busy low an edge holds every register, and the outputs are
  // registers or terms of stepping/pend; only a waveform would show the edge (and it counts
  // the edges it is given to know their times).
  bool idle_edges_are_noops() const override { return !vcd_; }

  void open_waveform(const WaveformRequest& w) override {
    if (vcd_) throw std::logic_error("PU waveform already open");
    ctx_->traceEverOn(true);
    auto vcd = std::make_unique<VerilatedVcdC>();
    m_->trace(vcd.get(), 99);
    vcd->set_time_unit("1ps");  // timing::ps_t, whatever the thread's context says
    vcd->set_time_resolution("1ps");
    vcd->open(w.path.c_str());
    if (!vcd->isOpen()) throw std::runtime_error("cannot write the RTL waveform '" + w.path + "'");
    vcd_ = std::move(vcd);
    wave_ = w;
    edge_ = w.next_edge;
    fall_pending_ = false;
  }

 private:
  // Rising edge edge_ at clk.edge(edge_); its falling edge half a period later. Verilator's
  // first dump writes every signal's value: the window's start shows the state there.
  void dump_rise() {
    const timing::ps_t t = wave_.clk.edge(edge_);
    if (t > wave_.to) return close_waveform();  // past the window: tracing off for the rest of the run
    if (t >= wave_.from) vcd_->dump(t);
    fall_pending_ = true;
  }
  void dump_fall() {
    if (!fall_pending_) return;
    fall_pending_ = false;
    const timing::ps_t rise = wave_.clk.edge(edge_ - 1);
    const timing::ps_t t = rise + (wave_.clk.edge(edge_) - rise) / 2;
    if (t >= wave_.from && t <= wave_.to) vcd_->dump(t);
  }
  void settle_fall() {
    m_->eval();
    dump_fall();
  }
  void close_waveform() {
    if (!vcd_) return;
    if (fall_pending_) settle_fall();
    vcd_->close();
    vcd_.reset();
  }

  int arch_;
  std::unique_ptr<VerilatedContext> ctx_;
  std::unique_ptr<V> m_;
  uint64_t edge_ = 0;  // index of the next rising edge (counted only while a waveform is open)
  std::unique_ptr<VerilatedVcdC> vcd_;
  WaveformRequest wave_;
  bool fall_pending_ = false;  // the last rising edge's falling half is not dumped yet
};

}  // namespace stereovp::pu
