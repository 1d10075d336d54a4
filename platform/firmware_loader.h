#pragma once
// Where a firmware program comes from: a built-in scenario of sw/scenarios/ by name, or a shared
// object built out of tree against the installed SDK (sw/sdk/firmware.h), by path. A path is
// anything with a '/' or ending in ".so"; it is loaded with dlopen, its ABI version checked and
// its entry point stereovp_firmware_main looked up. Loaded objects stay loaded for the process.
#include <string>
#include <vector>

namespace stereovp::platform {

struct FirmwareProgram {
  std::string name;     // the built-in's name or the shared object's path as given
  int (*entry)(void) = nullptr;
  bool shared_object = false;
};

// Names of the firmware programs linked into stereovp (sw/scenarios/<name>/).
std::vector<std::string> firmware_programs();

// True when `program` names a shared object rather than a built-in scenario.
bool is_firmware_path(const std::string& program);

// Resolves `program` (loading a shared object once per process). Throws InputError naming the
// program: unknown built-in (the known ones listed), a file that is missing or not a loadable
// shared object, no entry point, no or another ABI version.
FirmwareProgram find_firmware(const std::string& program);

}  // namespace stereovp::platform
