#include "config.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "golden/errors.h"

namespace stereovp::platform {

using nlohmann::json;

const json& default_config() {
  static const json d = json::parse(R"JSON({
  "frames": 3,
  "clocks": {"camera_mhz": 96.0, "sram_mhz": 50.0, "pu_mhz": 10.0, "vga_mhz": 25.175},
  "input": {"left": "", "right": "", "scene_seed": 1, "scene_width": 640, "scene_height": 480},
  "camera": {
    "xclkin_mhz": 25.0, "binning": 2, "read_noise_sigma": 0.0, "noise_seed": 1,
    "left":  {"vertical_offset": 0, "phase_us": 0.0},
    "right": {"vertical_offset": 0, "phase_us": 1234.5}
  },
  "memory": {
    "layout": "double", "fifo_depth": 32, "policy": "self-initiating", "read_stop": "lookahead",
    "request_write_threshold": 16, "request_read_threshold": 16, "burst_length": 16
  },
  "pu": {"arch": 5, "core": "model", "threshold": 10},
  "vga": {"display": "disparity", "false_colour": false, "screenshots": true},
  "board": {"switches": 0},
  "firmware": {"program": "", "time_limit_ms": 2000.0, "quantum_us": 1.0, "watchdog_s": 10.0},
  "log": {"level": "warning", "modules": {}}
})JSON");
  return d;
}

namespace {

std::string type_name(const json& v) {
  if (v.is_boolean()) return "a boolean";
  if (v.is_number_integer() || v.is_number_unsigned()) return "an integer";
  if (v.is_number()) return "a number";
  if (v.is_string()) return "a string";
  if (v.is_object()) return "an object";
  return "a value";
}

// Same kind as the default: integers accept integers; numbers accept any number.
bool same_kind(const json& def, const json& v) {
  if (def.is_boolean()) return v.is_boolean();
  if (def.is_number_integer() || def.is_number_unsigned()) return v.is_number_integer() || v.is_number_unsigned();
  if (def.is_number_float()) return v.is_number();
  if (def.is_string()) return v.is_string();
  if (def.is_object()) return v.is_object();
  return false;
}

void merge(json& into, const json& from, const json& schema, const std::string& prefix, const std::string& origin) {
  for (auto it = from.begin(); it != from.end(); ++it) {
    const std::string key = prefix.empty() ? it.key() : prefix + "." + it.key();
    // log.modules is the one open map: module name -> level.
    if (prefix == "log.modules") {
      if (!it.value().is_string()) throw InputError(origin + ": configuration key '" + key + "' must be a string");
      into[it.key()] = it.value();
      continue;
    }
    if (!schema.contains(it.key())) throw InputError(origin + ": unknown configuration key '" + key + "'");
    const json& def = schema[it.key()];
    if (!same_kind(def, it.value()))
      throw InputError(origin + ": configuration key '" + key + "' must be " + type_name(def) + ", got " +
                       it.value().dump());
    if (def.is_object())
      merge(into[it.key()], it.value(), def, key, origin);
    else
      into[it.key()] = it.value();
  }
}

const json& at_path(const json& cfg, const std::string& dotted) {
  const json* p = &cfg;
  std::stringstream ss(dotted);
  std::string part;
  while (std::getline(ss, part, '.')) p = &p->at(part);
  return *p;
}

void check_range(const json& cfg, const std::string& key, double lo, double hi) {
  const double v = at_path(cfg, key).get<double>();
  if (!(v >= lo && v <= hi) || !std::isfinite(v)) {
    std::ostringstream o;
    o << "configuration key '" << key << "' = " << at_path(cfg, key).dump() << " is outside " << lo << " .. " << hi;
    throw InputError(o.str());
  }
}

void check_enum(const json& cfg, const std::string& key, const std::vector<std::string>& allowed) {
  const std::string v = at_path(cfg, key).get<std::string>();
  for (const auto& a : allowed)
    if (v == a) return;
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
  throw InputError("configuration key '" + key + "' = '" + v + "' is not one of " + list);
}

}  // namespace

