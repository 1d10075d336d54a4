#pragma once
// What a register block's model needs from the board around it, as narrow injected interfaces
// (the models never reach into platform/):
//   CatchUp  "bring the hardware up to time t": a register whose value or side effect depends on
//            the hardware's state at the access's instant calls it first (the board runs the
//            memory controller and the lazily clocked processing unit up to t);
//   IrqOut   one interrupt line: raise it at an exact time (the interrupt controller latches it);
//   Logger   the block's messages, by module tag ("pu", "memctrl", "camera_left", ...), routed by
//            the board to its log; unset sinks drop them.
#include <cstdint>
#include <functional>
#include <string>

namespace stereovp::bus {

class CatchUp {
 public:
  virtual ~CatchUp() = default;
  virtual void catch_up(std::uint64_t t_ps) = 0;
};

using IrqOut = std::function<void(std::uint64_t when_ps)>;

struct Logger {
  using Sink = std::function<void(const std::string& module, const std::string& msg)>;
  Sink debug_sink, warning_sink;
  void debug(const std::string& module, const std::string& msg) const {
    if (debug_sink) debug_sink(module, msg);
  }
  void warning(const std::string& module, const std::string& msg) const {
    if (warning_sink) warning_sink(module, msg);
  }
};

}  // namespace stereovp::bus
