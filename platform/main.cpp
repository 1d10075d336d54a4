// stereovp: the command-line front end of the virtual platform.
#include <cstdio>
#include <cstdlib>
#include <exception>

#include <CLI/CLI.hpp>
#include <systemc>

#include "build_info.h"
#include "commands.h"
#include "completion.h"
#include "golden/errors.h"

namespace stereovp::cli {
int& command_status() {
  static int status = 0;
  return status;
}
}  // namespace stereovp::cli

namespace {
// Documented exit statuses (README.md): 0 clean, 2 bad input, 3 internal error,
// 4 data lost (run, contention), 5 firmware failed (run --firmware).
constexpr int kExitBadInput = 2;
constexpr int kExitInternal = 3;
}  // namespace

// SystemC's own main() would print its banner before anything else; this one silences it and
// then enters the SystemC kernel the standard way, which calls sc_main().
int main(int argc, char** argv) {
  setenv("SYSTEMC_DISABLE_COPYRIGHT_MESSAGE", "1", 0);
  return sc_core::sc_elab_and_sim(argc, argv);
}

extern "C" int sc_main(int argc, char* argv[]) {
  // sc_stop() is how a run ends; its info message is noise on the console.
  sc_core::sc_report_handler::set_actions("/OSCI/SystemC", sc_core::SC_INFO, sc_core::SC_DO_NOTHING);
  CLI::App app{"stereovp - SystemC/TLM-2.0 virtual platform of an FPGA stereo depth-map system", "stereovp"};
  app.require_subcommand(1);
  app.set_version_flag("--version", stereovp::platform::version_text(),
                       "Print the version, the git revision and the library versions, and exit");
  app.footer("Run 'stereovp COMMAND --help' for a command's options. Example:\n"
             "  stereovp run --out out/run    # the whole board on the built-in scene, 3 frames");
  stereovp::cli::add_scene_command(app);
  stereovp::cli::add_match_command(app);
  stereovp::cli::add_contention_command(app);
  stereovp::cli::add_run_command(app);
  stereovp::cli::add_sweep_command(app);
  stereovp::cli::add_faults_command(app);
  stereovp::cli::add_completion_command(app);  // last: it describes the commands above
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "stereovp: error: %s\n", e.what());
    return kExitBadInput;
  } catch (const stereovp::InputError& e) {
    std::fprintf(stderr, "stereovp: error: %s\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    // Bad input found inside a SystemC process arrives wrapped in an sc_report: report the
    // InputError itself (golden/errors.h).
    if (const std::exception_ptr kept = stereovp::kept_input_error()) {
      try {
        std::rethrow_exception(kept);
      } catch (const stereovp::InputError& ie) {
        std::fprintf(stderr, "stereovp: error: %s\n", ie.what());
        return kExitBadInput;
      }
    }
    std::fprintf(stderr, "stereovp: internal error: %s\n", e.what());
    return kExitInternal;
  }
  return stereovp::cli::command_status();
}
