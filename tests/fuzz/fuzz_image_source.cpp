// The camera's image and sequence sources (models/camera/image_source.h) around OpenCV's decoders.
// Input: a mode byte, then
//   mode 0 (still image):  an extension byte (.png .pgm .ppm .bmp .jpg .tif), the file's bytes;
//   mode 1 (sequence):     a pattern line (the file name part of `--left`, e.g. "f_%02d.png"),
//                          then two files' bytes split at the first "\n----\n", saved as
//                          frames 0 and 1 of the pattern's numbering where the pattern names them;
//   mode 2 (directory):    two files' bytes as in mode 1, saved as a.png and b.pgm in a folder.
// Properties: a source that cannot be read is an InputError and nothing else; a source that
// opens delivers non-empty 8-bit gray or BGR frames of its stated size, also when it loops.
#include <filesystem>
#include <fstream>
#include <string>

#include <opencv2/core.hpp>
#include <opencv2/core/utils/logger.hpp>

#include "camera/image_source.h"
#include "fuzz_input.h"
#include "golden/errors.h"

namespace {

namespace fs = std::filesystem;
using stereovp::fuzz::broken;

void write_file(const fs::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}

std::pair<std::string, std::string> two_files(const std::string& rest) {
  const std::size_t split = rest.find("\n----\n");
  if (split == std::string::npos) return {rest, rest};
  return {rest.substr(0, split), rest.substr(split + 6)};
}

// The source's spec (what --left would say) after laying out the input's files in `dir`.
std::string lay_out(stereovp::fuzz::Bytes& in, const fs::path& dir) {
  static const char* const kExtensions[] = {".png", ".pgm", ".ppm", ".bmp", ".jpg", ".tif"};
  const unsigned mode = in.u8() % 3;
  if (mode == 0) {
    const fs::path file = dir / (std::string("image") + kExtensions[in.u8() % 6]);
    write_file(file, in.rest());
    return file.string();
  }
  std::string rest = in.rest();
  if (mode == 1) {
    const std::size_t eol = rest.find('\n');
    std::string pattern = rest.substr(0, eol);
    rest = eol == std::string::npos ? "" : rest.substr(eol + 1);
    if (pattern.find('/') != std::string::npos || pattern.find('\0') != std::string::npos) return "";
    const auto [first, second] = two_files(rest);
    // The frames as they would be numbered: name them with the pattern where it is one.
    for (int i = 0; i < 2; ++i) {
      const std::string& bytes = i == 0 ? first : second;
      const std::string name = pattern.size() < 200 && pattern.find_first_of("%") != std::string::npos
                                   ? pattern.substr(0, pattern.find('%')) + std::to_string(i) + ".png"
                                   : "frame" + std::to_string(i) + ".png";
      write_file(dir / name, bytes);
    }
    return (dir / pattern).string();
  }
  const auto [first, second] = two_files(rest);
  write_file(dir / "a.png", first);
  write_file(dir / "b.pgm", second);
  return dir.string();
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  // Decoders allocate what a header claims: keep claims the size of a camera frame or so, so the
  // fuzzer explores parsing, not the allocator.
  setenv("OPENCV_IO_MAX_IMAGE_PIXELS", "4194304", 1);
  cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  stereovp::fuzz::Bytes in(data, size);
  static const fs::path dir = stereovp::fuzz::scratch_path("source");
  std::error_code ec;
  fs::remove_all(dir, ec);
  fs::create_directories(dir);
  const std::string spec = lay_out(in, dir);
  if (spec.empty()) return 0;
  try {
    auto source = stereovp::camera::open_image_source(spec, "left");
    const cv::Size size = source->size();
    for (uint64_t n = 0; n < 3; ++n) {
      const cv::Mat& f = source->frame(n);
      if (f.empty() || f.size() != size) broken("frame " + std::to_string(n) + " is not of the source's size");
      if (f.depth() != CV_8U || (f.channels() != 1 && f.channels() != 3))
        broken("frame " + std::to_string(n) + " is not 8-bit gray or BGR: type " + std::to_string(f.type()));
    }
  } catch (const stereovp::InputError&) {
    return 0;
  } catch (const std::exception& e) {
    broken(std::string("the image source threw something other than InputError: ") + e.what());
  }
  return 0;
}
