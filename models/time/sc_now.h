#pragma once
// The time vocabulary (time/time.h) on SystemC's clock, for the SystemC modules: the current time
// and waits in picoseconds. Every model reads sc_time_stamp() in SystemC's default resolution of
// 1 ps (no one changes it; VgaModule checks).
#include <systemc>

#include "time/time.h"

namespace stereovp::timing {

// SystemC's current time in ps.
inline ps_t now_ps() { return static_cast<ps_t>(sc_core::sc_time_stamp().value()); }
// A SystemC duration of v ps (what wait() and notify() take).
inline sc_core::sc_time sc_ps(ps_t v) { return sc_core::sc_time(static_cast<double>(v), sc_core::SC_PS); }

}  // namespace stereovp::timing
