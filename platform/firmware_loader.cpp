#include "firmware_loader.h"

#include <dlfcn.h>

#include <cstdint>
#include <filesystem>
#include <map>
#include <mutex>

#include "firmware_abi.h"
#include "golden/errors.h"
#include "scenarios/registry.h"

namespace stereovp::platform {

namespace {

FirmwareProgram builtin(const std::string& name) {
  for (std::size_t i = 0; i < sw::kNumScenarios; ++i)
    if (name == sw::kScenarios[i].name) return {name, sw::kScenarios[i].entry, false};
  std::string known;
  for (const auto& n : firmware_programs()) known += (known.empty() ? "" : ", ") + n;
  throw InputError("unknown firmware program '" + name + "' (built-in: " + known +
                   "; or the path of a firmware shared object, e.g. ./libmyfw.so)");
}

FirmwareProgram load(const std::string& path) {
  namespace fs = std::filesystem;
  const std::string what = "firmware '" + path + "'";
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw InputError(what + " is not a file");
  // The absolute path: dlopen would search the library path for a name without a '/'.
  const std::string abs = fs::absolute(path, ec).lexically_normal().string();
  // RTLD_NOW: a HAL or library symbol the firmware needs and stereovp lacks fails here, not in
  // the middle of a run. RTLD_LOCAL: the firmware's own driver copies stay its own.
  void* handle = dlopen(abs.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) throw InputError(what + " cannot be loaded as a shared object: " + dlerror());
  const auto* abi = static_cast<const uint32_t*>(dlsym(handle, STEREOVP_FIRMWARE_ABI_SYMBOL));
  if (!abi)
    throw InputError(what + " has no " STEREOVP_FIRMWARE_ABI_SYMBOL " (not built with <stereovp/firmware.h>?)");
  if (*abi != STEREOVP_FIRMWARE_ABI_VERSION)
    throw InputError(what + " was built for firmware ABI " + std::to_string(*abi) + "; this stereovp runs ABI " +
                     std::to_string(STEREOVP_FIRMWARE_ABI_VERSION) + " (rebuild it against this SDK)");
  void* entry = dlsym(handle, STEREOVP_FIRMWARE_ENTRY_SYMBOL);
  if (!entry) throw InputError(what + " has no entry point int " STEREOVP_FIRMWARE_ENTRY_SYMBOL "(void)");
  // Never dlclose'd: the firmware's code may sit on the runner's stack until the process ends.
  return {path, reinterpret_cast<int (*)(void)>(entry), true};
}

}  // namespace

std::vector<std::string> firmware_programs() {
  std::vector<std::string> v;
  for (std::size_t i = 0; i < sw::kNumScenarios; ++i) v.push_back(sw::kScenarios[i].name);
  return v;
}

bool is_firmware_path(const std::string& program) {
  const std::string so = ".so";
  return program.find('/') != std::string::npos ||
         (program.size() > so.size() && program.compare(program.size() - so.size(), so.size(), so) == 0);
}

FirmwareProgram find_firmware(const std::string& program) {
  if (!is_firmware_path(program)) return builtin(program);
  static std::mutex m;
  static std::map<std::string, FirmwareProgram> loaded;
  const std::lock_guard<std::mutex> lk(m);
  auto it = loaded.find(program);
  if (it == loaded.end()) it = loaded.emplace(program, load(program)).first;
  return it->second;
}

}  // namespace stereovp::platform
