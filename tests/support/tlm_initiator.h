#pragma once
// A TLM-2.0 initiator for register-block tests: one-word reads and writes by address, at an
// access time given as the annotated delay (a block answers for SystemC time + delay, so a test
// can walk through simulated time without running the kernel), returning the response status.
// Bind its socket to a block's target socket or to a router, then end elaboration
// (sc_start(SC_ZERO_TIME)) before the first access.
#include <cstdint>
#include <cstring>

#include <systemc>
#include <tlm>
#include <tlm_utils/simple_initiator_socket.h>

namespace stereovp::testing {

struct TlmInitiator : sc_core::sc_module {
  tlm_utils::simple_initiator_socket<TlmInitiator> socket{"socket"};
  explicit TlmInitiator(sc_core::sc_module_name n) : sc_module(n) {}

  // len bytes (4 = one word); be: byte enables (4 entries) or none; at_ps: access time after
  // SystemC time; delay_out: the annotated delay after the access.
  tlm::tlm_response_status access(tlm::tlm_command cmd, uint64_t addr, uint32_t* v, unsigned len = 4,
                                  sc_core::sc_time* delay_out = nullptr, const unsigned char* be = nullptr,
                                  uint64_t at_ps = 0) {
    tlm::tlm_generic_payload gp;
    unsigned char buf[8] = {};
    if (cmd == tlm::TLM_WRITE_COMMAND) std::memcpy(buf, v, 4);
    gp.set_command(cmd);
    gp.set_address(addr);
    gp.set_data_ptr(buf);
    gp.set_data_length(len);
    gp.set_streaming_width(len);
    if (be) {
      gp.set_byte_enable_ptr(const_cast<unsigned char*>(be));
      gp.set_byte_enable_length(4);
    }
    gp.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
    sc_core::sc_time d(static_cast<double>(at_ps), sc_core::SC_PS);
    socket->b_transport(gp, d);
    if (delay_out) *delay_out = d;
    if (cmd == tlm::TLM_READ_COMMAND && gp.is_response_ok()) std::memcpy(v, buf, 4);
    return gp.get_response_status();
  }
  tlm::tlm_response_status rd(uint64_t a, uint32_t* v, uint64_t at_ps = 0) {
    return access(tlm::TLM_READ_COMMAND, a, v, 4, nullptr, nullptr, at_ps);
  }
  tlm::tlm_response_status wr(uint64_t a, uint32_t v, uint64_t at_ps = 0) {
    return access(tlm::TLM_WRITE_COMMAND, a, &v, 4, nullptr, nullptr, at_ps);
  }
  // The value read at `a` (0xBAD0BAD0 when the access fails: the caller checks the status
  // separately where it matters).
  uint32_t read(uint64_t a, uint64_t at_ps = 0) {
    uint32_t v = 0;
    return rd(a, &v, at_ps) == tlm::TLM_OK_RESPONSE ? v : 0xBAD0BAD0u;
  }
};

// SystemC elaborates once per process: make() builds every module of the test file (kept for the
// process's life: the kernel holds pointers into them), then elaboration ends; every call returns
// that one instance.
template <typename T, typename Make>
T& elaborate_once(Make make) {
  static T* t = [&] {
    T* x = make();
    sc_core::sc_start(sc_core::SC_ZERO_TIME);
    return x;
  }();
  return *t;
}

constexpr uint64_t us(double x) { return static_cast<uint64_t>(x * 1e6); }  // microseconds in ps

}  // namespace stereovp::testing
