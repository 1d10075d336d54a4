// What the fuzzers found, as a user meets it on the command line (docs/testing.md, "What the
// fuzzers found"): each is one clear error line, exit status 2 and no output file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <utility>
#include <string>

#include "run_command.h"

namespace fs = std::filesystem;
using stereovp::testing::run_command;

namespace {

const std::string kBin = std::string(STEREOVP_BIN_DIR) + "/stereovp";

void expect_one_error_line(const stereovp::testing::CommandResult& r, const std::string& names) {
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(r.err.rfind("stereovp: error: ", 0), 0u) << r.err;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "more than one line: " << r.err;
  EXPECT_NE(r.err.find(names), std::string::npos) << r.err;
}

// image_source: the sequence pattern was snprintf's format string.
TEST(FuzzFindings, SequencePatternWithOtherConversionsIsRefused) {
  const fs::path d = stereovp::testing::scratch_dir("stereovp_fuzz_findings", "pattern");
  const std::string scene = (d / "scene").string();
  ASSERT_EQ(run_command(kBin + " scene --out " + scene + " --width 160 --height 120", d).status, 0);
  fs::copy_file(scene + "/left.png", d / "f_0.png");
  fs::copy_file(scene + "/left.png", d / "f_1.png");
  for (const char* pattern : {"f_%s.png", "f_%n%d.png", "f_%d_%d.png", "f_%*d.png", "f_%ld.png", "f_100%.png"}) {
    const fs::path out = d / "out";
    const auto r = run_command(kBin + " run --frames 1 --left '" + (d / pattern).string() + "' --right " + scene +
                                   "/right.png --out " + out.string(), d);
    SCOPED_TRACE(pattern);
    expect_one_error_line(r, "frame-number conversion");
    // run writes config.json before it opens the cameras' sources (as for a missing image); nothing else.
    if (fs::exists(out))
      for (const auto& e : fs::directory_iterator(out)) EXPECT_EQ(e.path().filename(), "config.json") << "output written";
  }
  // The documented forms still read the sequence.
  for (const char* pattern : {"f_%d.png", "f_%1d.png", "f_%01d.png", "f_%i.png", "f_%u.png"}) {
    const auto r = run_command(kBin + " run --quiet --frames 1 --left '" + (d / pattern).string() + "' --right " +
                                   scene + "/right.png --out " + (d / "out2").string(), d);
    SCOPED_TRACE(pattern);
    EXPECT_EQ(r.status, 0) << r.err;
  }
}

// config: a --set key or bare-word value that is not UTF-8 reached nlohmann::json's dump (in an
// error message or config.json), which threw: an internal error, exit 3.
TEST(FuzzFindings, SetArgumentThatIsNotUtf8IsRefused) {
  const fs::path d = stereovp::testing::scratch_dir("stereovp_fuzz_findings", "utf8");
  for (const char* set : {"camera.noise_seed=\\377", "input.left=\\377.png", "log.modules.\\377=debug"}) {
    const fs::path out = d / "out";
    const auto r = run_command(kBin + " run --frames 1 --set \"$(printf '" + set + "')\" --out " + out.string(), d);
    SCOPED_TRACE(set);
    expect_one_error_line(r, "not valid UTF-8");
    EXPECT_FALSE(fs::exists(out)) << "output written";
  }
  const auto r = run_command(kBin + " contention --frames 1 --set \"$(printf 'memory.fifo_depth=\\377')\" --json " +
                                 (d / "c.json").string(), d);
  expect_one_error_line(r, "not valid UTF-8");
  EXPECT_FALSE(fs::exists(d / "c.json")) << "output written";
}

// sweep_spec: a spec field read with json::value(name, "text") that held another type threw
// json's type_error (command, a plot's kind or reduce): an internal error, exit 3.
TEST(FuzzFindings, SweepSpecStringFieldOfAnotherTypeIsRefused) {
  const fs::path d = stereovp::testing::scratch_dir("stereovp_fuzz_findings", "sweep");
  const std::string grid = R"("grid": {"memory.fifo_depth": [8, 16]}, "metrics": ["words_lost"])";
  const std::pair<const char*, std::string> cases[] = {
      {"command", R"({"command": 5, )" + grid + "}"},
      {"kind", R"({"command": "contention", )" + grid + R"(, "plots": [{"kind": 1, "x": "memory.fifo_depth"}]})"},
      {"reduce", R"({"command": "contention", )" + grid +
                     R"(, "plots": [{"kind": "lines", "x": "memory.fifo_depth", "y": "words_lost", "reduce": 3}]})"},
  };
  for (const auto& [field, text] : cases) {
    const fs::path spec = d / "spec.json", out = d / "out";
    std::ofstream(spec) << text;
    const auto r = run_command(kBin + " sweep " + spec.string() + " --out " + out.string(), d);
    SCOPED_TRACE(field);
    expect_one_error_line(r, std::string("'") + field + "' has the wrong type");
    EXPECT_FALSE(fs::exists(out)) << "output written";
  }
}

}  // namespace
