#pragma once
// Direct (no SystemC) driver of the Verilated disparity processing unit, any architecture 1..5.
//
// Two layers:
//  - PuCore: pin-level access to one Verilated pu_arch<N> instance (inputs, outputs, one clock).
//    A SystemC wrapper can drive the same pins from its own FIFOs/clock.
//  - PuRtlDirect: a cycle loop around a PuCore with first-word-fall-through input FIFO emulation
//    for the two 32-bit pixel-word streams, an output word sink, and optional random empty/full
//    stall injection. run_frame() is the one-call form.
//
// Word format (docs/rtl.md): 4 pixels per word, pixel x of a line in byte x mod 4
// (little-endian), every line starts on a word boundary, padding bytes are zero.
//
// This file defines no sc_time_stamp() (Verilator 5 keeps time in the VerilatedContext), so it
// links unchanged next to SystemC.
#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace stereovp::pu {

// Inputs of pu_arch<N> (clk and the pins below).
struct PuInputs {
  bool rst = false;
  bool start = false;
  uint16_t width = 0;
  uint16_t height = 0;
  uint8_t threshold = 10;
  bool l_empty = true;
  uint32_t l_rdata = 0;
  bool r_empty = true;
  uint32_t r_rdata = 0;
  bool o_full = false;
};

struct PuOutputs {
  bool busy = false;
  bool done = false;
  uint32_t frame_count = 0;
  uint32_t stall_count = 0;
  bool l_rinc = false;
  bool r_rinc = false;
  bool o_winc = false;
  uint32_t o_wdata = 0;
};

class PuCore {
 public:
  virtual ~PuCore() = default;
  // Applies the inputs with clk low and settles the combinational outputs.
  virtual void set_inputs(const PuInputs& in) = 0;
  virtual PuOutputs outputs() const = 0;
  // One rising clock edge; outputs() then shows the state after it. clk is left low and settled
  // by the next set_inputs() (the falling edge has no logic).
  virtual void clock() = 0;
  // set_inputs(in), the outputs before the edge, clock(): one call per cycle for a driver.
  virtual PuOutputs step(const PuInputs& in) {
    set_inputs(in);
    const PuOutputs o = outputs();
    clock();
    return o;
  }
  virtual int arch() const = 0;
  // Opt-in VCD tracing; only when the libraries were built with STEREOVP_PU_TRACE=ON.
  virtual bool open_trace(const std::string& vcd_path) = 0;
  // True if an edge with rst and start low while the core is not busy changes nothing that can
  // be observed (registers, outputs, a trace): a driver may then leave such edges out.
  virtual bool idle_edges_are_noops() const = 0;
};

// Throws std::invalid_argument for an arch outside 1..5.
std::unique_ptr<PuCore> make_pu_core(int arch);

// Pipeline latency of the PU in steps (docs/rtl.md): r*W + r + 4.
int pu_latency(int arch, int width);
// Cycles from the cycle sampling start to the cycle setting done, without stalls: W*H + latency + 2.
uint64_t pu_frame_cycles(int arch, int width, int height);
// Largest supported width (MAX_WIDTH of the Verilated tops).
constexpr int kPuMaxWidth = 1024;

// Packs a CV_8UC1 image into the PU's input words, line by line.
std::vector<uint32_t> pack_words(const cv::Mat& gray);
// Unpacks H lines of ceil(W/4) words; throws std::runtime_error if the count is wrong or a padding
// byte is not zero.
cv::Mat unpack_words(const std::vector<uint32_t>& words, int width, int height);

struct StallConfig {
  uint64_t seed = 1;
  double p_empty = 0.2;   // per cycle and input stream: present "empty" although a word is there
  double p_full = 0.2;    // per cycle: present "full"
  double p_burst = 0.002; // per cycle: start a burst of up to max_burst cycles of empty or full
  int max_burst = 64;
};

class PuRtlDirect {
 public:
  explicit PuRtlDirect(int arch);
  ~PuRtlDirect();

  PuCore& core() { return *core_; }
  int arch() const { return core_->arch(); }

  // Synchronous reset for `cycles` cycles (also done once by the constructor).
  void reset(int cycles = 2);
  void set_stalls(std::optional<StallConfig> cfg);

  // Queues the two images' words into the input FIFOs and pulses start with the given threshold.
  // Throws std::invalid_argument for bad sizes/types.
  void start_frame(const cv::Mat& left_gray, const cv::Mat& right_gray, int threshold);
  // Runs n clock cycles (or until the frame is done when until_done is set); returns cycles run.
  uint64_t step(uint64_t n, bool until_done = false);
  bool frame_done() const { return !start_pending_ && out_.done; }

  // Since start_frame.
  uint64_t cycles() const { return cycles_; }
  uint64_t stall_cycles() const { return out_.stall_count; }  // the PU's own counter
  uint64_t injected_stall_cycles() const { return injected_; }
  uint32_t frame_count() const { return out_.frame_count; }
  const std::vector<uint32_t>& output_words() const { return out_words_; }
  size_t input_words_left() const { return (l_words_.size() - l_pos_) + (r_words_.size() - r_pos_); }

 private:
  void cycle();
  std::unique_ptr<PuCore> core_;
  PuInputs in_;
  PuOutputs out_;
  std::vector<uint32_t> l_words_, r_words_, out_words_;
  size_t l_pos_ = 0, r_pos_ = 0;
  bool start_pending_ = false;
  uint64_t cycles_ = 0;
  uint64_t injected_ = 0;
  std::optional<StallConfig> stalls_;
  std::mt19937_64 rng_;
  int burst_left_ = 0;
  int burst_kind_ = 0;  // 0 left empty, 1 right empty, 2 both empty, 3 output full
};

struct RtlFrameResult {
  cv::Mat disparity;          // CV_8UC1, W x H
  uint64_t cycles = 0;        // start .. done, inclusive
  uint64_t stall_cycles = 0;  // the PU's stall-cycle counter
};

// One frame through a fresh Verilated PU. left/right: CV_8UC1 (camera gray), same size,
// 5 <= W <= 1024 (>= window), H >= window. stall_seed enables random empty/full stalls.
RtlFrameResult run_frame(int arch, const cv::Mat& left_gray, const cv::Mat& right_gray, int threshold,
                         std::optional<uint64_t> stall_seed = std::nullopt);

}  // namespace stereovp::pu
