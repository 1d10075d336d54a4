#include "arch.h"

#include "errors.h"

namespace stereovp::golden {

const ArchSpec& arch_spec(int id) {
  for (const auto& a : kArchitectures)
    if (a.id == id) return a;
  throw InputError("unsupported architecture " + std::to_string(id) + " (expected 1..5)");
}

MatchParams params_for_arch(int id, int threshold) {
  const ArchSpec& a = arch_spec(id);
  return MatchParams{a.window, a.range, threshold};
}

void validate(const MatchParams& p) {
  if (p.window < 1 || p.window % 2 == 0)
    throw InputError("unsupported window " + std::to_string(p.window) + " (expected an odd size >= 1)");
  if (p.range < 1 || p.range > 128)
    throw InputError("unsupported disparity range " + std::to_string(p.range) + " (expected 1..128)");
  if (p.threshold < 0 || p.threshold > 255)
    throw InputError("unsupported threshold " + std::to_string(p.threshold) + " (expected 0..255)");
}

std::string describe(const ArchSpec& a) {
  return "arch" + std::to_string(a.id) + " (" + std::to_string(a.window) + "x" + std::to_string(a.window) +
         ", D=" + std::to_string(a.range) + ", " +
         (a.primary_line_buffer == LineBuffer::Registers ? "register" : "memory") + " line buffer" +
         (a.data_reuse ? ", data reuse)" : ")");
}

}  // namespace stereovp::golden
