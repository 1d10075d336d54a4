#pragma once
// Platform configuration: built-in defaults, a JSON file, then --set key=value overrides, in that
// order. Every key must exist in the defaults (an unknown key is an error naming it), values keep
// the defaults' types, and ranges are checked (board_config.h) with the key named. The resolved
// document is what a run writes to DIR/config.json.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace stereovp::platform {

// The complete default configuration (the schema: every key and its type).
const nlohmann::json& default_config();

// A command's typed option ("--arch 3" is {"pu.arch", 3, "--arch"}), applied after --set.
struct TypedOverride {
  std::string key;
  nlohmann::json value;
  std::string origin;  // named in error messages
};

// Merges `file` (may be empty: none), the overrides ("a.b.c=value"; value parsed as JSON when it
// is valid JSON, else taken as a string) and then the typed options into the defaults and checks
// the result (board_config()). Throws InputError naming the file, key or value at fault.
nlohmann::json resolve_config(const std::string& file, const std::vector<std::string>& overrides,
                              const std::vector<TypedOverride>& typed = {});

// The checks of resolve_config on a document changed since (board_config() without the result).
void validate_config(const nlohmann::json& cfg);

// Dotted-path access for the CLI's typed options ("pu.arch" etc.): sets, with the type check.
void set_config_value(nlohmann::json& cfg, const std::string& dotted_key, const nlohmann::json& value,
                      const std::string& origin);

// JSON text is UTF-8: a --set argument that is not would fail later, in an error message or in
// config.json (nlohmann::json's dump throws). InputError "<what> is not valid UTF-8".
void check_utf8(const std::string& text, const std::string& what);

}  // namespace stereovp::platform
