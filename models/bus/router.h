#pragma once
// The MMIO interconnect: one target socket for the CPU side, one initiator socket per mapped
// block. The router decodes the bus address, forwards the transaction with the address made
// relative to the block, restores it afterwards (the initiator's payload is its own), and adds
// its decode latency. An address no block claims ends with TLM_ADDRESS_ERROR_RESPONSE.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <systemc>
#include <tlm>
#include <tlm_utils/multi_passthrough_initiator_socket.h>
#include <tlm_utils/simple_target_socket.h>

namespace stereovp::bus {

class Router : public sc_core::sc_module {
 public:
  tlm_utils::simple_target_socket<Router> target;
  tlm_utils::multi_passthrough_initiator_socket<Router> initiator;

  explicit Router(sc_core::sc_module_name name, sc_core::sc_time latency = sc_core::sc_time(20, sc_core::SC_NS));

  // Binds `socket` to the next initiator index and maps [base, base + size) onto it.
  // Overlapping ranges are a std::logic_error (a wiring bug, found at elaboration).
  template <typename Socket>
  void map(Socket& socket, std::uint64_t base, std::uint64_t size, const std::string& name) {
    add_range(base, size, name);
    initiator.bind(socket);
  }

  struct Range {
    std::uint64_t base, size;
    std::string name;
  };
  const std::vector<Range>& ranges() const { return ranges_; }
  std::uint64_t unmapped() const { return unmapped_; }
  std::uint64_t transactions() const { return transactions_; }
  // Index of the range holding addr, -1 if none.
  int decode(std::uint64_t addr) const;

 private:
  void add_range(std::uint64_t base, std::uint64_t size, const std::string& name);
  void b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay);
  unsigned int transport_dbg(tlm::tlm_generic_payload& gp);

  std::vector<Range> ranges_;
  sc_core::sc_time latency_;
  std::uint64_t unmapped_ = 0, transactions_ = 0;
};

}  // namespace stereovp::bus
