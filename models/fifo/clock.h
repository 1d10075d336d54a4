#pragma once
// The memory models' names for the time vocabulary of models/time (mem::ps_t, mem::Clock, ...):
// the fifo, sram, memctrl and board code keep using them unqualified in namespace mem.
#include "time/time.h"

namespace stereovp::mem {

using timing::Clock;
using timing::EdgeCalc;
using timing::kNever;
using timing::kPsPerSecond;
using timing::ps_t;

}  // namespace stereovp::mem
