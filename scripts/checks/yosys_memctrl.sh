#!/usr/bin/env bash
# Synthesizability check of the memory-controller RTL with Yosys: elaboration, processes, memory
# inference and `check -assert` (no combinational loops, multiple drivers or undriven wires) for
# the controller (both read stops), its register block and its FIFO; then the whole controller
# (memctrl and memctrl_regs, ASIZE 5) mapped to LUT4 with `abc -fast -lut 4`: their LUT4 and
# flip-flop counts are printed (seconds of CPU).
set -euo pipefail
cd "$(dirname "$0")/../.."
fifo="rtl/fifo/fifomem.v rtl/fifo/sync_r2w.v rtl/fifo/sync_w2r.v rtl/fifo/rptr_empty.v rtl/fifo/wptr_full.v"
ctrl="rtl/memctrl/memctrl.v rtl/memctrl/memctrl_addrgen.v"
log=$(mktemp)
trap 'rm -f "$log" "$log".*' EXIT
run() {  # name, script
  if ! yosys -q -l "$log.$1" -p "$2" > /dev/null; then
    echo "yosys_memctrl: $1 FAILED" >&2
    cat "$log.$1" >&2
    exit 1
  fi
}
check="proc; flatten; opt -fast; memory -nomap; check -assert"
for stop in 0 1; do
  run "memctrl_s$stop" "read_verilog $ctrl; chparam -set ASIZE 5 -set READ_STOP $stop memctrl; hierarchy -check -top memctrl; $check"
done
run regs "read_verilog rtl/memctrl/memctrl_regs.v; hierarchy -check -top memctrl_regs; $check"
run fifo "read_verilog rtl/memctrl/memctrl_fifo.v $fifo; hierarchy -check -top memctrl_fifo; $check"
lut4() {  # top, parameters -> "LUT4 n, FF m"
  run "lut4_$1" "read_verilog $ctrl rtl/memctrl/memctrl_regs.v; chparam -set ASIZE 5 $1; \
    synth -flatten -top $1 -run begin:fine; memory_map; opt -fast; techmap; opt -fast; abc -fast -lut 4; opt_clean; check -assert; \
    tee -o $log.$1.stat stat"
  awk '$1 == "$lut" {l = $2} $1 ~ /DFF/ {f += $2} END {printf "LUT4 %d, FF %d", l, f}' "$log.$1.stat"
}
echo "yosys_memctrl: clean (controller both read stops, register block, FIFO); abc -fast -lut 4, ASIZE 5:" \
  "controller $(lut4 memctrl), register block $(lut4 memctrl_regs)"
