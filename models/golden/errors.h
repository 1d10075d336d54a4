#pragma once
// One exception type for bad user input (files, parameters, configuration). The CLI maps it to
// exit status 2 with a single error line; library code never prints or exits by itself.
#include <stdexcept>
#include <string>

namespace stereovp {

class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace stereovp
