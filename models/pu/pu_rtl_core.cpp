// Verilated headers first: nothing SystemC-related may precede them.
#include "Vpu_arch1.h"
#include "Vpu_arch2.h"
#include "Vpu_arch3.h"
#include "Vpu_arch4.h"
#include "Vpu_arch5.h"
#include "verilated.h"
#ifdef STEREOVP_PU_TRACE
#include "verilated_vcd_c.h"
#endif

#include "pu/pu_rtl_core.h"

#include <stdexcept>
#include <string>

namespace stereovp::pu {

namespace {

template <class V>
class PuCoreImpl final : public PuCore {
 public:
  explicit PuCoreImpl(int arch) : arch_(arch), ctx_(std::make_unique<VerilatedContext>()) {
    ctx_->randReset(0);
    m_ = std::make_unique<V>(ctx_.get(), "pu");
    m_->clk = 0;
    m_->eval();
  }
  ~PuCoreImpl() override {
#ifdef STEREOVP_PU_TRACE
    if (tfp_) tfp_->close();
#endif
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
    m_->clk = 1;
    m_->eval();
#ifdef STEREOVP_PU_TRACE
    if (tfp_) tfp_->dump(2 * ticks_ + 1);
#endif
    // Back to clk low; the falling edge has no logic, so it is settled by the next set_inputs()
    // (one eval per half cycle saved) unless a trace wants to see it.
    m_->clk = 0;
#ifdef STEREOVP_PU_TRACE
    if (tfp_) {
      m_->eval();
      tfp_->dump(2 * ticks_ + 2);
    }
#endif
    ++ticks_;
  }

  PuOutputs step(const PuInputs& in) override {  // PuCore::step without the virtual calls
    set_inputs(in);
    const PuOutputs o = outputs();
    clock();
    return o;
  }

  int arch() const override { return arch_; }

  // stereo_pu.v: every register is written only under rst, init (start & ~busy), en (needs
  // stepping), push (l_rinc: needs en), or, in the sequencing block, stepping or pend (busy).
  // So with rst and start low and busy low an edge holds every register, and the outputs are
  // registers or terms of stepping/pend; only a trace would show the edge.
  bool idle_edges_are_noops() const override {
#ifdef STEREOVP_PU_TRACE
    if (tfp_) return false;
#endif
    return true;
  }

  bool open_trace(const std::string& vcd_path) override {
#ifdef STEREOVP_PU_TRACE
    ctx_->traceEverOn(true);
    tfp_ = std::make_unique<VerilatedVcdC>();
    m_->trace(tfp_.get(), 99);
    tfp_->open(vcd_path.c_str());
    return true;
#else
    (void)vcd_path;
    return false;
#endif
  }

 private:
  int arch_;
  std::unique_ptr<VerilatedContext> ctx_;
  std::unique_ptr<V> m_;
  uint64_t ticks_ = 0;
#ifdef STEREOVP_PU_TRACE
  std::unique_ptr<VerilatedVcdC> tfp_;
#endif
};

}  // namespace

std::unique_ptr<PuCore> make_rtl_pu_core(int arch) {
  switch (arch) {
    case 1: return std::make_unique<PuCoreImpl<Vpu_arch1>>(1);
    case 2: return std::make_unique<PuCoreImpl<Vpu_arch2>>(2);
    case 3: return std::make_unique<PuCoreImpl<Vpu_arch3>>(3);
    case 4: return std::make_unique<PuCoreImpl<Vpu_arch4>>(4);
    case 5: return std::make_unique<PuCoreImpl<Vpu_arch5>>(5);
    default: throw std::invalid_argument("PU arch must be 1..5, got " + std::to_string(arch));
  }
}

}  // namespace stereovp::pu
