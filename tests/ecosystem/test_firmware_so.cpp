// Firmware shared objects (`stereovp run --firmware PATH/libfw.so`, platform/firmware_loader.h):
// one runs exactly as the built-in program it was built from; bad objects are refused before
// the run; a fault in the firmware's own code ends the run with exit status 5 and stats.json; a
// monitor pointed at the buffer being written counts display tears.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

#include <nlohmann/json.hpp>

#include "run_command.h"
#include "scratch_test.h"
#include "shared_data.h"

namespace fs = std::filesystem;
using nlohmann::json;
using stereovp::testing::run_command;
using stereovp::testing::slurp;

namespace {

constexpr int kExitBadInput = 2, kExitFirmwareFailed = 5;

std::string so(const std::string& name) { return std::string(STEREOVP_TEST_FIRMWARE_DIR) + "/lib" + name + ".so"; }

class FirmwareSo : public stereovp::testing::ScratchTest {
 protected:
  FirmwareSo() : ScratchTest("stereovp_fwso") {}

  stereovp::testing::CommandResult run(const std::string& firmware, const std::string& out, const std::string& extra = "") {
    return run_command(stereovp::testing::stereovp_binary().string() + " run --quiet --firmware " + firmware +
                           " --out " + (dir_ / out).string() + " " + extra,
                       dir_);
  }
  json stats(const std::string& out) const {
    std::ifstream f(dir_ / out / "stats.json");
    return json::parse(f);
  }
  // Refused before the run: status 2, one error line naming `needle`, no output folder content.
  void expect_refused(const std::string& firmware, const std::string& needle) {
    const auto r = run(firmware, "out");
    EXPECT_EQ(r.status, kExitBadInput) << r.err;
    EXPECT_EQ(r.err.rfind("stereovp: error: firmware '" + firmware + "'", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(dir_ / "out" / "config.json"));
  }

};

TEST_F(FirmwareSo, RunsExactlyAsTheBuiltInProgramItWasBuiltFrom) {
  const auto a = run("boot_capture", "builtin", "--frames 2");
  ASSERT_EQ(a.status, 0) << a.err;
  const auto b = run(so("fw_boot_capture"), "so", "--frames 2");
  ASSERT_EQ(b.status, 0) << b.err;
  // Every output file the same, byte for byte, but for the program's name and the wall time.
  std::set<std::string> files_a, files_b;
  for (const auto& e : fs::directory_iterator(dir_ / "builtin")) files_a.insert(e.path().filename().string());
  for (const auto& e : fs::directory_iterator(dir_ / "so")) files_b.insert(e.path().filename().string());
  EXPECT_EQ(files_a, files_b);
  EXPECT_GE(files_a.size(), 4u);
  for (const auto& f : files_a) {
    if (f == "stats.json" || f == "config.json") continue;
    EXPECT_EQ(slurp(dir_ / "builtin" / f), slurp(dir_ / "so" / f)) << f;
  }
  json sa = stats("builtin"), sb = stats("so");
  EXPECT_EQ(sb["firmware"]["program"], so("fw_boot_capture"));
  EXPECT_GT(sa["firmware"]["reads"].get<int>(), 100);
  for (json* s : {&sa, &sb}) {
    for (const char* k : {"wall_s", "sim_to_wall"}) s->erase(k);
    (*s)["firmware"].erase("program");
  }
  EXPECT_EQ(sa, sb) << sa.dump(1) << "\n" << sb.dump(1);
}

// With firmware the monitor shows whatever PORT6 points at: pointed at the buffer the PU writes,
// it shows frame 0 partly written, and that is a display tear (reported, not loss). The built-in
// programs show the other buffer until a frame is done and count none.
TEST_F(FirmwareSo, AMonitorOnTheBufferBeingWrittenCountsDisplayTears) {
  const auto a = run(so("fw_vga_on_pu_output"), "on_pu", "--frames 1");
  ASSERT_EQ(a.status, 0) << a.err;
  EXPECT_GT(stats("on_pu")["vga"]["display_tears"].get<int>(), 0);
  EXPECT_FALSE(stats("on_pu")["data_lost"].get<bool>());
  const auto b = run("boot_capture", "builtin", "--frames 1");
  ASSERT_EQ(b.status, 0) << b.err;
  EXPECT_EQ(stats("builtin")["vga"]["display_tears"].get<int>(), 0);
}

TEST_F(FirmwareSo, ARunIsReproducedFromItsConfigJsonInAnotherDirectory) {
  const std::string bin = stereovp::testing::stereovp_binary().string();
  // Given relative to the firmware's folder; config.json records the absolute path.
  const auto a = run_command("cd " STEREOVP_TEST_FIRMWARE_DIR " && " + bin +
                                 " run --quiet --frames 1 --firmware libfw_boot_capture.so --out " + (dir_ / "a").string(),
                             dir_);
  ASSERT_EQ(a.status, 0) << a.err;
  std::ifstream cfg(dir_ / "a" / "config.json");
  EXPECT_EQ(json::parse(cfg)["firmware"]["program"], so("fw_boot_capture"));
  const auto b = run_command("cd " + dir_.string() + " && " + bin + " run --quiet --config " +
                                 (dir_ / "a" / "config.json").string() + " --out " + (dir_ / "b").string(),
                             dir_);
  ASSERT_EQ(b.status, 0) << b.err;
  for (const char* f : {"config.json", "disparity_0000.png", "vga_0000.png"})
    EXPECT_EQ(slurp(dir_ / "a" / f), slurp(dir_ / "b" / f)) << f;
}

TEST_F(FirmwareSo, AFirmwareInCxxLinksAgainstTheSameSdk) {
  const auto r = run(so("fw_cxx"), "out", "--set log.modules.firmware=info");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE((r.out + r.err).find("cxx_firmware: BOARD.FRAMES = 3"), std::string::npos) << r.out << r.err;
}

TEST_F(FirmwareSo, AFailingProgramFailsAsABuiltInDoes) {
  const auto r = run(so("fw_returns_3"), "out");
  EXPECT_EQ(r.status, kExitFirmwareFailed) << r.err;
  EXPECT_NE(r.err.find("firmware " + so("fw_returns_3") + " returned 3"), std::string::npos) << r.err;
  EXPECT_EQ(stats("out")["firmware"]["exit_code"], 3);
}

void expect_crash(const stereovp::testing::CommandResult& r, const json& st, const std::string& firmware,
                  const std::string& signal) {
  EXPECT_EQ(r.status, kExitFirmwareFailed) << r.err;
  EXPECT_NE(r.err.find("stereovp: error: firmware " + firmware + " crashed: " + signal), std::string::npos) << r.err;
  EXPECT_NE(st["firmware"]["crash"].get<std::string>().find(signal), std::string::npos) << st["firmware"].dump(1);
  EXPECT_EQ(st["firmware"]["finished"], false);
  // What was measured up to the crash: the frame it streamed, and the board stopped right there.
  EXPECT_EQ(st["pu"]["frames"], 1);
  EXPECT_GT(st["firmware"]["reads"].get<int>(), 100);
  EXPECT_NEAR(st["simulated_s"].get<double>() * 1e6, st["firmware"]["finish_us"].get<double>(), 2.0);
}

TEST_F(FirmwareSo, ANullDereferenceIsAFirmwareCrashWithStats) {
  const auto r = run(so("fw_crash_null"), "out");
  expect_crash(r, stats("out"), so("fw_crash_null"), "SIGSEGV (invalid memory access at 0x0, instruction at libfw_crash_null.so+0x");
  EXPECT_TRUE(fs::exists(dir_ / "out" / "disparity_0000.png"));
}

TEST_F(FirmwareSo, ADivisionByZeroIsAFirmwareCrash) {
  const auto r = run(so("fw_crash_div"), "out");
  expect_crash(r, stats("out"), so("fw_crash_div"), "SIGFPE (integer division by zero");
}

TEST_F(FirmwareSo, AStackOverflowIsAFirmwareCrash) {
  const auto r = run(so("fw_crash_stack"), "out");
  expect_crash(r, stats("out"), so("fw_crash_stack"), "SIGSEGV");
}

TEST_F(FirmwareSo, BadObjectsAreRefusedBeforeTheRun) {
  std::ofstream(dir_ / "notes.so") << "not an ELF file\n";
  expect_refused((dir_ / "notes.so").string(), "cannot be loaded as a shared object");
  expect_refused((dir_ / "missing.so").string(), "is not a file");
  expect_refused(so("fw_no_entry"), "has no entry point int stereovp_firmware_main(void)");
  expect_refused(so("fw_wrong_abi"), "was built for firmware ABI 999; this stereovp runs ABI 1");
  expect_refused(so("fw_no_abi"), "has no stereovp_firmware_abi_version");
  expect_refused(so("fw_missing_symbol"), "hal_no_such_function");
}

TEST_F(FirmwareSo, BuiltInProgramsStayAvailableByName) {
  const auto r = run("no_such_program", "out");
  EXPECT_EQ(r.status, kExitBadInput);
  EXPECT_NE(r.err.find("built-in: boot_capture"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "out" / "config.json"));
}

}  // namespace
