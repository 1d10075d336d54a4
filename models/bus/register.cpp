#include "bus/register.h"

#include <cstdio>
#include <stdexcept>

namespace stereovp::bus {

bool Register::bus_write(std::uint32_t v, ps_t t) {
  const std::uint32_t old = value_;
  v &= desc_.mask;
  if (desc_.access == regmap::Access::kReadWrite) value_ = v;
  if (write_ && !write_(v, old, t)) {
    value_ = old;
    return false;
  }
  return true;
}

RegisterBlock::RegisterBlock(sc_core::sc_module_name name, const regmap::BlockType& type, sc_core::sc_time latency)
    : sc_module(name), socket("socket"), type_(type), latency_(latency) {
  socket.register_b_transport(this, &RegisterBlock::b_transport);
  socket.register_transport_dbg(this, &RegisterBlock::transport_dbg);
  std::uint32_t top = 0;
  for (std::size_t i = 0; i < type.num_regs; ++i) top = std::max(top, type.regs[i].offset);
  by_word_.assign(top / 4 + 1, -1);
  for (std::size_t i = 0; i < type.num_regs; ++i) {
    regs_.push_back(std::make_unique<Register>(type.regs[i]));
    by_word_[type.regs[i].offset / 4] = static_cast<int>(i);
  }
}

Register& RegisterBlock::reg(const std::string& name) {
  for (auto& r : regs_)
    if (name == r->desc().name) return *r;
  throw std::logic_error(std::string(this->name()) + ": the register map has no register " + name + " in a " +
                         type_.name + " block");
}

Register* RegisterBlock::at_offset(std::uint32_t offset) {
  if (offset % 4 || offset / 4 >= by_word_.size() || by_word_[offset / 4] < 0) return nullptr;
  return regs_[static_cast<std::size_t>(by_word_[offset / 4])].get();
}

void RegisterBlock::error(tlm::tlm_generic_payload& gp, tlm::tlm_response_status s, std::uint64_t& counter,
                          const std::string& why) {
  ++counter;
  gp.set_response_status(s);
  if (on_error) {
    char a[16];
    std::snprintf(a, sizeof a, "0x%03llX", static_cast<unsigned long long>(gp.get_address()));
    on_error(std::string(gp.is_read() ? "read" : "write") + " at offset " + a + ": " + why);
  }
}

void RegisterBlock::b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay) {
  const ps_t t = static_cast<ps_t>((sc_core::sc_time_stamp() + delay).value());
  delay += latency_;
  const std::uint64_t addr = gp.get_address();
  if (gp.get_data_length() != 4 || gp.get_streaming_width() < 4)
    return error(gp, tlm::TLM_BURST_ERROR_RESPONSE, stats_.burst_errors, "not one 32-bit word");
  if (addr % 4) return error(gp, tlm::TLM_ADDRESS_ERROR_RESPONSE, stats_.address_errors, "misaligned");
  if (const unsigned char* be = gp.get_byte_enable_ptr()) {
    const unsigned n = gp.get_byte_enable_length();
    for (unsigned i = 0; i < 4; ++i)
      if (n == 0 || be[i % n] != TLM_BYTE_ENABLED)
        return error(gp, tlm::TLM_BYTE_ENABLE_ERROR_RESPONSE, stats_.byte_enable_errors, "partial byte enables");
  }
  Register* r = addr < 0x100000000ull ? at_offset(static_cast<std::uint32_t>(addr)) : nullptr;
  if (!r) return error(gp, tlm::TLM_ADDRESS_ERROR_RESPONSE, stats_.address_errors, "no register there");
  const regmap::Access acc = r->desc().access;
  std::uint32_t v = 0;
  if (gp.is_read()) {
    if (acc == regmap::Access::kWriteOnly)
      return error(gp, tlm::TLM_COMMAND_ERROR_RESPONSE, stats_.command_errors, r->name() + " is write-only");
    v = r->bus_read(t);
    std::memcpy(gp.get_data_ptr(), &v, 4);
    ++stats_.reads;
  } else if (gp.is_write()) {
    if (acc == regmap::Access::kReadOnly)
      return error(gp, tlm::TLM_COMMAND_ERROR_RESPONSE, stats_.command_errors, r->name() + " is read-only");
    std::memcpy(&v, gp.get_data_ptr(), 4);
    if (!r->bus_write(v, t)) return error(gp, tlm::TLM_GENERIC_ERROR_RESPONSE, stats_.refused_writes, r->name() + " refuses the value");
    ++stats_.writes;
  } else {
    return error(gp, tlm::TLM_COMMAND_ERROR_RESPONSE, stats_.command_errors, "neither read nor write");
  }
  gp.set_response_status(tlm::TLM_OK_RESPONSE);
}

// Debug access (tests, tools): reads and writes the stored values, no callbacks, no time.
unsigned int RegisterBlock::transport_dbg(tlm::tlm_generic_payload& gp) {
  const std::uint64_t addr = gp.get_address();
  Register* r = gp.get_data_length() == 4 && addr < 0x100000000ull ? at_offset(static_cast<std::uint32_t>(addr)) : nullptr;
  if (!r) return 0;
  std::uint32_t v = r->value();
  if (gp.is_read()) std::memcpy(gp.get_data_ptr(), &v, 4);
  else if (gp.is_write()) {
    std::memcpy(&v, gp.get_data_ptr(), 4);
    r->set(v);
  }
  return 4;
}

}  // namespace stereovp::bus
