#!/usr/bin/env bash
# Static check of the memory-controller RTL: `verilator --lint-only -Wall` must be clean for the
# controller at every FIFO depth the equivalence test proves (ASIZE 3..6) and both read stops, for
# its register block, its FIFO with levels and the equivalence test top.
set -euo pipefail
cd "$(dirname "$0")/../.."
fifo=(rtl/fifo/fifomem.v rtl/fifo/sync_r2w.v rtl/fifo/sync_w2r.v rtl/fifo/rptr_empty.v rtl/fifo/wptr_full.v)
ctrl=(rtl/memctrl/memctrl.v rtl/memctrl/memctrl_addrgen.v)
for asize in 3 4 5 6; do
  for stop in 0 1; do
    verilator --lint-only -Wall --top-module memctrl "-GASIZE=$asize" "-GREAD_STOP=$stop" "${ctrl[@]}"
  done
  verilator --lint-only -Wall --top-module memctrl_regs "-GASIZE=$asize" rtl/memctrl/memctrl_regs.v
  verilator --lint-only -Wall --top-module memctrl_fifo "-GASIZE=$asize" rtl/memctrl/memctrl_fifo.v "${fifo[@]}"
done
verilator --lint-only -Wall --top-module memctrl_equiv_top tests/rtl/memctrl_equiv_top.v "${ctrl[@]}" \
  rtl/memctrl/memctrl_fifo.v "${fifo[@]}"
echo "lint_memctrl: clean (ASIZE 3..6, both read stops, register block, FIFO, test top)"
