#include "firmware_trace.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <string>
#include <vector>

#include "regmap_gen.h"

namespace stereovp::platform {

namespace rm = regmap;
using timing::ps_t;
using trace::kFirmware;

namespace {

enum Track { kBusTrack = 0, kIrqTrack = 1, kI2cLeftTrack = 2, kI2cRightTrack = 3, kLogTrack = 4 };

std::string hex(std::uint32_t v, int digits) {
  char b[16];
  std::snprintf(b, sizeof b, "0x%0*X", digits, v);
  return b;
}

// "PU.START" for a register of the map, "PU+0x0F0" for an unnamed offset of a block, else the address.
std::string register_name(std::uint32_t addr) {
  for (const auto& b : rm::kBlocks) {
    if (addr < b.base || addr - b.base >= rm::kBlockSize) continue;
    std::string block = b.name;
    for (char& c : block) c = char(std::toupper(static_cast<unsigned char>(c)));
    const std::uint32_t off = addr - b.base;
    for (std::size_t i = 0; i < b.type->num_regs; ++i)
      if (b.type->regs[i].offset == off) return block + "." + b.type->regs[i].name;
    return block + "+" + hex(off, 3);
  }
  return hex(addr, 5);
}

std::string irq_line_name(int line) {
  for (const auto& f : rm::kFieldSet_irq_lines)
    if (int(f.lsb) == line) return f.name;
  return "LINE" + std::to_string(line);
}

class RunnerTrace final : public trace::FirmwareProbe {
 public:
  explicit RunnerTrace(trace::Recorder& rec) : rec_(rec) {
    rec.name_track(kFirmware, kBusTrack, "bus");
    rec.name_track(kFirmware, kLogTrack, "log");
  }
  void bus(ps_t t, std::uint32_t addr, bool write, std::uint32_t value, const std::string& response) override {
    rec_.add({kFirmware, kBusTrack, t, t, true, "bus", register_name(addr),
              {{"addr", hex(addr, 5)}, {"op", write ? "write" : "read"}, {"value", hex(value, 8)}, {"response", response}}});
  }
  void log(ps_t t, int level, const std::string& msg) override {
    rec_.add({kFirmware, kLogTrack, t, t, true, "log", msg, {{"level", level}}});
  }

 private:
  trace::Recorder& rec_;
};

class IrqTrace final : public trace::IrqProbe {
 public:
  explicit IrqTrace(trace::Recorder& rec) : rec_(rec) { rec.name_track(kFirmware, kIrqTrack, "irq"); }
  void raised(int line, ps_t t) override {
    rec_.add({kFirmware, kIrqTrack, t, t, true, "irq", "raise " + irq_line_name(line), {{"line", line}}});
    changes_.push_back({t, line, true});
  }
  void acked(std::uint32_t lines, ps_t t) override {
    for (int l = 0; l < irq::kLines; ++l)
      if (lines >> l & 1u) {
        rec_.add({kFirmware, kIrqTrack, t, t, true, "irq", "clear " + irq_line_name(l), {{"line", l}}});
        changes_.push_back({t, l, false});
      }
  }
  // The pending lines as waveforms, in time order (raises may be reported ahead of time).
  void finish() {
    std::stable_sort(changes_.begin(), changes_.end(), [](const Change& a, const Change& b) { return a.t < b.t; });
    for (const Change& c : changes_) rec_.signal("firmware", "irq_" + irq_line_name(c.line)).set(c.t, c.level);
  }

 private:
  struct Change {
    ps_t t;
    int line;
    bool level;
  };
  trace::Recorder& rec_;
  std::vector<Change> changes_;
};

// Bytes between START and STOP, drawn as one transaction.
class I2cTrace final : public trace::I2cProbe {
 public:
  I2cTrace(trace::Recorder& rec, int side) : rec_(rec), tid_(side == 0 ? kI2cLeftTrack : kI2cRightTrack) {
    rec.name_track(kFirmware, tid_, side == 0 ? "i2c left" : "i2c right");
  }
  void command(ps_t t0, ps_t t1, bool start, bool stop, bool write, bool read, std::uint8_t byte, bool ack) override {
    if (start && !open_) {
      open_ = true;
      begin_ = t0;
      bytes_ = nlohmann::json::array();
      all_ack_ = true;
      reading_ = false;
      device_.clear();
    }
    if (!open_) return;
    if (write) {
      if (start) {  // an address byte
        device_ = hex(byte >> 1, 2);
        reading_ = (byte & 1) != 0;
      }
      all_ack_ = all_ack_ && ack;
    }
    if (write || read) bytes_.push_back({{"byte", hex(byte, 2)}, {"dir", write ? "w" : "r"}, {"ack", ack}});
    if (stop) {
      open_ = false;
      rec_.add({kFirmware, tid_, begin_, t1, false, "i2c", reading_ ? "read" : "write",
                {{"device", device_}, {"bytes", bytes_}, {"ack", all_ack_ ? "ACK" : "NACK"}}});
    }
  }

 private:
  trace::Recorder& rec_;
  int tid_;
  bool open_ = false, all_ack_ = true, reading_ = false;
  ps_t begin_ = 0;
  std::string device_;
  nlohmann::json bytes_;
};

}  // namespace

struct FirmwareTrace::Probes {
  RunnerTrace runner;
  IrqTrace irq;
  I2cTrace left, right;
  explicit Probes(trace::Recorder& rec) : runner(rec), irq(rec), left(rec, 0), right(rec, 1) {}
};

FirmwareTrace::FirmwareTrace(trace::Recorder& rec, const FirmwareTraceTargets& t)
    : rec_(rec), t_(t), probes_(std::make_unique<Probes>(rec)) {
  t_.runner->set_probe(&probes_->runner);
  t_.irq->set_probe(&probes_->irq);
  t_.i2c[0]->set_probe(&probes_->left);
  t_.i2c[1]->set_probe(&probes_->right);
}

FirmwareTrace::~FirmwareTrace() {
  t_.runner->set_probe(nullptr);
  t_.irq->set_probe(nullptr);
  for (auto* c : t_.i2c) c->set_probe(nullptr);
}

void FirmwareTrace::finish() {
  probes_->irq.finish();
  trace::Signal& copy = rec_.signal("firmware", "copy_active");
  for (const mem::CopyEngine::Segment& s : t_.copy->segments()) {
    copy.set(t_.ctrl.edge(s.start), 1);
    copy.set(t_.ctrl.edge(s.stop), 0);
  }
}

}  // namespace stereovp::platform
