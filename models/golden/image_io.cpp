#include "image_io.h"

#include <cstdio>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include <opencv2/imgcodecs.hpp>

#include "errors.h"
#include "output_files.h"

namespace stereovp::golden {

namespace fs = std::filesystem;

namespace {

void check_readable(const std::string& path, const std::string& role) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError(role + " image '" + path + "' does not exist");
  if (fs::is_directory(path, ec)) throw InputError(role + " image '" + path + "' is a directory");
  std::ifstream probe(path, std::ios::binary);
  if (!probe) throw InputError(role + " image '" + path + "' cannot be opened for reading");
}

}  // namespace

cv::Mat read_image(const std::string& path, const std::string& role) {
  check_readable(path, role);
  cv::Mat img;
  try {
    img = cv::imread(path, cv::IMREAD_ANYCOLOR);
  } catch (const cv::Exception& e) {
    throw InputError(role + " image '" + path + "' could not be decoded: " + e.err);
  }
  if (img.empty()) throw InputError(role + " image '" + path + "' is not a readable image (corrupt or unknown format)");
  if (img.depth() != CV_8U) {
    // 16-bit sources: keep the 8 MSBs, as the sensor path would.
    cv::Mat eight;
    img.convertTo(eight, CV_8U, img.depth() == CV_16U ? 1.0 / 256.0 : 1.0);
    img = eight;
  }
  return img;
}

cv::Mat read_raw_image(const std::string& path, const std::string& role) {
  check_readable(path, role);
  cv::Mat img;
  try {
    img = cv::imread(path, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception& e) {
    throw InputError(role + " '" + path + "' could not be decoded: " + e.err);
  }
  if (img.empty()) throw InputError(role + " '" + path + "' is not a readable image (corrupt or unknown format)");
  if (img.channels() != 1) throw InputError(role + " '" + path + "' must be single-channel");
  return img;
}

void check_writable(const std::string& path) {
  const fs::path p(path);
  const fs::path dir = p.has_parent_path() ? p.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw InputError("output directory '" + dir.string() + "' does not exist");
  if (fs::is_directory(p, ec)) throw InputError("output '" + path + "' is a directory");
  const fs::path probe = dir / (".stereovp-probe-" + std::to_string(::getpid()));
  {
    std::ofstream f(probe, std::ios::binary);
    if (!f) throw InputError("output '" + path + "' is not writable");
  }
  fs::remove(probe, ec);
}

void check_image_writable(const std::string& path) {
  check_writable(path);
  if (!cv::haveImageWriter(path))
    throw InputError("cannot write '" + path + "': no image encoder for extension '" +
                     fs::path(path).extension().string() + "'");
}

void write_image(const std::string& path, const cv::Mat& image) {
  check_image_writable(path);
  write_image_unchecked(path, image);
}

namespace {

// Writes the file under a temporary name (output_files.h: the extension kept, so that OpenCV picks
// the encoder) and puts it in place: no partial file is left.
template <typename Write>
void write_via_temporary(const std::string& path, Write write) {
  const fs::path tmp = temporary_name(path);
  bool ok = false;
  try {
    ok = write(tmp);
  } catch (const cv::Exception& e) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw InputError("cannot write '" + path + "': " + e.err);
  }
  if (!ok) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw InputError("cannot write '" + path + "' (unsupported extension or unwritable)");
  }
  put_in_place(tmp, path);
}

}  // namespace

void write_image_unchecked(const std::string& path, const cv::Mat& image) {
  write_via_temporary(path, [&](const fs::path& tmp) { return cv::imwrite(tmp.string(), image); });
}

std::vector<uint8_t> encode_image(const std::string& path, const cv::Mat& image) {
  std::vector<uint8_t> bytes;
  bool ok = false;
  try {
    ok = cv::imencode(fs::path(path).extension().string(), image, bytes);
  } catch (const cv::Exception& e) {
    throw InputError("cannot write '" + path + "': " + e.err);
  }
  if (!ok) throw InputError("cannot write '" + path + "' (unsupported extension or unwritable)");
  return bytes;
}

void write_encoded_unchecked(const std::string& path, const std::vector<uint8_t>& bytes) {
  write_via_temporary(path, [&](const fs::path& tmp) {
    std::ofstream f(tmp, std::ios::binary);
    f.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
    f.close();
    return bool(f);
  });
}

}  // namespace stereovp::golden
