#pragma once
// The contention study (issue 4 §4): the thesis' traffic — two D5M cameras, the processing unit
// (two reads and one write), VGA — through the real FIFO, controller and SRAM cores, and the
// per-port figures. Plain C++ (no SystemC kernel), so --find-min-clock can run many times in one
// process. Conservation is checked for every port in every run.
#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "memctrl/config.h"

namespace stereovp::mem {

struct ContentionConfig {
  Policy policy = Policy::kSelfInitiating;
  ReadStop read_stop = ReadStop::kLookahead;
  Engine engine = Engine::kStep;       // the controller implementation (same results)
  double sram_mhz = 50.0, cam_mhz = 96.0, pu_mhz = 10.0, vga_mhz = 25.175;
  unsigned fifo_depth = 32;
  unsigned frames = 2;                 // camera frames simulated (PU and VGA run throughout)
  double cam_r_phase = 0.0;            // right camera frame start, in frames after the left one (0: worst case)
  double consumer_start_us = 50.0;     // PU and VGA start reading after this (FIFOs pre-filled)
  std::uint32_t vblank_rows = 26;      // D5M Vertical_Blank 0x19 + 1
  double drain_us = 100.0;             // controller keeps running after the producers stop
  unsigned max_burst = 0;              // request policy: burst limit (0 = FIFO depth)
  unsigned fp_length = 0;              // fixed-priority LENGTH (0 = depth/2)
  unsigned write_threshold = 0;        // request policy: write-port request level (0 = depth/2)
  unsigned read_threshold = 0;         // request policy: read-port request level (0 = depth/2)
  void validate() const;               // InputError with the option named
};

struct PortResult {
  std::string port, role;
  // Conservation: produced = delivered + lost + residual (words left in the FIFO at the end).
  std::uint64_t produced = 0, delivered = 0, lost = 0, residual = 0;
  std::uint64_t overflows = 0, underflows = 0;  // FIFO loss counters (read ports: overflow = late words)
  double first_loss_us = 0, last_loss_us = 0;
  std::uint64_t bursts = 0, words = 0, max_burst = 0;
  double mean_burst = 0, mbytes_per_s = 0, max_wait_us = 0;
  unsigned high_water = 0;
  bool conserved = false;
};

struct ContentionResult {
  ContentionConfig cfg;
  std::vector<PortResult> ports;
  double sim_time_s = 0, wall_s = 0, busy_fraction = 0;
  std::uint64_t controller_steps = 0, sram_cycles_check = 0, busy_cycles = 0;
  std::uint64_t total_lost() const;  // overflows + underflows over all ports
  bool conserved() const;
  bool clean() const { return total_lost() == 0 && conserved(); }
  nlohmann::json to_json() const;
};

// observe: called with the controller and its port FIFOs before the run (the trace's probes).
class Controller;
class AsyncFifo;
using ContentionObserver = std::function<void(Controller&, const std::array<AsyncFifo*, kPorts>&)>;
ContentionResult run_contention(const ContentionConfig& cfg, const ContentionObserver& observe = {});

struct MinClockResult {
  double min_mhz = 0;   // lowest clean SRAM clock found (0.1 MHz resolution)
  bool found = false;
  std::vector<std::pair<double, std::uint64_t>> trace;  // (MHz, words lost) per run
};
// Bisection between lo and hi (hi must be clean; it is doubled up to 400 MHz if not).
MinClockResult find_min_clock(ContentionConfig cfg, double lo = 1.0, double hi = 50.0, double resolution = 0.1);

}  // namespace stereovp::mem
