#pragma once
// Where the read-only Middlebury data lives (../shared/data beside the checkout).
#include <filesystem>
#include <string>
#include <vector>

namespace stereovp::testing {

inline std::filesystem::path shared_data_dir() { return std::filesystem::path(STEREOVP_SHARED_DATA); }

inline std::filesystem::path middlebury_dir(const std::string& set) { return shared_data_dir() / "middlebury" / set; }

inline const std::vector<std::string>& middlebury_sets() {
  static const std::vector<std::string> sets{"tsukuba", "venus", "cones", "map", "barn1", "bull", "motorcycle"};
  return sets;
}

inline std::filesystem::path stereovp_binary() { return std::filesystem::path(STEREOVP_BIN_DIR) / "stereovp"; }

}  // namespace stereovp::testing
