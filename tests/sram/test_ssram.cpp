// SSRAM TLM target: burst timing annotated on b_transport, byte enables, error responses counted,
// DMI with latency, debug transport, shadow tags.
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include <systemc>
#include <tlm>
#include <tlm_utils/simple_initiator_socket.h>

#include "golden/errors.h"
#include "sram/ssram.h"

using namespace stereovp::mem;
using namespace sc_core;

namespace {

struct Tb : sc_module {
  tlm_utils::simple_initiator_socket<Tb> sock{"sock"};
  Ssram mem{"sram", 50.0, /*shadow_tags=*/true};
  explicit Tb(sc_module_name n) : sc_module(n) { sock.bind(mem.socket); }
};

Tb& tb() {
  static Tb* t = [] {
    auto* x = new Tb("tb");
    sc_start(SC_ZERO_TIME);  // complete elaboration (port binding) once
    return x;
  }();
  return *t;
}
Ssram& sram() { return tb().mem; }

tlm::tlm_response_status access(tlm::tlm_command cmd, std::uint64_t addr, std::vector<std::uint32_t>& words,
                                sc_time& delay, SramBurstExt* ext = nullptr, std::vector<unsigned char>* be = nullptr,
                                unsigned len_override = 0) {
  tlm::tlm_generic_payload gp;
  gp.set_command(cmd);
  gp.set_address(addr);
  gp.set_data_ptr(reinterpret_cast<unsigned char*>(words.data()));
  const unsigned len = len_override ? len_override : static_cast<unsigned>(4 * words.size());
  gp.set_data_length(len);
  gp.set_streaming_width(len);
  if (be) {
    gp.set_byte_enable_ptr(be->data());
    gp.set_byte_enable_length(static_cast<unsigned>(be->size()));
  }
  if (ext) gp.set_extension(ext);
  gp.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
  tb().sock->b_transport(gp, delay);  // call the target directly through its socket interface
  if (ext) gp.clear_extension(ext);
  return gp.get_response_status();
}

TEST(Ssram, BurstTimingIsNPlus2ReadAndNPlus1Write) {
  const sc_time cyc(20, SC_NS);
  EXPECT_EQ(sram().cycle(), cyc);
  for (unsigned n : {1u, 2u, 32u, 100u}) {
    std::vector<std::uint32_t> w(n);
    for (unsigned i = 0; i < n; ++i) w[i] = 0x1000 * n + i;
    sc_time d = SC_ZERO_TIME;
    ASSERT_EQ(access(tlm::TLM_WRITE_COMMAND, 4096, w, d), tlm::TLM_OK_RESPONSE);
    EXPECT_EQ(d, cyc * static_cast<double>(n + 1)) << n;
    std::vector<std::uint32_t> r(n, 0);
    d = SC_ZERO_TIME;
    ASSERT_EQ(access(tlm::TLM_READ_COMMAND, 4096, r, d), tlm::TLM_OK_RESPONSE);
    EXPECT_EQ(d, cyc * static_cast<double>(n + 2)) << n;
    EXPECT_EQ(r, w);
  }
  // A continuation segment of an open burst costs its words only.
  SramBurstExt ext;
  ext.continues = true;
  std::vector<std::uint32_t> r(5);
  sc_time d = SC_ZERO_TIME;
  ASSERT_EQ(access(tlm::TLM_READ_COMMAND, 0, r, d, &ext), tlm::TLM_OK_RESPONSE);
  EXPECT_EQ(d, cyc * 5.0);
}

TEST(Ssram, ByteEnables) {
  std::vector<std::uint32_t> w{0x11223344};
  sc_time d;
  ASSERT_EQ(access(tlm::TLM_WRITE_COMMAND, 8, w, d), tlm::TLM_OK_RESPONSE);
  std::vector<std::uint32_t> w2{0xaabbccdd};
  std::vector<unsigned char> be{TLM_BYTE_ENABLED, TLM_BYTE_DISABLED, TLM_BYTE_DISABLED, TLM_BYTE_ENABLED};
  ASSERT_EQ(access(tlm::TLM_WRITE_COMMAND, 8, w2, d, nullptr, &be), tlm::TLM_OK_RESPONSE);
  EXPECT_EQ(sram().array().word(2), 0xaa2233ddu);
}

TEST(Ssram, ErrorsGetTheirResponseAndAreCounted) {
  const SramStats before = sram().stats();
  std::vector<std::uint32_t> w(4);
  sc_time d = SC_ZERO_TIME;
  EXPECT_EQ(access(tlm::TLM_READ_COMMAND, 2 * 1024 * 1024, w, d), tlm::TLM_ADDRESS_ERROR_RESPONSE);
  EXPECT_EQ(access(tlm::TLM_READ_COMMAND, 2 * 1024 * 1024 - 8, w, d), tlm::TLM_ADDRESS_ERROR_RESPONSE);  // runs past the end
  EXPECT_EQ(access(tlm::TLM_WRITE_COMMAND, 6, w, d), tlm::TLM_ADDRESS_ERROR_RESPONSE);                  // misaligned
  EXPECT_EQ(access(tlm::TLM_WRITE_COMMAND, 8, w, d, nullptr, nullptr, 6), tlm::TLM_ADDRESS_ERROR_RESPONSE);  // partial word
  std::vector<unsigned char> be(3, TLM_BYTE_ENABLED);
  EXPECT_EQ(access(tlm::TLM_WRITE_COMMAND, 8, w, d, nullptr, &be), tlm::TLM_BYTE_ENABLE_ERROR_RESPONSE);
  EXPECT_EQ(access(tlm::TLM_IGNORE_COMMAND, 8, w, d), tlm::TLM_COMMAND_ERROR_RESPONSE);
  EXPECT_EQ(d, SC_ZERO_TIME);  // errors take no SRAM time
  const SramStats& s = sram().stats();
  EXPECT_EQ(s.address_errors - before.address_errors, 4u);
  EXPECT_EQ(s.byte_enable_errors - before.byte_enable_errors, 1u);
  EXPECT_EQ(s.command_errors - before.command_errors, 1u);
  EXPECT_EQ(s.errors() - before.errors(), 6u);
}

TEST(Ssram, DmiAndDebugTransport) {
  tlm::tlm_generic_payload gp;
  gp.set_address(0);
  gp.set_command(tlm::TLM_READ_COMMAND);
  tlm::tlm_dmi dmi;
  ASSERT_TRUE(tb().sock->get_direct_mem_ptr(gp, dmi));
  EXPECT_TRUE(dmi.is_read_write_allowed());
  EXPECT_EQ(dmi.get_end_address(), 2u * 1024 * 1024 - 1);
  EXPECT_EQ(dmi.get_read_latency(), sc_time(20, SC_NS));
  std::uint32_t v = 0xdeadbeef;
  std::memcpy(dmi.get_dmi_ptr() + 4 * 1000, &v, 4);
  EXPECT_EQ(sram().array().word(1000), 0xdeadbeefu);
  // Debug write then read back, no time involved.
  std::vector<std::uint32_t> buf{1, 2, 3};
  tlm::tlm_generic_payload dbg;
  dbg.set_command(tlm::TLM_WRITE_COMMAND);
  dbg.set_address(4 * 2000);
  dbg.set_data_ptr(reinterpret_cast<unsigned char*>(buf.data()));
  dbg.set_data_length(12);
  EXPECT_EQ(tb().sock->transport_dbg(dbg), 12u);
  std::vector<std::uint32_t> back(3, 0);
  dbg.set_command(tlm::TLM_READ_COMMAND);
  dbg.set_data_ptr(reinterpret_cast<unsigned char*>(back.data()));
  EXPECT_EQ(tb().sock->transport_dbg(dbg), 12u);
  EXPECT_EQ(back, buf);
  // Debug access past the end is truncated.
  dbg.set_address(2u * 1024 * 1024 - 4);
  EXPECT_EQ(tb().sock->transport_dbg(dbg), 4u);
}

TEST(Ssram, ShadowTagsRecordWriterAndFrame) {
  SramBurstExt ext;
  ext.writer.port = 2;
  ext.writer.frame = 17;
  std::vector<std::uint32_t> w(3, 7);
  sc_time d;
  ASSERT_EQ(access(tlm::TLM_WRITE_COMMAND, 4 * 300, w, d, &ext), tlm::TLM_OK_RESPONSE);
  EXPECT_EQ(sram().array().tag(301).port, 2);
  EXPECT_EQ(sram().array().tag(301).frame, 17u);
  EXPECT_EQ(sram().array().tag(303).port, SramTag::kNoPort);
  SramBurstExt rext;
  std::vector<std::uint32_t> r(4);
  ASSERT_EQ(access(tlm::TLM_READ_COMMAND, 4 * 300, r, d, &rext), tlm::TLM_OK_RESPONSE);
  ASSERT_EQ(rext.tags.size(), 4u);
  EXPECT_EQ(rext.tags[0].frame, 17u);
  EXPECT_EQ(rext.tags[3].port, SramTag::kNoPort);
}

TEST(Ssram, BadClockIsInputError) {
  EXPECT_THROW(Ssram::check_clock(0.0), stereovp::InputError);
  EXPECT_THROW(Ssram::check_clock(-5), stereovp::InputError);
  EXPECT_NO_THROW(Ssram::check_clock(50));
}

}  // namespace
