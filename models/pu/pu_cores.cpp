#include "pu/pu_cores.h"

#include <stdexcept>

#include "pu/pu_model_core.h"
#include "pu/pu_rtl_core.h"

namespace stereovp::pu {

std::unique_ptr<PuCore> make_pu_core(int arch, const std::string& core) {
  if (core == "rtl") return make_rtl_pu_core(arch);
  if (core == "model") return std::make_unique<PuModelCore>(arch);
  throw std::invalid_argument("PU core must be 'rtl' or 'model', got '" + core + "'");
}

}  // namespace stereovp::pu
