#pragma once
// One exception type for bad user input (files, parameters, configuration). The CLI maps it to
// exit status 2 with a single error line; library code never prints or exits by itself.
#include <exception>
#include <stdexcept>
#include <string>

namespace stereovp {

class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& what) : std::runtime_error(what) {}
};

// An InputError thrown inside a SystemC process (e.g. a screenshot that cannot be written, found
// during the run) reaches sc_start's caller as an sc_report, its type lost. The process bodies
// keep the first one here before SystemC wraps it, and the command's top level reports the kept
// one as bad input. One simulation per process, so one slot.
inline std::exception_ptr& kept_input_error() {
  static std::exception_ptr e;
  return e;
}
// Runs a process body; an InputError escaping it is kept (the first one) and rethrown.
template <class F>
void run_keeping_input_errors(F&& body) {
  try {
    body();
  } catch (const InputError&) {
    if (!kept_input_error()) kept_input_error() = std::current_exception();
    throw;
  }
}

}  // namespace stereovp
