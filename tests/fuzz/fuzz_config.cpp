// The configuration parser (platform/config.h): a JSON file and --set overrides, as `run --config
// FILE --set key=value ...` hands them over. Input: the file's text, then a line "----", then one
// --set argument per line (no "----": no overrides; an empty file part: no file).
// Properties: bad input is an InputError and nothing else (any other exception would reach the
// user as an internal error, exit 3); a configuration that resolves is written back as a run's
// config.json and read again as `--config DIR/config.json` gives the very same document.
#include <fstream>
#include <string>
#include <vector>

#include "config.h"
#include "fuzz_input.h"
#include "golden/errors.h"

namespace {

using nlohmann::json;
using stereovp::fuzz::broken;

void write_file(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::size_t split = text.find("\n----\n");
  const std::string file_text = text.substr(0, split);
  std::vector<std::string> sets;
  if (split != std::string::npos) {
    std::size_t at = split + 6;
    while (at <= text.size()) {
      const std::size_t end = std::min(text.find('\n', at), text.size());
      sets.push_back(text.substr(at, end - at));
      at = end + 1;
    }
  }
  static const std::string file = stereovp::fuzz::scratch_path("config.json");
  if (!file_text.empty()) write_file(file, file_text);
  json resolved;
  try {
    resolved = stereovp::platform::resolve_config(file_text.empty() ? "" : file, sets);
  } catch (const stereovp::InputError&) {
    return 0;  // bad input, said so
  } catch (const std::exception& e) {
    broken(std::string("resolve_config threw something other than InputError: ") + e.what());
  }
  static const std::string again = stereovp::fuzz::scratch_path("resolved.json");
  write_file(again, resolved.dump(2));
  try {
    if (stereovp::platform::resolve_config(again, {}) != resolved) broken("config.json does not resolve to itself");
  } catch (const std::exception& e) {
    broken(std::string("a resolved configuration is refused when read back: ") + e.what());
  }
  return 0;
}
