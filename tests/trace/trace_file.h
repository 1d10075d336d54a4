#pragma once
// Reads a timeline the way a viewer does: the JSON object, plain or gzip-compressed.
#include <zlib.h>

#include <filesystem>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

namespace stereovp::testing {

inline nlohmann::json load_trace(const std::filesystem::path& p) {
  gzFile f = gzopen(p.c_str(), "rb");  // reads plain files as they are
  if (!f) throw std::runtime_error("cannot open " + p.string());
  std::string text;
  char buf[1 << 16];
  for (int n; (n = gzread(f, buf, sizeof buf)) > 0;) text.append(buf, static_cast<std::size_t>(n));
  gzclose(f);
  return nlohmann::json::parse(text);
}

// ts/dur in µs as the file holds them (exact decimal fractions of picoseconds).
inline double us(const nlohmann::json& v) { return v.get<double>(); }

}  // namespace stereovp::testing
