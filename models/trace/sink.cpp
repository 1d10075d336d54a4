#include "trace/sink.h"

#include <zlib.h>

#include <charconv>
#include <cstdio>
#include <filesystem>

#include "golden/errors.h"
#include "golden/output_files.h"

namespace stereovp::trace {

namespace fs = std::filesystem;

namespace {
bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}
}  // namespace

void append_uint(std::string& s, unsigned long long v) {
  char b[24];
  const auto r = std::to_chars(b, b + sizeof b, v);
  s.append(b, r.ptr);
}

Sink::Sink(const std::string& path) : path_(path) {
  tmp_ = temporary_name(path).string();
  if (ends_with(path, ".gz")) {
    gz_ = gzopen(tmp_.c_str(), "wb1");  // level 1: several times faster than 6, files ~25 % larger
    if (!gz_) throw InputError("cannot write '" + path + "'");
  } else {
    file_ = std::fopen(tmp_.c_str(), "wb");
    if (!file_) throw InputError("cannot write '" + path + "'");
  }
  buf_.reserve(kFlushBytes + 4096);
}

Sink::~Sink() {
  if (committed_) return;
  if (gz_) gzclose(static_cast<gzFile>(gz_));
  if (file_) std::fclose(file_);
  std::error_code ec;
  fs::remove(tmp_, ec);
}

void Sink::flush() {
  if (buf_.empty()) return;
  bool ok = true;
  if (gz_) ok = gzwrite(static_cast<gzFile>(gz_), buf_.data(), static_cast<unsigned>(buf_.size())) == int(buf_.size());
  else ok = std::fwrite(buf_.data(), 1, buf_.size(), file_) == buf_.size();
  buf_.clear();
  if (!ok) throw InputError("cannot write '" + path_ + "'");
}

void Sink::commit() {
  flush();
  bool ok = true;
  if (gz_) ok = gzclose(static_cast<gzFile>(gz_)) == Z_OK;
  else ok = std::fclose(file_) == 0;
  gz_ = nullptr;
  file_ = nullptr;
  if (!ok) {
    std::error_code ec;
    fs::remove(tmp_, ec);
    throw InputError("cannot write '" + path_ + "'");
  }
  committed_ = true;
  put_in_place(tmp_, path_);
}

}  // namespace stereovp::trace
