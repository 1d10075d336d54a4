#include "sram/ssram.h"

#include <algorithm>
#include <cstring>

#include "golden/errors.h"

namespace stereovp::mem {

void Ssram::check_clock(double clock_mhz) {
  if (!(clock_mhz > 0.0) || clock_mhz > 1000.0)
    throw InputError("ssram: clock " + std::to_string(clock_mhz) + " MHz out of range (0, 1000]");
}

Ssram::Ssram(sc_core::sc_module_name name, double clock_mhz, bool shadow_tags)
    : sc_module(name), socket("socket"), mem_(shadow_tags) {
  check_clock(clock_mhz);
  clk_ = Clock::mhz(clock_mhz);
  cycle_ = sc_core::sc_time(static_cast<double>(kPsPerSecond) / static_cast<double>(clk_.hz), sc_core::SC_PS);
  socket.register_b_transport(this, &Ssram::b_transport);
  socket.register_get_direct_mem_ptr(this, &Ssram::get_direct_mem_ptr);
  socket.register_transport_dbg(this, &Ssram::transport_dbg);
}

bool Ssram::check(tlm::tlm_generic_payload& gp, bool count) {
  const std::uint64_t a = gp.get_address();
  const unsigned len = gp.get_data_length();
  if (gp.get_command() == tlm::TLM_IGNORE_COMMAND) {
    gp.set_response_status(tlm::TLM_COMMAND_ERROR_RESPONSE);
    if (count) ++stats_.command_errors;
    return false;
  }
  if (a % 4 != 0 || len == 0 || len % 4 != 0 || a >= SramArray::kBytes || len > SramArray::kBytes - a) {
    gp.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
    if (count) ++stats_.address_errors;
    return false;
  }
  if (gp.get_streaming_width() != 0 && gp.get_streaming_width() < len) {
    gp.set_response_status(tlm::TLM_BURST_ERROR_RESPONSE);
    if (count) ++stats_.burst_errors;
    return false;
  }
  if (gp.get_byte_enable_ptr() && (gp.get_byte_enable_length() == 0 || gp.get_byte_enable_length() % 4 != 0)) {
    gp.set_response_status(tlm::TLM_BYTE_ENABLE_ERROR_RESPONSE);
    if (count) ++stats_.byte_enable_errors;
    return false;
  }
  return true;
}

void Ssram::b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay) {
  if (!check(gp, true)) return;
  const std::uint32_t w0 = static_cast<std::uint32_t>(gp.get_address() / 4);
  const unsigned n = gp.get_data_length() / 4;
  SramBurstExt* ext = nullptr;
  gp.get_extension(ext);
  const bool cont = ext && ext->continues;
  std::uint8_t* p = gp.get_data_ptr();
  const unsigned char* be = gp.get_byte_enable_ptr();
  const unsigned bel = gp.get_byte_enable_length();
  std::uint64_t cycles;
  if (gp.is_read()) {
    const std::uint8_t* src = mem_.bytes() + 4ull * w0;
    if (!be) std::memcpy(p, src, 4ull * n);
    else  // disabled byte lanes are left untouched in the initiator's buffer
      for (unsigned i = 0; i < 4 * n; ++i)
        if (be[i % bel] == TLM_BYTE_ENABLED) p[i] = src[i];
    if (bus_mask_)
      for (unsigned i = 0; i < n; ++i) {
        std::uint32_t v;
        std::memcpy(&v, p + 4 * i, 4);
        v = (v & ~bus_mask_) | bus_value_;
        std::memcpy(p + 4 * i, &v, 4);
      }
    if (ext && mem_.has_tags()) {
      ext->tags.resize(n);
      for (unsigned i = 0; i < n; ++i) ext->tags[i] = mem_.tag(w0 + i);
    }
    cycles = SramArray::read_cycles(n, cont);
    stats_.reads += n;
    stats_.read_bursts += cont ? 0 : 1;
  } else {
    for (unsigned i = 0; i < n; ++i) {
      std::uint32_t v;
      std::memcpy(&v, p + 4 * i, 4);
      if (bus_mask_) v = (v & ~bus_mask_) | bus_value_;
      std::uint8_t bm = 0xf;
      if (be) {
        bm = 0;
        for (int b = 0; b < 4; ++b)
          if (be[(4 * i + b) % bel] == TLM_BYTE_ENABLED) bm |= 1u << b;
      }
      mem_.write(w0 + i, v, bm);
      if (ext) mem_.set_tag(w0 + i, ext->writer);
    }
    if (!stuck_.empty()) apply_stuck(w0, n);
    cycles = SramArray::write_cycles(n, cont);
    stats_.writes += n;
    stats_.write_bursts += cont ? 0 : 1;
  }
  stats_.busy_cycles += cycles;
  delay += cycle_ * static_cast<double>(cycles);
  gp.set_dmi_allowed(!dmi_denied_);
  gp.set_response_status(tlm::TLM_OK_RESPONSE);
}

void Ssram::add_stuck(std::uint32_t first, std::uint32_t words, std::uint32_t mask, std::uint32_t value) {
  stuck_.push_back({first, first + words, mask, value & mask});
  apply_stuck(first, words);
}

void Ssram::apply_stuck(std::uint32_t w0, unsigned n) {
  for (const Stuck& s : stuck_)
    for (std::uint32_t a = std::max(w0, s.first); a < std::min(w0 + n, s.end); ++a)
      mem_.word(a) = (mem_.word(a) & ~s.mask) | s.value;
}

bool Ssram::get_direct_mem_ptr(tlm::tlm_generic_payload& gp, tlm::tlm_dmi& dmi) {
  (void)gp;
  if (dmi_denied_) return false;
  dmi.set_dmi_ptr(mem_.bytes());
  dmi.set_start_address(0);
  dmi.set_end_address(SramArray::kBytes - 1);
  dmi.allow_read_write();
  dmi.set_read_latency(cycle_);   // per word; + 2 cycles pipeline set-up per burst
  dmi.set_write_latency(cycle_);  // per word; + 1 cycle pre-write per burst
  return true;
}

unsigned int Ssram::transport_dbg(tlm::tlm_generic_payload& gp) {
  const std::uint64_t a = gp.get_address();
  unsigned len = gp.get_data_length();
  if (a >= SramArray::kBytes) return 0;
  if (len > SramArray::kBytes - a) len = static_cast<unsigned>(SramArray::kBytes - a);
  if (gp.is_read()) std::memcpy(gp.get_data_ptr(), mem_.bytes() + a, len);
  else if (gp.is_write()) {
    std::memcpy(mem_.bytes() + a, gp.get_data_ptr(), len);
    if (!stuck_.empty()) apply_stuck(std::uint32_t(a / 4), (len + 3 + a % 4) / 4);
  } else return 0;
  return len;
}

}  // namespace stereovp::mem
