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

#include "pu/pu_rtl_direct.h"

#include <stdexcept>
#include <string>

namespace stereovp::pu {

namespace {

struct ArchGeom {
  int window;
  int range;
};

ArchGeom geom(int arch) {
  switch (arch) {
    case 1:
    case 2: return {3, 32};
    case 3:
    case 4: return {3, 64};
    case 5: return {5, 64};
    default: throw std::invalid_argument("PU arch must be 1..5, got " + std::to_string(arch));
  }
}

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

std::unique_ptr<PuCore> make_pu_core(int arch) {
  switch (arch) {
    case 1: return std::make_unique<PuCoreImpl<Vpu_arch1>>(1);
    case 2: return std::make_unique<PuCoreImpl<Vpu_arch2>>(2);
    case 3: return std::make_unique<PuCoreImpl<Vpu_arch3>>(3);
    case 4: return std::make_unique<PuCoreImpl<Vpu_arch4>>(4);
    case 5: return std::make_unique<PuCoreImpl<Vpu_arch5>>(5);
    default: throw std::invalid_argument("PU arch must be 1..5, got " + std::to_string(arch));
  }
}

int pu_latency(int arch, int width) {
  const int r = (geom(arch).window - 1) / 2;
  return r * width + r + 4;
}

uint64_t pu_frame_cycles(int arch, int width, int height) {
  return uint64_t(width) * uint64_t(height) + uint64_t(pu_latency(arch, width)) + 2;
}

std::vector<uint32_t> pack_words(const cv::Mat& gray) {
  if (gray.type() != CV_8UC1) throw std::invalid_argument("pack_words: CV_8UC1 image expected");
  const int wpl = (gray.cols + 3) / 4;
  std::vector<uint32_t> words(size_t(wpl) * size_t(gray.rows), 0u);
  for (int y = 0; y < gray.rows; ++y) {
    const uint8_t* row = gray.ptr<uint8_t>(y);
    uint32_t* w = &words[size_t(y) * size_t(wpl)];
    for (int x = 0; x < gray.cols; ++x) w[x >> 2] |= uint32_t(row[x]) << (8 * (x & 3));
  }
  return words;
}

cv::Mat unpack_words(const std::vector<uint32_t>& words, int width, int height) {
  const int wpl = (width + 3) / 4;
  if (words.size() != size_t(wpl) * size_t(height))
    throw std::runtime_error("PU output: " + std::to_string(words.size()) + " words, expected " +
                             std::to_string(size_t(wpl) * size_t(height)));
  cv::Mat out(height, width, CV_8UC1);
  for (int y = 0; y < height; ++y) {
    uint8_t* row = out.ptr<uint8_t>(y);
    const uint32_t* w = &words[size_t(y) * size_t(wpl)];
    for (int x = 0; x < wpl * 4; ++x) {
      const uint8_t b = uint8_t(w[x >> 2] >> (8 * (x & 3)));
      if (x < width)
        row[x] = b;
      else if (b != 0)
        throw std::runtime_error("PU output: nonzero padding byte in line " + std::to_string(y));
    }
  }
  return out;
}

PuRtlDirect::PuRtlDirect(int arch) : core_(make_pu_core(arch)) { reset(); }
PuRtlDirect::~PuRtlDirect() = default;

void PuRtlDirect::reset(int n) {
  in_ = PuInputs{};
  in_.rst = true;
  core_->set_inputs(in_);
  for (int i = 0; i < n; ++i) core_->clock();
  in_.rst = false;
  core_->set_inputs(in_);
  out_ = core_->outputs();
}

void PuRtlDirect::set_stalls(std::optional<StallConfig> cfg) {
  stalls_ = cfg;
  if (cfg) rng_.seed(cfg->seed);
  burst_left_ = 0;
}

void PuRtlDirect::start_frame(const cv::Mat& left, const cv::Mat& right, int threshold) {
  const ArchGeom g = geom(arch());
  if (left.type() != CV_8UC1 || right.type() != CV_8UC1)
    throw std::invalid_argument("PU input images must be CV_8UC1 (camera gray)");
  if (left.size() != right.size()) throw std::invalid_argument("PU input images differ in size");
  if (left.cols < g.window || left.rows < g.window || left.cols > kPuMaxWidth || left.rows > 65535)
    throw std::invalid_argument("PU frame size " + std::to_string(left.cols) + "x" + std::to_string(left.rows) +
                                " outside " + std::to_string(g.window) + ".." + std::to_string(kPuMaxWidth) +
                                " x " + std::to_string(g.window) + "..65535");
  if (threshold < 0 || threshold > 255) throw std::invalid_argument("PU threshold must be 0..255");
  if (out_.busy) throw std::logic_error("PU busy: previous frame not finished");
  l_words_ = pack_words(left);
  r_words_ = pack_words(right);
  l_pos_ = r_pos_ = 0;
  out_words_.clear();
  out_words_.reserve(l_words_.size());
  in_.width = uint16_t(left.cols);
  in_.height = uint16_t(left.rows);
  in_.threshold = uint8_t(threshold);
  start_pending_ = true;
  cycles_ = 0;
  injected_ = 0;
}

void PuRtlDirect::cycle() {
  // Drive this cycle's inputs (FWFT FIFO heads and stall injection), settle, clock.
  bool stall_l = false, stall_r = false, stall_o = false;
  if (stalls_) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    if (burst_left_ == 0 && u(rng_) < stalls_->p_burst) {
      burst_left_ = 1 + int(rng_() % uint64_t(stalls_->max_burst));
      burst_kind_ = int(rng_() % 4);
    }
    if (burst_left_ > 0) {
      --burst_left_;
      stall_l = burst_kind_ == 0 || burst_kind_ == 2;
      stall_r = burst_kind_ == 1 || burst_kind_ == 2;
      stall_o = burst_kind_ == 3;
    }
    stall_l = stall_l || u(rng_) < stalls_->p_empty;
    stall_r = stall_r || u(rng_) < stalls_->p_empty;
    stall_o = stall_o || u(rng_) < stalls_->p_full;
  }
  const bool l_avail = l_pos_ < l_words_.size() && !stall_l;
  const bool r_avail = r_pos_ < r_words_.size() && !stall_r;
  in_.start = start_pending_;
  in_.l_empty = !l_avail;
  in_.r_empty = !r_avail;
  in_.l_rdata = l_avail ? l_words_[l_pos_] : 0xDEADBEEFu;  // garbage when empty
  in_.r_rdata = r_avail ? r_words_[r_pos_] : 0xDEADBEEFu;
  in_.o_full = stall_o;
  core_->set_inputs(in_);
  const PuOutputs o = core_->outputs();
  if (start_pending_ || o.busy) injected_ += (stall_l || stall_r || stall_o) ? 1 : 0;
  if (o.l_rinc) {
    if (!l_avail) throw std::runtime_error("PU read the left FIFO while empty");
    ++l_pos_;
  }
  if (o.r_rinc) {
    if (!r_avail) throw std::runtime_error("PU read the right FIFO while empty");
    ++r_pos_;
  }
  if (o.o_winc) {
    if (stall_o) throw std::runtime_error("PU wrote the output FIFO while full");
    out_words_.push_back(o.o_wdata);
  }
  core_->clock();
  start_pending_ = false;
  ++cycles_;
  in_.start = false;
  out_ = core_->outputs();
}

uint64_t PuRtlDirect::step(uint64_t n, bool until_done) {
  uint64_t i = 0;
  for (; i < n; ++i) {
    if (until_done && !start_pending_ && out_.done) break;
    cycle();
  }
  return i;
}

RtlFrameResult run_frame(int arch, const cv::Mat& left, const cv::Mat& right, int threshold,
                         std::optional<uint64_t> stall_seed) {
  PuRtlDirect pu(arch);
  if (stall_seed) {
    StallConfig cfg;
    cfg.seed = *stall_seed;
    pu.set_stalls(cfg);
  }
  pu.start_frame(left, right, threshold);
  const uint64_t nominal = pu_frame_cycles(arch, left.cols, left.rows);
  const uint64_t limit = stall_seed ? nominal * 64 + 100000 : nominal + 16;
  pu.step(limit, true);
  if (!pu.frame_done())
    throw std::runtime_error("PU did not finish the frame within " + std::to_string(limit) + " cycles (" +
                             std::to_string(pu.output_words().size()) + " words out)");
  RtlFrameResult r;
  r.disparity = unpack_words(pu.output_words(), left.cols, left.rows);
  r.cycles = pu.cycles();
  r.stall_cycles = pu.stall_cycles();
  if (pu.input_words_left() != 0) throw std::runtime_error("PU finished without reading all input words");
  return r;
}

}  // namespace stereovp::pu
