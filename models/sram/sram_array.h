#pragma once
// The DE2-70 synchronous SRAM (ISSI IS61LPS51236A, pipelined, 512K x 32) as plain C++: storage,
// byte enables, optional shadow tags and the burst timing the thesis' controller sees (§3.1.3):
// a read burst of n consecutive accesses takes n+2 cycles (two-cycle pipeline), a write burst n+1
// (including the pre-write handshake state). The TLM-2.0 target (ssram.h) wraps this.
#include <cstdint>
#include <string>
#include <vector>

namespace stereovp::mem {

struct SramTag {
  static constexpr std::uint8_t kNoPort = 0xff;
  std::uint8_t port = kNoPort;   // controller write port that last wrote the word (kNoPort: never/back door)
  std::uint32_t frame = 0;       // that port's frame number at the time
};

class SramArray {
 public:
  static constexpr std::uint32_t kWords = 512 * 1024;  // 19-bit word address
  static constexpr std::uint32_t kBytes = kWords * 4;

  explicit SramArray(bool shadow_tags = false) : data_(kWords, 0), tags_(shadow_tags ? kWords : 0) {}

  // Cycles of a burst of n accesses; a burst continuing an open one (same pipeline, e.g. the next
  // address segment of a controller burst) costs only its n words.
  static std::uint64_t read_cycles(std::uint64_t n, bool continues = false) { return n + (continues ? 0 : 2); }
  static std::uint64_t write_cycles(std::uint64_t n, bool continues = false) { return n + (continues ? 0 : 1); }

  std::uint32_t& word(std::uint32_t a) { return data_[a]; }
  std::uint32_t word(std::uint32_t a) const { return data_[a]; }
  // Write with byte enables (bit i of be enables byte i, little endian within the word).
  void write(std::uint32_t a, std::uint32_t v, std::uint8_t be = 0xf) {
    std::uint32_t m = 0;
    for (int b = 0; b < 4; ++b)
      if (be & (1u << b)) m |= 0xffu << (8 * b);
    data_[a] = (data_[a] & ~m) | (v & m);
  }
  bool has_tags() const { return !tags_.empty(); }
  void set_tag(std::uint32_t a, SramTag t) {
    if (!tags_.empty()) tags_[a] = t;
  }
  SramTag tag(std::uint32_t a) const { return tags_.empty() ? SramTag{} : tags_[a]; }
  std::uint8_t* bytes() { return reinterpret_cast<std::uint8_t*>(data_.data()); }

 private:
  std::vector<std::uint32_t> data_;
  std::vector<SramTag> tags_;
};

}  // namespace stereovp::mem
