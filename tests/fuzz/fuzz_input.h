#pragma once
// What every fuzz target shares: the libFuzzer entry point's signature, a byte reader over the
// input (FuzzedDataProvider is clang-only, and the replay build is GCC), and the one way a target
// reports a broken property -- abort(), which libFuzzer and the replay driver both see as a crash.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <algorithm>
#include <cstring>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace stereovp::fuzz {

// A property of the code under test does not hold for this input.
[[noreturn]] inline void broken(const std::string& what) {
  std::fprintf(stderr, "fuzz: property broken: %s\n", what.c_str());
  std::abort();
}

// Reads the input front to back; past the end every read returns 0 (an input of any length is
// a valid program of operations).
class Bytes {
 public:
  Bytes(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  bool empty() const { return pos_ >= size_; }
  std::uint8_t u8() { return pos_ < size_ ? data_[pos_++] : 0; }
  std::uint32_t u32() {
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v = v << 8 | u8();
    return v;
  }
  // Everything not read yet.
  std::string rest() {
    std::string s(reinterpret_cast<const char*>(data_) + pos_, size_ - std::min(pos_, size_));
    pos_ = size_;
    return s;
  }

 private:
  const std::uint8_t* data_;
  std::size_t size_, pos_ = 0;
};

// A scratch file or folder for a target that must hand a path to the code under test: one per
// process (libFuzzer's workers are processes), removed at exit.
std::string scratch_path(const std::string& name);

}  // namespace stereovp::fuzz
