// The exit-status slot of the CLI's subcommands (platform/commands.h), which platform/main.cpp
// defines in the stereovp executable: the sweep target links command sources without main.cpp.
#include "commands.h"

namespace stereovp::cli {
int& command_status() {
  static int status = 0;
  return status;
}
}  // namespace stereovp::cli
