#include <cstdlib>
#include <filesystem>
#include <system_error>

#include <unistd.h>

#include "fuzz_input.h"

namespace stereovp::fuzz {

namespace fs = std::filesystem;

std::string scratch_path(const std::string& name) {
  static const fs::path dir = [] {
    const fs::path d = fs::temp_directory_path() / ("stereovp_fuzz_" + std::to_string(::getpid()));
    fs::create_directories(d);
    std::atexit([] {
      std::error_code ec;
      fs::remove_all(fs::temp_directory_path() / ("stereovp_fuzz_" + std::to_string(::getpid())), ec);
    });
    return d;
  }();
  return (dir / name).string();
}

}  // namespace stereovp::fuzz
