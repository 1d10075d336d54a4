// golden/output_files.h: every output appears whole under its name, and a command's OutputSet puts
// its files in place only when it commits: closed without commit, it leaves no file it wrote and
// no folder it created, and an existing file of the same name keeps its content.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

#include <opencv2/core.hpp>

#include "golden/errors.h"
#include "golden/image_io.h"
#include "golden/output_files.h"
#include "scratch_test.h"

using namespace stereovp;
namespace fs = std::filesystem;

namespace {

class OutputFiles : public stereovp::testing::ScratchTest {
 protected:
  OutputFiles() : ScratchTest("stereovp_outputs") {}
};

std::string text_of(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
}

std::vector<std::string> names_in(const fs::path& dir) {
  std::vector<std::string> v;
  for (const auto& e : fs::recursive_directory_iterator(dir)) v.push_back(fs::relative(e.path(), dir).string());
  std::sort(v.begin(), v.end());
  return v;
}

TEST_F(OutputFiles, TemporaryNameKeepsTheExtensionLastAndIsHidden) {
  const fs::path t = temporary_name("out/vga_0001.png");
  EXPECT_EQ(t.parent_path(), fs::path("out"));
  EXPECT_EQ(t.extension(), ".png");
  EXPECT_EQ(t.filename().string().rfind(".vga_0001.partial-", 0), 0u) << t;
}

TEST_F(OutputFiles, WithoutASetEachFileAppearsAtOnce) {
  write_text_file(dir_ / "a.txt", "one\n");
  EXPECT_EQ(text_of(dir_ / "a.txt"), "one\n");
  EXPECT_EQ(names_in(dir_), std::vector<std::string>{"a.txt"});
  EXPECT_THROW(write_text_file(dir_ / "missing" / "b.txt", "x"), InputError);
}

TEST_F(OutputFiles, CommitPutsEveryFileInPlace) {
  const fs::path out = dir_ / "new" / "run";
  {
    OutputSet set(out);
    EXPECT_TRUE(fs::is_directory(out));
    write_text_file(out / "config.json", "{}\n");
    golden::write_image((out / "vga_0000.png").string(), cv::Mat(4, 6, CV_8UC3, cv::Scalar(1, 2, 3)));
    EXPECT_FALSE(fs::exists(out / "config.json"));  // staged until the command completes
    EXPECT_FALSE(fs::exists(out / "vga_0000.png"));
    set.commit();
  }
  EXPECT_EQ(names_in(out), (std::vector<std::string>{"config.json", "vga_0000.png"}));
  EXPECT_EQ(text_of(out / "config.json"), "{}\n");
}

TEST_F(OutputFiles, AFailedCommandLeavesNoFileAndNoFolderItCreated) {
  try {
    OutputSet set(dir_ / "new" / "nested");
    write_text_file(dir_ / "new" / "nested" / "config.json", "{}\n");
    std::thread([&] { write_text_file(dir_ / "new" / "nested" / "from_a_thread.txt", "x"); }).join();
    throw InputError("found bad during the run");
  } catch (const InputError&) {
  }
  EXPECT_FALSE(fs::exists(dir_ / "new"));
}

TEST_F(OutputFiles, AnExistingFolderKeepsWhatItHeldAndEarlierFilesTheirContent) {
  fs::create_directories(dir_ / "o");
  write_text_file(dir_ / "o" / "config.json", "earlier\n");
  write_text_file(dir_ / "o" / "keep.txt", "the user's\n");
  {
    OutputSet set(dir_ / "o");
    write_text_file(dir_ / "o" / "config.json", "this run\n");
    write_text_file(dir_ / "o" / "stats.json", "{}\n");
  }  // no commit
  EXPECT_EQ(names_in(dir_ / "o"), (std::vector<std::string>{"config.json", "keep.txt"}));
  EXPECT_EQ(text_of(dir_ / "o" / "config.json"), "earlier\n");
}

TEST_F(OutputFiles, AFileWrittenTwiceIsPutInPlaceOnceWithItsLastContent) {
  {
    OutputSet set(dir_);
    write_text_file(dir_ / "a.txt", "first\n");
    write_text_file(dir_ / "b.txt", "b\n");
    write_text_file(dir_ / "a.txt", "second\n");
    set.commit();
  }
  EXPECT_EQ(names_in(dir_), (std::vector<std::string>{"a.txt", "b.txt"}));
  EXPECT_EQ(text_of(dir_ / "a.txt"), "second\n");
}

TEST_F(OutputFiles, AnOwnedFolderIsEmptiedWhateverWroteIntoIt) {
  fs::create_directories(dir_ / "campaign");
  {
    OutputSet set(dir_ / "campaign", OutputSet::kFolderIsOwned);
    fs::create_directories(dir_ / "campaign" / "runs" / "f00000");
    std::ofstream(dir_ / "campaign" / "runs" / "f00000" / "stderr.txt") << "a child's";
  }
  EXPECT_TRUE(names_in(dir_ / "campaign").empty());  // the folder was the user's: kept, empty
  {
    OutputSet set(dir_ / "new_campaign", OutputSet::kFolderIsOwned);
    std::ofstream(dir_ / "new_campaign" / "x") << "x";
  }
  EXPECT_FALSE(fs::exists(dir_ / "new_campaign"));
}

TEST_F(OutputFiles, OutputFileIsPutInPlaceOnlyWhenDone) {
  {
    OutputFile f(dir_ / "w.vcd");
    std::ofstream(f.temp()) << "$end\n";
  }
  EXPECT_TRUE(names_in(dir_).empty());
  {
    OutputFile f(dir_ / "w.vcd");
    std::ofstream(f.temp()) << "$end\n";
    f.done();
  }
  EXPECT_EQ(names_in(dir_), std::vector<std::string>{"w.vcd"});
  OutputFile none{fs::path()};
  EXPECT_TRUE(none.temp().empty());
}

TEST_F(OutputFiles, OneSetAtATimeAndAnUncreatableFolderIsBadInput) {
  std::ofstream(dir_ / "file") << "x";
  EXPECT_THROW(OutputSet(dir_ / "file" / "sub"), InputError);
  OutputSet set(dir_ / "a");
  EXPECT_THROW(OutputSet(dir_ / "b"), std::logic_error);
  EXPECT_FALSE(fs::exists(dir_ / "b"));
}

}  // namespace
