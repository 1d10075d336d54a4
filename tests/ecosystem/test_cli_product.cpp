// The CLI as a user meets it: --version, help texts (options with defaults, an example, no
// project-internal references), a run reproduced from the config.json it wrote, and the bash
// completion generated from the CLI definition.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <vector>

#include <nlohmann/json.hpp>

#include "run_command.h"
#include "scratch_test.h"
#include "shared_data.h"

namespace fs = std::filesystem;
using nlohmann::json;
using stereovp::testing::run_command;
using stereovp::testing::slurp;

namespace {

class Product : public stereovp::testing::ScratchTest {
 protected:
  Product() : ScratchTest("stereovp_product") {}
  stereovp::testing::CommandResult stereovp(const std::string& args) {
    return run_command(stereovp::testing::stereovp_binary().string() + " " + args, dir_);
  }
  json load(const fs::path& p) const {
    std::ifstream f(p);
    return json::parse(f);
  }
};

// The subcommands the top-level help lists (every one, including ones added later).
std::vector<std::string> subcommands(const std::string& help) {
  std::vector<std::string> v;
  const auto at = help.find("Subcommands:\n");
  if (at == std::string::npos) return v;
  std::istringstream lines(help.substr(at + 13));
  for (std::string line; std::getline(lines, line) && line.rfind("  ", 0) == 0;) {
    std::istringstream words(line);
    std::string name;
    words >> name;
    v.push_back(name);
  }
  return v;
}

TEST_F(Product, VersionNamesTheRevisionAndTheLibraries) {
  const auto r = stereovp("--version");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(std::regex_search(r.out, std::regex("^stereovp [0-9]+\\.[0-9]+\\.[0-9]+ \\(git [^ )]+\\)\n"))) << r.out;
  EXPECT_TRUE(std::regex_search(r.out, std::regex("SystemC 2\\.3\\.[0-9]"))) << r.out;
  EXPECT_TRUE(std::regex_search(r.out, std::regex("Verilator 5\\.[0-9]+"))) << r.out;
  EXPECT_TRUE(std::regex_search(r.out, std::regex("OpenCV 4\\.[0-9]+\\.[0-9]+"))) << r.out;
  EXPECT_NE(r.out.find("firmware ABI 1"), std::string::npos) << r.out;
}

TEST_F(Product, EveryHelpListsItsOptionsWithAnExampleAndSpeaksOfTheProductOnly) {
  const auto top = stereovp("--help");
  ASSERT_EQ(top.status, 0);
  const std::vector<std::string> commands = subcommands(top.out);
  for (const char* c : {"scene", "match", "contention", "run", "completion"})
    EXPECT_NE(std::find(commands.begin(), commands.end(), c), commands.end()) << c << "\n" << top.out;
  for (const auto& c : commands) {
    const auto h = stereovp(c + " --help");
    ASSERT_EQ(h.status, 0) << c;
    EXPECT_NE(h.out.find("Example:\n  "), std::string::npos) << h.out;
    EXPECT_EQ(h.out.find("issue"), std::string::npos) << h.out;
  }
  EXPECT_EQ(top.out.find("issue"), std::string::npos) << top.out;
  // Options that have a default show it.
  const auto run = stereovp("run --help");
  for (const char* o : {"--arch INT=5", "--core {rtl,model}=model", "--frames INT=3", "--threshold INT=10", "--out TEXT=out"})
    EXPECT_NE(run.out.find(o), std::string::npos) << o << "\n" << run.out;
  EXPECT_NE(stereovp("contention --help").out.find("--policy {self-initiating,request,fixed-priority}=self-initiating"),
            std::string::npos);
}

// Every output file of two runs equal, but for the wall time in stats.json.
void expect_same_outputs(const fs::path& a, const fs::path& b) {
  std::set<std::string> fa, fb;
  for (const auto& e : fs::directory_iterator(a)) fa.insert(e.path().filename().string());
  for (const auto& e : fs::directory_iterator(b)) fb.insert(e.path().filename().string());
  ASSERT_EQ(fa, fb);
  for (const auto& f : fa) {
    if (f == "stats.json") continue;
    EXPECT_EQ(slurp(a / f), slurp(b / f)) << f;
  }
  auto stats = [](const fs::path& p) {
    std::ifstream s(p);
    json j = json::parse(s);
    j.erase("wall_s");
    j.erase("sim_to_wall");
    return j;
  };
  EXPECT_EQ(stats(a / "stats.json"), stats(b / "stats.json"));
}

TEST_F(Product, ARunIsReproducedFromTheConfigJsonItWrote) {
  const auto first = stereovp("run --quiet --frames 2 --arch 3 --threshold 17 --set clocks.sram_mhz=45 "
                              "--set input.scene_width=200 --set input.scene_height=120 --set camera.right.phase_us=300.25 "
                              "--set log.modules.board=info --out " + (dir_ / "first").string());
  ASSERT_EQ(first.status, 0) << first.err;
  // From another working directory, with nothing but the output folder.
  const fs::path elsewhere = dir_ / "elsewhere";
  fs::create_directories(elsewhere);
  const auto again = run_command("cd " + elsewhere.string() + " && " + stereovp::testing::stereovp_binary().string() +
                                     " run --quiet --config " + (dir_ / "first" / "config.json").string() + " --out " +
                                     (dir_ / "again").string(),
                                 dir_);
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_EQ(load(dir_ / "first" / "config.json")["pu"]["arch"], 3);
  expect_same_outputs(dir_ / "first", dir_ / "again");
}

// The completion script, sourced into bash, asked what `words` (the last one being completed) may be.
std::string complete(const fs::path& script, const std::string& words) {
  const fs::path d = fs::temp_directory_path() / ("stereovp_completion_" + std::to_string(::getpid()));
  fs::create_directories(d);
  const auto r = run_command("bash -c 'source " + script.string() + " && COMP_WORDS=(" + words +
                                 ") && COMP_CWORD=$((${#COMP_WORDS[@]} - 1)) && _stereovp && echo \"${COMPREPLY[*]}\"'",
                             d);
  fs::remove_all(d);
  return r.out;
}

TEST_F(Product, BashCompletionComesFromTheCliDefinition) {
  const auto r = stereovp("completion bash --out " + (dir_ / "stereovp.bash").string());
  ASSERT_EQ(r.status, 0) << r.err;
  const fs::path built = fs::path(STEREOVP_BIN_DIR) / ".." / "share" / "bash-completion" / "completions" / "stereovp";
  EXPECT_EQ(slurp(dir_ / "stereovp.bash"), slurp(built)) << "the build's completion file is stale";
  const fs::path s = dir_ / "stereovp.bash";
  EXPECT_EQ(complete(s, "stereovp \"\""), "--help -h --version scene match contention run sweep faults completion\n");
  EXPECT_EQ(complete(s, "stereovp run --co"), "--config --core\n");
  EXPECT_EQ(complete(s, "stereovp run --core \"\""), "rtl model\n");
  EXPECT_EQ(complete(s, "stereovp run --firmware b"), "boot_capture\n");
  EXPECT_EQ(complete(s, "stereovp run --out \"\""), "\n");  // a path: bash's own file-name completion
  EXPECT_EQ(complete(s, "stereovp match --impl \"\""), "golden rtl\n");
  EXPECT_EQ(complete(s, "stereovp contention --read-stop l"), "lookahead\n");
  EXPECT_EQ(complete(s, "stereovp scene --seed 3 --w"), "--width\n");
  EXPECT_EQ(complete(s, "stereovp sweep --backend \"\""), "local slurm\n");
  EXPECT_EQ(complete(s, "stereovp faults --ty"), "--types\n");
}

}  // namespace
