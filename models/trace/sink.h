#pragma once
// A buffered output file for the writers: plain, or gzip through zlib when the name ends in
// ".gz"; written under a temporary name beside the target and put in place by commit()
// (golden/output_files.h), so a failed or abandoned write leaves nothing behind.
#include <cstdio>
#include <string>

namespace stereovp::trace {

class Sink {
 public:
  explicit Sink(const std::string& path);  // InputError if the file cannot be created
  ~Sink();                                 // removes the temporary file unless committed
  Sink(const Sink&) = delete;
  Sink& operator=(const Sink&) = delete;

  std::string& buffer() { return buf_; }  // append here; flushed as it grows
  void maybe_flush() {
    if (buf_.size() >= kFlushBytes) flush();
  }
  void commit();  // flush, close and put in place as the target (InputError on a write error)

 private:
  static constexpr std::size_t kFlushBytes = 1u << 20;
  void flush();
  std::string path_, tmp_;
  std::string buf_;
  void* gz_ = nullptr;        // gzFile
  std::FILE* file_ = nullptr;
  bool committed_ = false;
};

// Appends the decimal digits of v.
void append_uint(std::string& s, unsigned long long v);

}  // namespace stereovp::trace
