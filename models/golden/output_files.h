#pragma once
// How every output file of a command appears: written whole under a temporary name in the same
// folder, then renamed onto its name, so a reader never sees a partial file. While an OutputSet
// is open (one per process: a command's run), the renames wait for its commit(): a command that
// fails leaves none of its files and no folder it created, and an existing file of the same name
// (an earlier run's) is untouched until the run has completed. No SystemC, no OpenCV.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace stereovp {

// The temporary name beside path: dot-prefixed, the process id, and path's extension kept last
// (encoders such as OpenCV's pick theirs by it). "out/vga_0001.png" -> "out/.vga_0001.partial-42.png".
std::filesystem::path temporary_name(const std::filesystem::path& path);

// Puts the complete file written at tmp in place as path: renamed now, or at the open OutputSet's
// commit. InputError "cannot write 'path': ..." if the rename fails (tmp is then removed).
// Thread-safe (the PNG writer's thread calls it).
void put_in_place(const std::filesystem::path& tmp, const std::filesystem::path& path);

// text written to temporary_name(path) and put in place; InputError "cannot write 'path'".
void write_text_file(const std::filesystem::path& path, const std::string& text);

// A file that another library writes by name (Verilator's VCD): it writes temp(); done() puts it
// in place; a file never done is removed.
class OutputFile {
 public:
  explicit OutputFile(std::filesystem::path path);  // empty path: no file
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;
  const std::string& temp() const { return temp_; }
  void done();

 private:
  std::filesystem::path path_;
  std::string temp_;
};

// The outputs of one command. Opening it creates dir (unless empty) and the missing folders above
// it (InputError "cannot create output directory" if it cannot); while it is open, put_in_place()
// only records the renames. commit() performs them, in the order the files were completed. Closed
// without commit() (an exception, bad input found during the run), it removes every file it
// recorded and each folder it created that is then empty; with kFolderIsOwned (a folder that was new
// or empty, e.g. a fault campaign's) everything in dir and dir itself if it created it.
class OutputSet {
 public:
  enum Ownership { kOwnFilesOnly, kFolderIsOwned };
  explicit OutputSet(const std::filesystem::path& dir = {}, Ownership ownership = kOwnFilesOnly);
  ~OutputSet();
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;

  // The renames, then the folders are kept. InputError if one fails (the files not yet renamed
  // are removed, as are those this commit already renamed).
  void commit();

 private:
  friend void put_in_place(const std::filesystem::path&, const std::filesystem::path&);
  void record(const std::filesystem::path& tmp, const std::filesystem::path& path);
  void roll_back();

  std::filesystem::path dir_;
  Ownership ownership_;
  std::vector<std::filesystem::path> created_;  // folders this set created, innermost first
  std::vector<std::pair<std::filesystem::path, std::filesystem::path>> staged_;  // (tmp, path)
  bool closed_ = false;
};

}  // namespace stereovp
