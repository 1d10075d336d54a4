#pragma once
// Reads a JSON file a command wrote (stats.json, config.json, results).
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

namespace stereovp::testing {

inline nlohmann::json load_json(const std::filesystem::path& p) {
  std::ifstream f(p);
  return nlohmann::json::parse(f);
}

}  // namespace stereovp::testing
