#!/usr/bin/env bash
# Fast synthesizability check of the DE2-70 top with Yosys (seconds; scripts/synth_report.sh
# --system synthesizes it): elaboration with the PLL placeholder as a black box, processes,
# memory inference and `check -assert` (no combinational loops, no multiple drivers, no undriven
# wires). Short lines keep it fast; the PU's architectures are checked by yosys_check.sh.
set -euo pipefail
cd "$(dirname "$0")/../.."
src="rtl/board/de2_70_top.v rtl/board/board_pll.v rtl/board/d5m_header.v rtl/board/reset_sync.v
     rtl/fifo/async_fifo.v rtl/fifo/fifomem.v rtl/fifo/sync_r2w.v rtl/fifo/sync_w2r.v
     rtl/fifo/rptr_empty.v rtl/fifo/wptr_full.v
     rtl/pu/pu_arch.v rtl/pu/stereo_pu.v rtl/pu/pu_linebuf.v rtl/pu/pu_cmp_node.v"
log=$(mktemp)
trap 'rm -f "$log"' EXIT
if ! yosys -q -w "tri-state" -l "$log" -p "read_verilog $(echo $src); \
    chparam -set ARCH 2 -set LINE_WIDTH 64 -set LINES 8 de2_70_top; hierarchy -check -top de2_70_top; \
    proc; flatten; opt -fast; memory -nomap; check -assert" > /dev/null; then
  echo "yosys_board: FAILED" >&2
  cat "$log" >&2
  exit 1
fi
echo "yosys_board: clean"
