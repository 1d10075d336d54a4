#pragma once
// What a run is asked to trace (--trace, --vcd and their options; docs/observability.md).
#include <string>

#include <nlohmann/json.hpp>

#include "trace/recorder.h"

namespace stereovp::platform {

struct TraceRequest {
  std::string timeline, vcd;  // paths (--trace, --vcd); empty: not written
  trace::Options options;
  nlohmann::json other_data = nlohmann::json::object();  // version, configuration (the CLI's)
  bool enabled() const { return !timeline.empty() || !vcd.empty(); }
};

}  // namespace stereovp::platform
