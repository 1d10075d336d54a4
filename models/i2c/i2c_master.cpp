#include "i2c/i2c_master.h"

#include <cmath>
#include <stdexcept>

namespace stereovp::i2c {

using namespace bits;

I2cMasterCore::I2cMasterCore(I2cBus& bus, double f_sys_hz, double max_scl_hz)
    : bus_(bus), f_sys_hz_(f_sys_hz), max_scl_hz_(max_scl_hz) {
  if (!(f_sys_hz > 0)) throw std::invalid_argument("I2cMasterCore: f_sys must be > 0");
  if (!(max_scl_hz > 0)) throw std::invalid_argument("I2cMasterCore: max SCL must be > 0");
}

void I2cMasterCore::reset() {
  prescale_ = 0xFFFF;
  ctrl_ = 0;
  txr_ = 0;
  rxr_ = 0;
  rxack_ = false;
  al_ = false;
  if_ = false;
  busy_ = false;
  pending_ = false;
  busy_until_ = 0;
  busy_rises_ = busy_falls_ = false;
}

double I2cMasterCore::scl_hz() const { return f_sys_hz_ / (5.0 * (double(prescale_) + 1.0)); }

ps_t I2cMasterCore::duration_ps(uint32_t periods) const {
  // Rounded once over the whole command, not per period, so long commands do not drift.
  const double sys_cycles = double(periods) * 5.0 * (double(prescale_) + 1.0);
  return ps_t(std::llround(sys_cycles * 1e12 / f_sys_hz_));
}

ps_t I2cMasterCore::scl_period_ps() const { return duration_ps(1); }

void I2cMasterCore::write_prescale(uint32_t v, ps_t t) {
  settle(t);
  // The RTL allows it; the data sheet says to change PRESCALE only while EN = 0, so count it.
  if (ctrl_ & kCtrlEn) ++counters_.prescale_changes_while_enabled;
  prescale_ = v & 0xFFFF;
}

void I2cMasterCore::write_ctrl(uint32_t v, ps_t t) {
  settle(t);
  ctrl_ = v & (kCtrlEn | kCtrlIen);
}

void I2cMasterCore::write_txr(uint32_t v, ps_t t) {
  settle(t);
  txr_ = uint8_t(v);  // a running write latched its byte at command time: safe to reload now
}

void I2cMasterCore::settle(ps_t t) {
  if (!pending_ || t < busy_until_) return;
  busy_ = busy_at(busy_until_);
  rxr_ = next_rxr_;
  rxack_ = next_rxack_;
  al_ = next_al_;
  if_ = true;
  pending_ = false;
  busy_rises_ = busy_falls_ = false;
}

bool I2cMasterCore::busy_at(ps_t t) const {
  bool b = busy_;
  if (pending_ && busy_rises_ && t >= busy_rise_at_) b = true;
  if (pending_ && busy_falls_ && t >= busy_until_) b = false;
  return b;
}

void I2cMasterCore::write_cmd(uint32_t v, ps_t t) {
  settle(t);
  const bool sta = v & kCmdSta, sto = v & kCmdSto, rd = v & kCmdRd, wr = v & kCmdWr;
  const bool launches = rd || wr || sto;  // the RTL's byte controller starts only on these
  if (!(ctrl_ & kCtrlEn) || (launches && pending_)) {
    ++counters_.ignored_commands;
    return;
  }
  if (v & kCmdIack) if_ = false;
  if (!launches) {
    if (sta) ++counters_.start_only_commands;
    return;
  }

  const bool do_read = rd;
  const bool do_write = !rd && (wr || sta);  // after a START the RTL goes to WRITE unless RD
  const bool master_ack = !(v & kCmdAck);
  const uint32_t periods = (sta ? 1u : 0u) + ((do_read || do_write) ? 9u : 0u) + (sto ? 1u : 0u);
  const ps_t dur = duration_ps(periods);

  // Above the slave's limit the lines toggle too fast for it: it never sees the transfer.
  const bool overspeed = scl_hz() > max_scl_hz_;
  bool ack = false;
  uint8_t byte = 0xFF;
  const bool sda_low = bus_.sda_low_at(t);
  if (sda_low) {
    bus_.sda_low_acted(t);
    byte = 0x00;
  } else if (!overspeed) {
    bus_.set_time(t);
    if (sta) bus_.start();
    if (do_write) ack = bus_.write_byte(txr_);
    if (do_read) byte = bus_.read_byte(master_ack);
    if (sto) bus_.stop();
  }
  if (probe_ && !overspeed) probe_->command(t, t + dur, sta, sto, do_write, do_read, do_write ? uint8_t(txr_) : byte, do_write ? ack : master_ack);

  pending_ = true;
  busy_until_ = t + dur;
  next_rxr_ = do_read ? byte : rxr_;
  next_rxack_ = do_write ? !ack : do_read ? !master_ack : rxack_;
  next_al_ = sda_low || (al_ && !sta);
  busy_rises_ = sta && !sda_low;
  busy_rise_at_ = t + duration_ps(1);
  busy_falls_ = sto;

  ++counters_.commands;
  if (overspeed) ++counters_.overspeed_commands;
  if (do_write) ++counters_.bytes_written;
  if (do_read) ++counters_.bytes_read;
  if (do_write && !ack) ++counters_.nacks;
  counters_.bus_time_ps += dur;

  if ((ctrl_ & kCtrlIen) && irq_) irq_(busy_until_);
}

uint32_t I2cMasterCore::read_rxr(ps_t t) {
  settle(t);
  return rxr_;
}

uint32_t I2cMasterCore::read_status(ps_t t) {
  settle(t);
  uint32_t s = 0;
  if (rxack_) s |= kStatusRxAck;
  if (busy_at(t)) s |= kStatusBusy;
  if (pending_) s |= kStatusTip;  // settle() cleared it if t reached the end
  if (if_) s |= kStatusIf;
  if (al_) s |= kStatusAl;
  return s;
}

bool I2cMasterCore::irq_line(ps_t t) {
  settle(t);
  return (ctrl_ & kCtrlIen) && if_;
}

}  // namespace stereovp::i2c