void validate_config(const json& c) {
  check_range(c, "frames", 1, 100000);
  check_range(c, "clocks.camera_mhz", 1, 200);
  check_range(c, "clocks.sram_mhz", 1, 250);
  check_range(c, "clocks.pu_mhz", 0.1, 200);
  check_range(c, "clocks.vga_mhz", 1, 100);
  check_range(c, "input.scene_width", 16, 1024);
  check_range(c, "input.scene_height", 16, 1024);
  check_range(c, "camera.xclkin_mhz", 6, 96);
  check_range(c, "camera.binning", 1, 4);
  check_range(c, "camera.read_noise_sigma", 0, 1000);
  check_range(c, "camera.left.vertical_offset", -200, 200);
  check_range(c, "camera.right.vertical_offset", -200, 200);
  check_range(c, "camera.left.phase_us", 0, 1e6);
  check_range(c, "camera.right.phase_us", 0, 1e6);
  check_enum(c, "memory.layout", {"single", "double"});
  check_range(c, "memory.fifo_depth", 4, 4096);
  {
    const unsigned d = c["memory"]["fifo_depth"].get<unsigned>();
    if (d & (d - 1)) throw InputError("configuration key 'memory.fifo_depth' = " + std::to_string(d) + " is not a power of two");
  }
  check_enum(c, "memory.policy", {"self-initiating", "request", "fixed-priority"});
  check_enum(c, "memory.read_stop", {"lookahead", "full"});
  check_range(c, "memory.request_write_threshold", 1, 4096);
  check_range(c, "memory.request_read_threshold", 0, 4096);
  check_range(c, "memory.burst_length", 1, 4096);
  check_range(c, "pu.arch", 1, 5);
  check_enum(c, "pu.core", {"rtl", "model"});
  check_range(c, "pu.threshold", 0, 255);
  check_enum(c, "vga.display", {"disparity", "left", "right"});
  check_range(c, "board.switches", 0, 0x3FFFF);
  if (c["board"]["switches"].get<int64_t>() & 0xFF)
    throw InputError("configuration key 'board.switches' sets SW[7:0]; those mirror pu.threshold (use --threshold)");
  check_range(c, "firmware.time_limit_ms", 0.001, 1e6);
  check_range(c, "firmware.quantum_us", 0.001, 1000);
  check_range(c, "firmware.watchdog_s", 0, 86400);
  check_enum(c, "log.level", {"debug", "info", "warning", "error"});
  for (auto it = c["log"]["modules"].begin(); it != c["log"]["modules"].end(); ++it)
    check_enum(c, "log.modules." + it.key(), {"debug", "info", "warning", "error"});
}

void set_config_value(json& cfg, const std::string& dotted_key, const json& value, const std::string& origin) {
  // Build {"a": {"b": value}} and merge it, so overrides get exactly the file's checks.
  json patch = value;
  std::vector<std::string> parts;
  std::stringstream ss(dotted_key);
  std::string part;
  while (std::getline(ss, part, '.')) {
    if (part.empty()) throw InputError(origin + ": malformed configuration key '" + dotted_key + "'");
    parts.push_back(part);
  }
  if (parts.empty()) throw InputError(origin + ": empty configuration key");
  for (auto it = parts.rbegin(); it != parts.rend(); ++it) patch = json{{*it, patch}};
  merge(cfg, patch, default_config(), "", origin);
}

json resolve_config(const std::string& file, const std::vector<std::string>& overrides) {
  json cfg = default_config();
  if (!file.empty()) {
    std::ifstream f(file);
    if (!f) throw InputError("configuration file '" + file + "' cannot be read");
    json user;
    try {
      user = json::parse(f);
    } catch (const json::parse_error& e) {
      throw InputError("configuration file '" + file + "' is not valid JSON: " + e.what());
    }
    if (!user.is_object()) throw InputError("configuration file '" + file + "' must hold a JSON object");
    merge(cfg, user, default_config(), "", "configuration file '" + file + "'");
  }
  for (const auto& o : overrides) {
    const auto eq = o.find('=');
    if (eq == std::string::npos || eq == 0) throw InputError("--set '" + o + "' is not key=value");
    const std::string key = o.substr(0, eq), text = o.substr(eq + 1);
    json value = json::parse(text, nullptr, /*allow_exceptions=*/false);
    if (value.is_discarded()) value = text;  // bare words are strings: --set memory.policy=request
    set_config_value(cfg, key, value, "--set " + key);
  }
  validate_config(cfg);
  return cfg;
}

}  // namespace stereovp::platform
