#!/usr/bin/env bash
# Fast synthesizability check of the DE2-70 top with Yosys (seconds; scripts/synth_report.sh
# --system synthesizes it): elaboration with the PLL placeholder as a black box, processes,
# memory inference and `check -assert` (no combinational loops, no multiple drivers, no undriven
# wires). Short lines keep it fast; the PU's architectures are checked by yosys_check.sh.
set -euo pipefail
cd "$(dirname "$0")/../.."
src=$(bash rtl/board/sources.sh)
log=$(mktemp)
trap 'rm -f "$log"' EXIT
if ! yosys -q -w "tri-state" -l "$log" -p "read_verilog $src; \
    chparam -set ARCH 2 -set LINE_WIDTH 64 -set LINES 8 de2_70_top; hierarchy -check -top de2_70_top; \
    proc; flatten; opt -fast; memory -nomap; check -assert" > /dev/null; then
  echo "yosys_board: FAILED" >&2
  cat "$log" >&2
  exit 1
fi
echo "yosys_board: clean"
