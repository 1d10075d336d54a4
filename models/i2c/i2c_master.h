#pragma once
// The OpenCores i2c_master (R. Herveille) at transaction level, time-stamped in picoseconds.
// Register semantics and bit positions are the core's; the MMIO block wraps this class.
//
// Timing. One SCL period T = 5 * (PRESCALE + 1) / f_sys (the core's documented formula;
// 50 MHz and PRESCALE = 99 give T = 10 us, 100 kHz). A command's phases take:
//   START (also a repeated START) T, a byte written or read 9 T (8 data bits + ACK), STOP T;
// they add up: STA+WR = 10 T, STA+WR+STO = 11 T, WR = 9 T, RD+STO = 10 T, STO alone = T.
// The duration is fixed when the command is accepted at t0 (PRESCALE written later does not
// change it) and rounded to the nearest ps. On [t0, t0 + duration) STATUS.TIP = 1 and IF,
// RxACK and RXR still show their previous values; from t0 + duration on they show the result.
// BUSY rises at the end of the START phase and falls at the end of the STOP phase.
// The bus (and so the slave) is driven at t0: nothing else can see the slave in between.
// Note: the core's RTL bit controller spends 4 prescaler ticks per data bit (5 for a START),
// so real hardware clocks data bits about 25 % faster than this documented formula.
//
// Commands (CMD writes; all times must be non-decreasing):
// - With EN = 0 every CMD write is ignored (the RTL only latches CR while enabled).
// - A CMD write with RD, WR or STO while TIP = 1 is ignored, IACK included (the RTL would
//   drop it when the running command completes). Both cases count as ignored_commands.
// - As in the RTL, only RD, WR or STO launch a command: STA alone does nothing
//   (start_only_commands); STA+STO without RD/WR writes TXR between them; RD wins over WR.
// - IACK clears IF at the write time; a command written with IACK sets IF again at its end.
// - After a read, RxACK holds the ACK bit the master itself sent (the RTL samples SDA in the
//   ACK slot); after a write, the slave's answer. A bare STOP leaves RxACK alone. RXR changes
//   only on reads (the RTL's shift register holds write residue; only read it after RD).
// - EN cleared during a transfer: the transfer still completes as scheduled (the RTL would
//   finish it at sys-clock speed; firmware must not do this).
// Overspeed: a command run with f_SCL > max_scl_hz still takes its time, but the slave sees
// nothing: writes read NACK (RxACK = 1), reads return 0xFF; counted as overspeed_commands.
// Interrupt: the callback is called from write_cmd, once per accepted command when IEN = 1 at
// that time, with the completion time, so the board can raise its line exactly then.
// irq_line(t) = IEN && IF is the core's level output for a board that polls.
// Arbitration: this bus has one master, so AL only rises when SDA is held low (fault injection,
// I2cBus::Faults): the command's first bit driven high reads low, the byte controller gives up
// -- nothing reaches the slaves, IF is set, AL shows until a command with START clears it.
#include <cstdint>
#include <functional>

#include "i2c/i2c_bus.h"

#include "regmap_gen.h"
#include "time/time.h"
#include "trace/probe.h"

namespace stereovp::i2c {

using timing::ps_t;

namespace bits {
// The register map's field masks (platform/regmap.rdl, block type "i2c").
namespace rm = regmap::i2c;
constexpr uint32_t kCtrlEn = rm::CTRL_EN_MASK;
constexpr uint32_t kCtrlIen = rm::CTRL_IEN_MASK;
constexpr uint32_t kCmdSta = rm::CMD_STA_MASK;
constexpr uint32_t kCmdSto = rm::CMD_STO_MASK;
constexpr uint32_t kCmdRd = rm::CMD_RD_MASK;
constexpr uint32_t kCmdWr = rm::CMD_WR_MASK;
constexpr uint32_t kCmdAck = rm::CMD_ACK_MASK;  // on a read: 1 = answer NACK
constexpr uint32_t kCmdIack = rm::CMD_IACK_MASK;
constexpr uint32_t kStatusRxAck = rm::STATUS_RXACK_MASK;
constexpr uint32_t kStatusBusy = rm::STATUS_BUSY_MASK;
constexpr uint32_t kStatusAl = rm::STATUS_AL_MASK;
constexpr uint32_t kStatusTip = rm::STATUS_TIP_MASK;
constexpr uint32_t kStatusIf = rm::STATUS_IF_MASK;
}  // namespace bits

class I2cMasterCore {
 public:
  struct Counters {
    uint64_t commands = 0;            // accepted commands that ran on the bus
    uint64_t ignored_commands = 0;    // CMD writes dropped: EN = 0 or TIP = 1
    uint64_t start_only_commands = 0; // accepted STA without RD/WR/STO: launches nothing
    uint64_t nacks = 0;               // written bytes that read RxACK = 1
    uint64_t overspeed_commands = 0;  // commands run with f_SCL above the slave's limit
    uint64_t bytes_written = 0;
    uint64_t bytes_read = 0;
    uint64_t bus_time_ps = 0;         // sum of command durations
    uint64_t prescale_changes_while_enabled = 0;
  };

  // f_sys_hz: the core's clock (the board's 50 MHz). max_scl_hz: the fastest SCL the slaves
  // accept (the D5M's two-wire interface: 400 kHz).
  I2cMasterCore(I2cBus& bus, double f_sys_hz, double max_scl_hz = 400e3);

  void reset();  // register reset values; counters and the bus are left alone

  void write_prescale(uint32_t v, ps_t t);
  void write_ctrl(uint32_t v, ps_t t);
  void write_txr(uint32_t v, ps_t t);
  void write_cmd(uint32_t v, ps_t t);

  uint32_t read_prescale() const { return prescale_; }
  uint32_t read_ctrl() const { return ctrl_; }
  uint32_t read_rxr(ps_t t);
  uint32_t read_status(ps_t t);
  bool irq_line(ps_t t);

  ps_t busy_until() const { return busy_until_; }  // end of the last accepted command
  void set_irq(std::function<void(ps_t when)> irq) { irq_ = std::move(irq); }
  // Trace (docs/observability.md): each command on the bus is reported; null = off.
  void set_probe(trace::I2cProbe* p) { probe_ = p; }

  double scl_hz() const;           // f_SCL of the current PRESCALE
  ps_t scl_period_ps() const;      // T of the current PRESCALE, rounded
  const Counters& counters() const { return counters_; }

 private:
  void settle(ps_t t);             // apply a completed command's results if t reached its end
  bool busy_at(ps_t t) const;
  ps_t duration_ps(uint32_t periods) const;

  I2cBus& bus_;
  double f_sys_hz_;
  double max_scl_hz_;

  uint32_t prescale_ = 0xFFFF;
  uint32_t ctrl_ = 0;
  uint8_t txr_ = 0;

  // Master-visible state as of the last settled command.
  uint8_t rxr_ = 0;
  bool rxack_ = false;
  bool al_ = false;  // arbitration lost: only ever with SDA held low (a fault), cleared by a START
  bool if_ = false;
  bool busy_ = false;

  // The command in flight (if pending_): its results appear at busy_until_.
  bool pending_ = false;
  ps_t busy_until_ = 0;
  uint8_t next_rxr_ = 0;
  bool next_rxack_ = false;
  bool next_al_ = false;
  bool busy_rises_ = false;
  ps_t busy_rise_at_ = 0;
  bool busy_falls_ = false;

  std::function<void(ps_t)> irq_;
  trace::I2cProbe* probe_ = nullptr;
  Counters counters_;
};

}  // namespace stereovp::i2c
