#include "build_info.h"

#include <opencv2/core/version.hpp>
#include <systemc>
#include <verilated_config.h>

#include "firmware_abi.h"
#include "stereovp_revision.h"

namespace stereovp::platform {

std::string version_text() {
  return std::string("stereovp " STEREOVP_VERSION " (git " STEREOVP_GIT_REVISION ")\n") +
         "built with SystemC " SC_VERSION ", Verilator " VERILATOR_VERSION ", OpenCV " CV_VERSION "\n" +
         "firmware ABI " + std::to_string(STEREOVP_FIRMWARE_ABI_VERSION);
}

}  // namespace stereovp::platform
