#include "bus/router.h"

#include <stdexcept>

namespace stereovp::bus {

Router::Router(sc_core::sc_module_name name, sc_core::sc_time latency)
    : sc_module(name), target("target"), initiator("initiator"), latency_(latency) {
  target.register_b_transport(this, &Router::b_transport);
  target.register_transport_dbg(this, &Router::transport_dbg);
}

void Router::add_range(std::uint64_t base, std::uint64_t size, const std::string& name) {
  if (size == 0) throw std::logic_error("router: empty range for " + name);
  for (const Range& r : ranges_)
    if (base < r.base + r.size && r.base < base + size)
      throw std::logic_error("router: " + name + " overlaps " + r.name);
  ranges_.push_back({base, size, name});
}

int Router::decode(std::uint64_t addr) const {
  for (std::size_t i = 0; i < ranges_.size(); ++i)
    if (addr >= ranges_[i].base && addr - ranges_[i].base < ranges_[i].size) return static_cast<int>(i);
  return -1;
}

void Router::b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay) {
  ++transactions_;
  delay += latency_;
  const std::uint64_t addr = gp.get_address();
  const int i = decode(addr);
  if (i < 0) {
    ++unmapped_;
    gp.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
    return;
  }
  gp.set_address(addr - ranges_[static_cast<std::size_t>(i)].base);
  initiator[i]->b_transport(gp, delay);
  gp.set_address(addr);
}

unsigned int Router::transport_dbg(tlm::tlm_generic_payload& gp) {
  const std::uint64_t addr = gp.get_address();
  const int i = decode(addr);
  if (i < 0) return 0;
  gp.set_address(addr - ranges_[static_cast<std::size_t>(i)].base);
  const unsigned int n = initiator[i]->transport_dbg(gp);
  gp.set_address(addr);
  return n;
}

}  // namespace stereovp::bus
