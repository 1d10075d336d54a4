// Register blocks through the MMIO router (models/bus): random sequences of bus accesses --
// any address in and around the window, reads, writes and other commands, lengths, streaming
// widths, byte enables, data and access times -- and interrupt events, on the board's memory map
// (platform/generated/regmap_gen.h kBlocks). The interrupt controller and both I2C masters are
// the real models (the masters drive a D5M slave each on their own bus); the other blocks are the
// register map's blocks without their models' callbacks, which the board tests cover.
// Properties: no access crashes; every access completes with a response the register map
// documents (never TLM_INCOMPLETE_RESPONSE); every error response is counted exactly once -- by
// the router (unmapped) or by the block that refused it -- and every OK one as a block's read or
// write; a block without callbacks reads back what was written, masked to the implemented bits.
//
// SystemC elaborates once per process, so the modules live across inputs: each input starts
// from the reset values, at an access time after everything earlier inputs did.
#include <array>
#include <memory>
#include <string>
#include <vector>

#include <systemc>
#include <tlm>
#include <tlm_utils/simple_initiator_socket.h>

#include "bus/register.h"
#include "bus/router.h"
#include "camera/d5m_registers.h"
#include "fuzz_input.h"
#include "i2c/d5m_i2c_slave.h"
#include "i2c/i2c_bus.h"
#include "i2c/i2c_master.h"
#include "i2c/i2c_regs.h"
#include "irq/irq_controller.h"
#include "regmap_gen.h"

namespace {

using stereovp::fuzz::broken;
namespace rm = stereovp::regmap;
namespace bus = stereovp::bus;
namespace i2c = stereovp::i2c;

struct Cpu : sc_core::sc_module {
  tlm_utils::simple_initiator_socket<Cpu> socket{"socket"};
  explicit Cpu(sc_core::sc_module_name n) : sc_module(n) {}
};

// One camera's configuration path: master core, bus and sensor.
struct I2cSide {
  stereovp::camera::D5mRegisters regs;
  i2c::D5mI2cSlave slave{regs};
  i2c::I2cBus wire;
  i2c::I2cMasterCore core{wire, 50e6};
  i2c::I2cRegs block;
  explicit I2cSide(const char* name) : block(name, core) { wire.attach(&slave); }
};

struct Board {
  Cpu cpu{"cpu"};
  bus::Router router{"router"};
  stereovp::irq::IrqController irq{"irq"};
  I2cSide i2c_left{"i2c_left"}, i2c_right{"i2c_right"};
  std::vector<std::unique_ptr<bus::RegisterBlock>> plain;  // blocks without model callbacks
  std::vector<bus::RegisterBlock*> blocks;                 // every mapped block, in kBlocks order

