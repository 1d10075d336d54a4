#include "logging.h"

#include <iostream>
#include <map>

namespace stereovp::platform {

namespace {

int rank(const std::string& level) {
  static const std::map<std::string, int> r{{"debug", 0}, {"info", 1}, {"warning", 2}, {"error", 3}};
  return r.at(level);
}

// Debug messages are SC_INFO reports of a "<module>/debug" type, so that they can be enabled per
// module independently of that module's info messages.
void apply(const std::string& type, int level) {
  using namespace sc_core;
  sc_report_handler::set_actions((type + "/debug").c_str(), SC_INFO, level <= 0 ? SC_DISPLAY : SC_DO_NOTHING);
  sc_report_handler::set_actions(type.c_str(), SC_INFO, level <= 1 ? SC_DISPLAY : SC_DO_NOTHING);
  sc_report_handler::set_actions(type.c_str(), SC_WARNING, level <= 2 ? SC_DISPLAY : SC_DO_NOTHING);
}

// SystemC's default handler adds "In file: <source>:<line>" to warnings; for the platform's own
// messages that is always this file (and a build-dependent path), so it is dropped. Reports of
// SystemC itself keep it.
void report_handler(const sc_core::sc_report& rep, const sc_core::sc_actions& actions) {
  using namespace sc_core;
  if ((actions & SC_DISPLAY) && std::string(rep.get_file_name()) == __FILE__) {
    std::string msg = sc_report_compose_message(rep);
    const std::size_t at = msg.find("\nIn file: ");
    if (at != std::string::npos) msg.erase(at, msg.find('\n', at + 1) - at);
    std::cout << std::endl << msg << std::endl;
    sc_report_handler::default_handler(rep, actions & ~SC_DISPLAY);
    return;
  }
  sc_report_handler::default_handler(rep, actions);
}

int default_level = 2;
std::map<std::string, int> module_level;

void ensure(const std::string& module) {
  if (!module_level.count(module)) {
    module_level[module] = default_level;
    apply(module, default_level);
  }
}

}  // namespace

void configure_logging(const LogConfig& cfg) {
  sc_core::sc_report_handler::set_handler(report_handler);
  default_level = rank(cfg.level);
  module_level.clear();
  for (const auto& [module, level] : cfg.modules) {
    module_level[module] = rank(level);
    apply(module, module_level[module]);
  }
}

void log_debug(const std::string& module, const std::string& msg) {
  ensure(module);
  SC_REPORT_INFO((module + "/debug").c_str(), msg.c_str());
}
void log_info(const std::string& module, const std::string& msg) {
  ensure(module);
  SC_REPORT_INFO(module.c_str(), msg.c_str());
}
void log_warning(const std::string& module, const std::string& msg) {
  ensure(module);
  SC_REPORT_WARNING(module.c_str(), msg.c_str());
}

bus::Logger platform_logger() {
  return bus::Logger{[](const std::string& m, const std::string& s) { log_debug(m, s); },
                     [](const std::string& m, const std::string& s) { log_warning(m, s); }};
}

}  // namespace stereovp::platform
