#include "pu/pu_module.h"

#include "golden/errors.h"
#include "time/sc_now.h"

namespace stereovp::pu {

PuModule::PuModule(sc_core::sc_module_name name, const PuFifoDriver::Config& cfg, mem::AsyncFifo* left,
                   mem::AsyncFifo* right, mem::AsyncFifo* out, sc_core::sc_time period)
    : sc_core::sc_module(name), driver_(cfg, left, right, out), period_(period) {
  driver_.on_frame_done([this](const PuFrameRecord& f) {
    if (observer_) observer_(f);
    // The driver may run ahead of SystemC time (it is clocked from the controller's decisions):
    // the event fires at the edge the core set done.
    const timing::ps_t t = driver_.config().clk.edge(f.done_edge);
    const timing::ps_t now = timing::now_ps();
    frame_done_.notify(t > now ? timing::sc_ps(t - now) : sc_core::SC_ZERO_TIME);
  });
  SC_THREAD(run);
}

void PuModule::run() {
  run_keeping_input_errors([this] { run_body(); });
}

void PuModule::run_body() {
  for (;;) {
    wait(period_);
    driver_.advance();
  }
}

}  // namespace stereovp::pu
