#include "rtl_waveform.h"

#include "golden/errors.h"
#include "golden/image_io.h"

namespace stereovp::cli {

void add_waveform_options(CLI::App& cmd, std::string& vcd_rtl) {
  cmd.add_option("--vcd-rtl", vcd_rtl,
                 "With --core rtl: the Verilated processing unit's internal signals as a VCD for GTKWave "
                 "(over --trace-window)")
      ->type_name("FILE.vcd");
}

platform::BoardConfig::Waveform resolve_waveform(const std::string& vcd_rtl, const platform::BoardConfig& cfg,
                                                 const trace::Window& window) {
  platform::BoardConfig::Waveform w;
  if (vcd_rtl.empty()) return w;
  if (cfg.pu.core != "rtl")
    throw InputError("--vcd-rtl dumps the Verilated processing unit: it needs --core rtl (pu.core is '" +
                     cfg.pu.core + "')");
  golden::check_writable(vcd_rtl);
  w.rtl_path = vcd_rtl;
  w.from = window.t0;
  w.to = window.t1;
  return w;
}

}  // namespace stereovp::cli
