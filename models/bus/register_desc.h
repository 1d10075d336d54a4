#pragma once
// The types of the generated register map (platform/regmap.rdl -> platform/generated/regmap_gen.h): plain constexpr
// descriptions that the models turn into Register objects (bus/register.h) and the firmware header
// and docs are generated from alongside, so the three views cannot drift apart.
#include <cstddef>
#include <cstdint>

namespace stereovp::regmap {

enum class Access { kReadWrite, kReadOnly, kWriteOnly };

struct FieldDesc {
  const char* name;
  unsigned lsb, width;
  const char* doc;
};

struct RegisterDesc {
  const char* name;
  std::uint32_t offset;  // inside the block
  std::uint32_t reset;
  std::uint32_t mask;    // implemented bits: the others read 0 and ignore writes
  Access access;
  bool is_volatile;      // changed by hardware: a reader must be synchronised to its access time
  const FieldDesc* fields;
  std::size_t num_fields;
  const char* doc;
};

struct BlockType {
  const char* name;
  const RegisterDesc* regs;
  std::size_t num_regs;
  const char* doc;
};

struct BlockInstance {
  const char* name;
  const BlockType* type;
  std::uint32_t base;
};

}  // namespace stereovp::regmap
