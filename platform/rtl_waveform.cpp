#include "rtl_waveform.h"

#include <cmath>
#include <filesystem>
#include <regex>
#include <system_error>
#include <tuple>

#include "golden/errors.h"
#include "golden/image_io.h"

namespace stereovp::cli {

void add_waveform_options(CLI::App& cmd, WaveformOptions& o) {
  cmd.add_option("--vcd-rtl", o.vcd_rtl,
                 "With --core rtl: the Verilated processing unit's internal signals as a VCD (GTKWave)")
      ->type_name("FILE.vcd");
  cmd.add_option("--trace-window", o.window,
                 "Simulated-time window of the waveforms, T0:T1 with units (1ms:2ms, 150us:400us)")
      ->type_name("T0:T1")
      ->default_str("the whole run");
}

timing::ps_t parse_sim_time(const std::string& text, const std::string& what) {
  static const std::regex kTime(R"(([0-9]+(?:\.[0-9]*)?|\.[0-9]+)(s|ms|us|ns|ps))");
  std::smatch m;
  if (!std::regex_match(text, m, kTime))
    throw InputError(what + " '" + text + "' is not a time with a unit (s, ms, us, ns, ps), e.g. 150us");
  const std::string unit = m[2];
  const long double scale = unit == "s" ? 1e12L : unit == "ms" ? 1e9L : unit == "us" ? 1e6L : unit == "ns" ? 1e3L : 1.0L;
  const long double ps = std::stold(m[1].str()) * scale;
  if (ps >= 1e18L) throw InputError(what + " '" + text + "' is too long");
  return timing::ps_t(std::llround(ps));
}

std::pair<timing::ps_t, timing::ps_t> parse_window(const std::string& text) {
  const auto colon = text.find(':');
  if (colon == std::string::npos) throw InputError("--trace-window '" + text + "' is not T0:T1 (e.g. 1ms:2ms)");
  const timing::ps_t t0 = parse_sim_time(text.substr(0, colon), "--trace-window start");
  const timing::ps_t t1 = parse_sim_time(text.substr(colon + 1), "--trace-window end");
  if (t1 <= t0) throw InputError("--trace-window '" + text + "' ends before it starts");
  return {t0, t1};
}

platform::BoardConfig::Waveform resolve_waveform(const WaveformOptions& o, const platform::BoardConfig& cfg) {
  platform::BoardConfig::Waveform w;
  if (!o.window.empty()) std::tie(w.from, w.to) = parse_window(o.window);
  if (o.vcd_rtl.empty()) return w;
  if (cfg.pu.core != "rtl")
    throw InputError("--vcd-rtl dumps the Verilated processing unit: it needs --core rtl (pu.core is '" +
                     cfg.pu.core + "')");
  golden::check_writable(o.vcd_rtl);
  w.rtl_path = o.vcd_rtl;
  return w;
}

PartialOutput::~PartialOutput() {
  std::error_code ec;
  if (!path_.empty()) std::filesystem::remove(path_, ec);
}

}  // namespace stereovp::cli
