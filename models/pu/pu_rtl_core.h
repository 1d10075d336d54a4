#pragma once
// The Verilated core: PuCore on one Verilated rtl/pu/pu_arch.v instance (class Vpu_arch<N>,
// target stereovp_pu_rtl). This header needs no Verilator headers; the implementation does.
//
// pu_rtl_core.cpp defines no sc_time_stamp() (Verilator 5 keeps time in the VerilatedContext),
// so it links unchanged next to SystemC.
#include <memory>

#include "pu/pu_core.h"

namespace stereovp::pu {

// Throws std::invalid_argument for an arch outside 1..5.
std::unique_ptr<PuCore> make_rtl_pu_core(int arch);

}  // namespace stereovp::pu
