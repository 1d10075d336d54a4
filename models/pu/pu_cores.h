#pragma once
// The choice between the two PuCore implementations (target stereovp_pu_cores, which links both;
// a user of only the model core links stereovp_pu_model and needs no Verilator).
#include <memory>
#include <string>

#include "pu/pu_core.h"

namespace stereovp::pu {

// core: "rtl" (Verilated, pu_rtl_core.h) or "model" (pu_model_core.h). Throws
// std::invalid_argument for another name or an arch outside 1..5.
std::unique_ptr<PuCore> make_pu_core(int arch, const std::string& core);

}  // namespace stereovp::pu
