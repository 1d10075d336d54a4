#pragma once
// The processing unit's pins, as one interface for both cores (no Verilator, no SystemC):
//  - PuCore: pin-level access to one PU instance of architecture 1..5 (inputs, outputs, one
//    clock). Implemented by the Verilated RTL (pu_rtl_core.h, target stereovp_pu_rtl) and by the
//    model core (pu_model_core.h, stereovp_pu_model); make_pu_core() (pu_cores.h) chooses.
//  - The word format of its FIFOs and its frame timing, shared by drivers and tests.
//
// Word format (docs/rtl.md): 4 pixels per word, pixel x of a line in byte x mod 4
// (little-endian), every line starts on a word boundary, padding bytes are zero.
#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "golden/arch.h"
#include "time/time.h"

namespace stereovp::pu {

// Inputs of rtl/pu/pu_arch.v (clk and the pins below).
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

// A waveform of the Verilated core's internal signals (--vcd-rtl; docs/rtl.md, "RTL waveform").
struct WaveformRequest {
  std::string path;           // written through Verilator's own VerilatedVcdC
  timing::Clock clk;          // rising edge k at clk.edge(k), falling half a period later
  uint64_t next_edge = 0;     // index of the edge the next clock() makes
  timing::ps_t from = 0;      // only the edges in [from, to] are dumped
  timing::ps_t to = timing::kNever;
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

// A run of edges inside a frame at which both inputs are not empty and the output is not full,
// without rst or start (PuFifoDriver's run-ahead: flags settled by the accesses made so far).
// Registers and outputs afterwards are those of step() on every edge with those inputs.
struct SettledRun {
  // In: the words at the input FIFOs' heads (at least max_reads of each) and where to stop:
  // after max_edges edges, after the edge of the max_reads-th read or the max_writes-th write
  // (the flags are known to be settled up to there), or after the edge ending the frame.
  const uint32_t* l_words = nullptr;
  const uint32_t* r_words = nullptr;
  uint64_t max_edges = 0, max_reads = 0, max_writes = 0;
  // Out, edges counted from the run's first: edges run, the edges reading a word from both
  // inputs (rinc), those writing one (winc) and the words written.
  uint64_t edges = 0;
  std::vector<uint64_t> read_edges, write_edges;
  std::vector<uint32_t> write_words;
  bool frame_ended = false;  // the last edge wrote the frame's last word (done, frame_count + 1)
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
  // A settled run (above), one call instead of a step() per edge. Throws std::logic_error
  // outside a frame (not busy) or with max_reads or max_writes 0.
  virtual void run_settled(SettledRun& run) = 0;
  // Starts dumping the internal signals; from then on every edge must be clocked (see
  // idle_edges_are_noops). Throws std::runtime_error for a core without RTL (the model core) or
  // a file that cannot be opened.
  virtual void open_waveform(const WaveformRequest& w) = 0;
  // True if an edge with rst and start low while the core is not busy changes nothing that can
  // be observed (registers, outputs, a waveform): a driver may then leave such edges out.
  virtual bool idle_edges_are_noops() const = 0;
};

// The architecture's row of golden's table (window, range, ...); throws std::invalid_argument
// ("PU arch must be 1..5, got N") outside 1..5.
const golden::ArchSpec& pu_arch_spec(int arch);

// Pipeline latency of the PU in steps (docs/rtl.md): r*W + r + 4; r*W + r + 3 for the
// non-pipelined datapath (PIPELINE = 0 of rtl/pu/stereo_pu.v, a test build only).
int pu_latency(int arch, int width, bool pipelined = true);
// Cycles from the cycle sampling start to the cycle setting done, without stalls: W*H + latency + 2.
uint64_t pu_frame_cycles(int arch, int width, int height, bool pipelined = true);
// Largest supported width (MAX_WIDTH of rtl/pu/pu_arch.v as Verilated).
constexpr int kPuMaxWidth = 1024;

// Packs a CV_8UC1 image into the PU's input words, line by line.
std::vector<uint32_t> pack_words(const cv::Mat& gray);
// Unpacks H lines of ceil(W/4) words; throws std::runtime_error if the count is wrong or a padding
// byte is not zero.
cv::Mat unpack_words(const std::vector<uint32_t>& words, int width, int height);

}  // namespace stereovp::pu
