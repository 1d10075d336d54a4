#pragma once
// Logging through SystemC's report handler, with a verbosity per module: every message's type is
// the name of the module that sends it ("camera_left", "memctrl", "pu", "vga", "board"), so
// `log.level` sets the default and `log.modules.<name>` overrides it for one module.
#include <string>

#include <systemc>

#include "board_config.h"
#include "bus/block_context.h"

namespace stereovp::platform {

// Applies log.level / log.modules: severities below a module's level are dropped, the rest are
// displayed (errors also throw, as SystemC does by default).
void configure_logging(const LogConfig& cfg);

void log_debug(const std::string& module, const std::string& msg);  // SC_INFO, SC_DEBUG verbosity
void log_info(const std::string& module, const std::string& msg);
void log_warning(const std::string& module, const std::string& msg);

// The models' injected log (bus::Logger: debug and warning sinks) routed to the functions above.
bus::Logger platform_logger();

}  // namespace stereovp::platform