  Board() {
    cpu.socket.bind(router.target);
    for (const rm::BlockInstance& b : rm::kBlocks) {
      bus::RegisterBlock* block;
      const std::string name = b.name;
      if (name == "irq") block = &irq.block();
      else if (name == "i2c_left") block = &i2c_left.block.block();
      else if (name == "i2c_right") block = &i2c_right.block.block();
      else block = plain.emplace_back(std::make_unique<bus::RegisterBlock>(b.name, *b.type)).get();
      router.map(block->socket, b.base, rm::kBlockSize, b.name);
      blocks.push_back(block);
    }
  }
  bool is_plain(const bus::RegisterBlock* b) const {
    for (const auto& p : plain) if (p.get() == b) return true;
    return false;
  }
};

Board& board() {
  static Board* b = [] {
    auto* x = new Board;
    sc_core::sc_start(sc_core::SC_ZERO_TIME);  // ends elaboration: binds the router's multi-socket
    return x;
  }();
  return *b;
}

struct Totals {
  std::uint64_t ok = 0, errors = 0;
};
Totals counted(const Board& b) {
  Totals t{0, b.router.unmapped()};
  for (const bus::RegisterBlock* blk : b.blocks) {
    t.ok += blk->stats().reads + blk->stats().writes;
    t.errors += blk->stats().errors();
  }
  return t;
}

bool documented(tlm::tlm_response_status s) {
  return s == tlm::TLM_OK_RESPONSE || s == tlm::TLM_ADDRESS_ERROR_RESPONSE || s == tlm::TLM_BURST_ERROR_RESPONSE ||
         s == tlm::TLM_BYTE_ENABLE_ERROR_RESPONSE || s == tlm::TLM_COMMAND_ERROR_RESPONSE ||
         s == tlm::TLM_GENERIC_ERROR_RESPONSE;
}

// Where an access goes: mostly a register of a mapped block, sometimes anywhere.
std::uint64_t pick_address(stereovp::fuzz::Bytes& in, const Board& b) {
  const std::uint8_t sel = in.u8();
  if (sel < 16) return sel < 8 ? in.u32() : std::uint64_t(in.u32()) << 32 | in.u32();
  const rm::BlockInstance& inst = rm::kBlocks[sel % std::size(rm::kBlocks)];
  const bus::RegisterBlock& blk = *b.blocks[sel % std::size(rm::kBlocks)];
  const std::uint8_t r = in.u8();
  if (r >= 0xF0) return inst.base + in.u8() * 4u + (r & 3u);  // any word, or misaligned
  return inst.base + blk.type().regs[r % blk.type().num_regs].offset;
}

struct Access {
  std::uint64_t addr = 0;
  tlm::tlm_command cmd = tlm::TLM_IGNORE_COMMAND;
  std::uint32_t value = 0;
  tlm::tlm_response_status status = tlm::TLM_INCOMPLETE_RESPONSE;
};

// One bus access as the input describes it (op: command, odd lengths, byte enables), at time t.
Access issue(Board& b, stereovp::fuzz::Bytes& in, std::uint8_t op, stereovp::timing::ps_t t) {
  Access a;
  a.addr = pick_address(in, b);
  a.cmd = op % 8 == 7 ? tlm::TLM_IGNORE_COMMAND : op & 1 ? tlm::TLM_WRITE_COMMAND : tlm::TLM_READ_COMMAND;
  unsigned len = 4, width = 4;
  if ((op & 0x30) == 0x30) {
    len = in.u8() % 9;
    width = in.u8() % 9;
  }
  std::array<unsigned char, 8> buf{};
  a.value = in.u32();
  std::memcpy(buf.data(), &a.value, 4);
  std::array<unsigned char, 4> be{TLM_BYTE_ENABLED, TLM_BYTE_ENABLED, TLM_BYTE_ENABLED, TLM_BYTE_ENABLED};
  const bool with_be = op & 0x40;
  unsigned be_len = 4;
  if (with_be && (op & 0x80)) {
    for (auto& e : be) e = in.u8() & 1 ? TLM_BYTE_ENABLED : TLM_BYTE_DISABLED;
    be_len = in.u8() % 5;
  }
  tlm::tlm_generic_payload gp;
  gp.set_command(a.cmd);
  gp.set_address(a.addr);
  gp.set_data_ptr(buf.data());
  gp.set_data_length(len);
  gp.set_streaming_width(width);
  if (with_be) {
    gp.set_byte_enable_ptr(be.data());
    gp.set_byte_enable_length(be_len);
  }
  gp.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
  sc_core::sc_time delay(double(t), sc_core::SC_PS);
  b.cpu.socket->b_transport(gp, delay);
  a.status = gp.get_response_status();
  if (!documented(a.status)) broken("access at " + std::to_string(a.addr) + " ended with " + gp.get_response_string());
  if (gp.get_address() != a.addr) broken("the router did not restore the initiator's address");
  return a;
}

// A plain block's register reads back the written value, masked.
void check_plain_write(const Board& b, const Access& a) {
  const int i = b.router.decode(a.addr);
  if (a.status != tlm::TLM_OK_RESPONSE || a.cmd != tlm::TLM_WRITE_COMMAND || i < 0) return;
  bus::RegisterBlock* blk = b.blocks[std::size_t(i)];
  if (!b.is_plain(blk)) return;
  const bus::Register* r = blk->at_offset(std::uint32_t(a.addr - rm::kBlocks[i].base));
  if (r->desc().access == rm::Access::kReadWrite && r->value() != (a.value & r->desc().mask))
    broken(r->name() + " holds " + std::to_string(r->value()) + " after a write of " + std::to_string(a.value));
}

}  // namespace

// libsystemc.so's main() calls sc_main; this program's main is libFuzzer's (or the replay
// driver's), which elaborates through board() instead, so SystemC's main and sc_main never run.
extern "C" int sc_main(int, char**) { return 0; }

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Board& b = board();
  static stereovp::timing::ps_t epoch = 0;  // past every access time of the earlier inputs
  for (const auto& p : b.plain) for (const auto& r : p->registers()) r->reset();
  b.i2c_left.core.reset();
  b.i2c_right.core.reset();
  stereovp::fuzz::Bytes in(data, size);
  const Totals before = counted(b);
  Totals seen;
  stereovp::timing::ps_t t = epoch;
  while (!in.empty()) {
    const std::uint8_t op = in.u8();
    t += std::uint64_t(in.u8()) * 100000;  // up to 25.5 us between accesses
    if (op >= 0xF0) {  // an interrupt source fires, now or a little ahead
      b.irq.raise(op & 0x0F ? in.u8() % stereovp::irq::kLines : 0, t + in.u8() * 1000000ull);
      continue;
    }
    const Access a = issue(b, in, op, t);
    a.status == tlm::TLM_OK_RESPONSE ? ++seen.ok : ++seen.errors;
    check_plain_write(b, a);
    const Totals now = counted(b);
    if (now.ok - before.ok != seen.ok || now.errors - before.errors != seen.errors)
      broken("responses and the blocks' and router's counters disagree after an access at " + std::to_string(a.addr));
  }
  epoch = t + 1000000000ull;  // 1 ms after this input's last access
  return 0;
}
