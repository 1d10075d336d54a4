// The exit-status slot of the CLI's subcommands (platform/commands.h), which platform/main.cpp
// defines in the stereovp executable: the sweep target links command sources without main.cpp.
#include <string>

#include "build_info.h"
#include "commands.h"

namespace stereovp::cli {
int& command_status() {
  static int status = 0;
  return status;
}
}  // namespace stereovp::cli

// The trace options (linked through cmd_contention.cpp) pull in the board and so libsystemc, which
// wants an sc_main; the sweep target never starts SystemC.
extern "C" int sc_main(int, char**) { return 0; }

// The trace request's header names the version (build_info.cpp, which needs the stereovp target's
// generated revision); the sweep target writes no trace, so it names itself.
namespace stereovp::platform {
std::string version_text() { return "stereovp sweep-spec fuzz target\n"; }
}  // namespace stereovp::platform
