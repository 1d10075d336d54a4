#!/usr/bin/env bash
# Static check of the DE2-70 top (rtl/board): `verilator --lint-only -Wall` must be clean, for
# the smallest and the largest PU (lint_rtl.sh checks the PU itself for all five), with the board PLL placeholder (its simulation model needs --timing) and
# with STEREOVP_SIM_CLOCKS (the harness drives the clocks: the whole-system run's build).
set -euo pipefail
cd "$(dirname "$0")/../.."
src=(rtl/board/de2_70_top.v rtl/board/board_pll.v rtl/board/d5m_header.v rtl/board/reset_sync.v
     rtl/fifo/async_fifo.v rtl/fifo/fifomem.v rtl/fifo/sync_r2w.v rtl/fifo/sync_w2r.v
     rtl/fifo/rptr_empty.v rtl/fifo/wptr_full.v
     rtl/pu/pu_arch.v rtl/pu/stereo_pu.v rtl/pu/pu_linebuf.v rtl/pu/pu_cmp_node.v)
ts=$(mktemp --suffix=.v)
trap 'rm -f "$ts"' EXIT
echo '`timescale 1ps/1ps' > "$ts"
for a in 1 5; do
  verilator --lint-only -Wall --timing --top-module de2_70_top "-GARCH=$a" "$ts" "${src[@]}"
  verilator --lint-only -Wall -DSTEREOVP_SIM_CLOCKS --top-module de2_70_top "-GARCH=$a" "${src[@]}"
done
echo "lint_board: clean (arch 1 and 5, board PLL and harness clocks)"
