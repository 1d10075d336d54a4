#include "memctrl/config.h"

#include <algorithm>

#include "golden/errors.h"
#include "sram/sram_array.h"

namespace stereovp::mem {

std::string port_name(int p) { return (is_read_port(p) ? "R" : "W") + std::to_string(p % 4); }

Policy parse_policy(const std::string& s) {
  if (s == "self-initiating") return Policy::kSelfInitiating;
  if (s == "request") return Policy::kRequest;
  if (s == "fixed-priority") return Policy::kFixedPriority;
  throw InputError("unknown policy '" + s + "' (self-initiating, request, fixed-priority)");
}
ReadStop parse_read_stop(const std::string& s) {
  if (s == "lookahead") return ReadStop::kLookahead;
  if (s == "full") return ReadStop::kFull;
  throw InputError("unknown read-stop rule '" + s + "' (lookahead, full)");
}
Engine parse_engine(const std::string& s) {
  if (s == "batch") return Engine::kBatch;
  if (s == "step") return Engine::kStep;
  throw InputError("unknown controller engine '" + s + "' (batch, step)");
}
std::string to_string(Engine e) { return e == Engine::kBatch ? "batch" : "step"; }
std::string to_string(Policy p) {
  switch (p) {
    case Policy::kSelfInitiating: return "self-initiating";
    case Policy::kRequest: return "request";
    case Policy::kFixedPriority: return "fixed-priority";
  }
  return "?";
}
std::string to_string(ReadStop r) { return r == ReadStop::kLookahead ? "lookahead" : "full"; }

namespace {
void check_order(const std::vector<int>& v, const char* what, bool all) {
  std::vector<int> seen(kPorts, 0);
  for (int p : v) {
    if (p < 0 || p >= kPorts) throw InputError(std::string(what) + ": port index " + std::to_string(p) + " out of 0..7");
    if (seen[p]++) throw InputError(std::string(what) + ": port " + port_name(p) + " listed twice");
  }
  if (all && v.size() != kPorts) throw InputError(std::string(what) + ": must list all 8 ports");
  if (v.empty()) throw InputError(std::string(what) + ": empty");
}
}  // namespace

void CtrlConfig::validate(unsigned depth) const {
  if (clk.hz < 1000000 || clk.hz > 1000000000)
    throw InputError("memctrl: clock " + std::to_string(clk.mhz_value()) + " MHz out of range [1, 1000]");
  check_order(visit_order, "memctrl.visit_order", false);
  check_order(priority, "memctrl.priority", false);
  for (int p = 0; p < kPorts; ++p) {
    const AddrGenConfig& a = ports[p];
    const std::string n = "memctrl.port." + port_name(p);
    if (a.words_per_line == 0) throw InputError(n + ".words_per_line must be > 0");
    if (a.lines_per_frame == 0) throw InputError(n + ".lines_per_frame must be > 0");
    if (a.lines_per_frame > 1 && a.line_stride < a.words_per_line)
      throw InputError(n + ".line_stride smaller than words_per_line (lines would overlap)");
    const std::uint64_t last = std::uint64_t(a.base) + std::uint64_t(a.lines_per_frame - 1) * a.line_stride +
                               a.words_per_line - 1;
    if (last >= SramArray::kWords)
      throw InputError(n + ": frame buffer ends at word " + std::to_string(last) + ", beyond the 512K-word SRAM");
  }
  if (write_threshold > depth) throw InputError("memctrl.write_threshold exceeds the FIFO depth");
  if (read_threshold >= depth && read_threshold != 0) throw InputError("memctrl.read_threshold must be below the FIFO depth");
  if (max_burst > 1u << 20) throw InputError("memctrl.max_burst too large");
  if (fp_length > depth) throw InputError("memctrl.fp_length exceeds the FIFO depth");
}

}  // namespace stereovp::mem
