#pragma once
// Configuration of the multi-port memory controller (thesis §3.1.3, §3.2.3.2, Fig 3.15): the one
// struct that firmware registers will map onto later. Ports 0..3 are write ports (FIFO -> SRAM:
// cameras, disparity), 4..7 read ports (SRAM -> FIFO: processing unit, VGA).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "fifo/clock.h"

namespace stereovp::mem {

constexpr int kWritePorts = 4, kReadPorts = 4, kPorts = 8;
inline bool is_read_port(int p) { return p >= kWritePorts; }

// What each port carries on the DE2-70 board (docs/platform.md): the board, its direct control and
// the firmware side all name ports by these.
namespace port {
inline constexpr int kCamLeft = 0, kCamRight = 1, kDisparity = 2, kSpareWrite = 3;  // W0..W3
inline constexpr int kPuLeft = 4, kPuRight = 5, kVga = 6, kSpareRead = 7;           // R0..R3
inline constexpr int kCam[2] = {kCamLeft, kCamRight};  // by camera: 0 left, 1 right
inline constexpr int kPu[2] = {kPuLeft, kPuRight};     // the PU's input of that camera
}  // namespace port
std::string port_name(int p);  // "W0".."W3", "R0".."R3"

enum class Policy { kSelfInitiating, kRequest, kFixedPriority };
enum class ReadStop { kLookahead, kFull };
// Which implementation of the same controller runs (docs/timing-model.md, "Engines"): `step`,
// the reference engine, asks the FIFOs' flags at every decision and word; `batch` gives the same
// bursts, accesses and counters with less work per idle visit and per word.
enum class Engine { kStep, kBatch };
Policy parse_policy(const std::string& s);      // InputError on unknown names
ReadStop parse_read_stop(const std::string& s);
Engine parse_engine(const std::string& s);
std::string to_string(Policy p);
std::string to_string(ReadStop r);
std::string to_string(Engine e);

// Address generator of one port: words_per_line consecutive words per line, lines line_stride
// words apart, lines_per_frame lines, then wrap to base and count a frame.
struct AddrGenConfig {
  std::uint32_t base = 0;             // word address
  std::uint32_t words_per_line = 160; // 640 gray bytes
  std::uint32_t line_stride = 160;
  std::uint32_t lines_per_frame = 480;
  bool enable = true;
};

struct CtrlConfig {
  Clock clk = Clock::mhz(50.0);
  Engine engine = Engine::kStep;
  Policy policy = Policy::kSelfInitiating;
  ReadStop read_stop = ReadStop::kLookahead;
  std::array<AddrGenConfig, kPorts> ports{};
  // Self-initiating: cyclic visit order (default W0..W3, R0..R3).
  std::vector<int> visit_order{0, 1, 2, 3, 4, 5, 6, 7};
  // Request policy: write port requests when its level >= write_threshold, read port when its
  // level <= read_threshold (0 = depth/2); bursts up to max_burst words (0 = depth).
  unsigned write_threshold = 0, read_threshold = 0, max_burst = 0;
  // Request and fixed-priority: priority order (default cameras W0 W1, VGA R2, then the PU R0 R1 W2).
  std::vector<int> priority{0, 1, 6, 4, 5, 2, 3, 7};
  // Fixed-priority (Sdram_Control_4Port style): burst length (0 = depth/2).
  unsigned fp_length = 0;

  // Throws InputError naming the field; fifo_depth is that of the bound FIFOs.
  void validate(unsigned fifo_depth) const;
};

class AddrGen {
 public:
  explicit AddrGen(const AddrGenConfig& c = {}) : c_(c) {}
  std::uint32_t next() {
    const std::uint32_t a = c_.base + line_ * c_.line_stride + word_;
    if (++word_ == c_.words_per_line) {
      word_ = 0;
      if (++line_ == c_.lines_per_frame) {
        line_ = 0;
        ++frame_;
      }
    }
    return a;
  }
  std::uint32_t frame() const { return frame_; }  // frames completed (= number of the frame in progress)
  bool at_frame_start() const { return line_ == 0 && word_ == 0; }
  void set_base(std::uint32_t base) { c_.base = base; }  // takes effect from the next address
  // New geometry, restarting at a frame start; the frame count carries on (an abandoned partial
  // frame keeps its number).
  void restart(const AddrGenConfig& c) {
    c_ = c;
    line_ = word_ = 0;
  }
  const AddrGenConfig& config() const { return c_; }
  std::uint32_t base() const { return c_.base; }
  std::uint32_t line() const { return line_; }
  std::uint32_t word() const { return word_; }

 private:
  AddrGenConfig c_;
  std::uint32_t line_ = 0, word_ = 0, frame_ = 0;
};

}  // namespace stereovp::mem
