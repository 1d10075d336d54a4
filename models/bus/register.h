#pragma once
// Memory-mapped registers as objects (the VCML style): each Register carries its generated
// description (name, offset, width mask, reset value, access rights) and optional read/write
// callbacks; a RegisterBlock is the TLM-2.0 target of one block of the register map. The block
// answers every access the firmware can get wrong with an error response instead of guessing:
//   unmapped offset or misaligned address    -> TLM_ADDRESS_ERROR_RESPONSE
//   length other than one 32-bit word        -> TLM_BURST_ERROR_RESPONSE
//   partial byte enables                     -> TLM_BYTE_ENABLE_ERROR_RESPONSE
//   read of write-only / write to read-only  -> TLM_COMMAND_ERROR_RESPONSE
//   value a write callback refuses           -> TLM_GENERIC_ERROR_RESPONSE
// Callbacks get the access time (SystemC time plus the initiator's annotated delay), so models
// that run ahead of or behind SystemC time can answer for the right instant.
#include <cstdint>
#include <cstring>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <systemc>
#include <tlm>
#include <tlm_utils/simple_target_socket.h>

#include "bus/register_desc.h"
#include "time/time.h"

namespace stereovp::bus {

using timing::ps_t;

class Register {
 public:
  explicit Register(const regmap::RegisterDesc& d) : desc_(d), value_(d.reset & d.mask) {}

  // Value a read returns at time t (default: the stored value).
  using ReadFn = std::function<std::uint32_t(ps_t t)>;
  // Called on a write at time t with the masked new value and the old stored value; return false
  // to refuse it (error response, the stored value is restored). For read/write registers the
  // stored value is the new one when the callback runs.
  using WriteFn = std::function<bool(std::uint32_t value, std::uint32_t old, ps_t t)>;
  Register& on_read(ReadFn f) { read_ = std::move(f); return *this; }
  Register& on_write(WriteFn f) { write_ = std::move(f); return *this; }

  const regmap::RegisterDesc& desc() const { return desc_; }
  std::string name() const { return desc_.name; }
  std::uint32_t value() const { return value_; }        // stored value (no callback)
  void set(std::uint32_t v) { value_ = v & desc_.mask; }  // hardware-side update
  void reset() { value_ = desc_.reset & desc_.mask; }
  // Field helpers by generated mask.
  std::uint32_t field(std::uint32_t mask) const { return (value_ & mask) >> shift(mask); }
  static unsigned shift(std::uint32_t mask) {
    unsigned s = 0;
    while (mask && !(mask & 1u)) { mask >>= 1; ++s; }
    return s;
  }

  // The bus-side operations (RegisterBlock calls these after the access-right checks).
  std::uint32_t bus_read(ps_t t) const { return (read_ ? read_(t) : value_) & desc_.mask; }
  bool bus_write(std::uint32_t v, ps_t t);

 private:
  const regmap::RegisterDesc& desc_;
  std::uint32_t value_;
  ReadFn read_;
  WriteFn write_;
};

struct BlockStats {
  std::uint64_t reads = 0, writes = 0;
  std::uint64_t address_errors = 0, command_errors = 0, burst_errors = 0, byte_enable_errors = 0, refused_writes = 0;
  std::uint64_t errors() const {
    return address_errors + command_errors + burst_errors + byte_enable_errors + refused_writes;
  }
};

class RegisterBlock : public sc_core::sc_module {
 public:
  tlm_utils::simple_target_socket<RegisterBlock> socket;

  // One Register per entry of the generated block type; `latency` is added to every access.
  RegisterBlock(sc_core::sc_module_name name, const regmap::BlockType& type,
                sc_core::sc_time latency = sc_core::sc_time(20, sc_core::SC_NS));

  // The register named `name` in the register map (std::logic_error if the map has none: a model
  // binding a callback to a register the map lacks is a build error, caught at elaboration).
  Register& reg(const std::string& name);
  const Register& reg(const std::string& name) const { return const_cast<RegisterBlock*>(this)->reg(name); }
  Register* at_offset(std::uint32_t offset);
  const std::vector<std::unique_ptr<Register>>& registers() const { return regs_; }
  const regmap::BlockType& type() const { return type_; }
  const BlockStats& stats() const { return stats_; }
  void set_latency(sc_core::sc_time t) { latency_ = t; }
  // Observer of refused accesses (the board logs them); gets a one-line description.
  std::function<void(const std::string&)> on_error;
  sc_core::sc_time latency() const { return latency_; }

 private:
  void b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay);
  unsigned int transport_dbg(tlm::tlm_generic_payload& gp);
  void error(tlm::tlm_generic_payload& gp, tlm::tlm_response_status s, std::uint64_t& counter, const std::string& why);

  const regmap::BlockType& type_;
  std::vector<std::unique_ptr<Register>> regs_;
  std::vector<int> by_word_;  // offset / 4 -> index into regs_, -1 unmapped
  sc_core::sc_time latency_;
  BlockStats stats_;
};

}  // namespace stereovp::bus
