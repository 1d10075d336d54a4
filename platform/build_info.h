#pragma once
// What `stereovp --version` prints: the version, the git revision this binary was built from,
// and the versions of SystemC, Verilator and OpenCV it was built with (from their headers).
#include <string>

namespace stereovp::platform {

std::string version_text();

}  // namespace stereovp::platform
