#!/usr/bin/env bash
# Static check of the DE2-70 top (rtl/board): `verilator --lint-only -Wall` must be clean, for
# the smallest and the largest PU (lint_rtl.sh checks the PU itself for all five), with the board PLL placeholder (its simulation model needs --timing) and
# with STEREOVP_SIM_CLOCKS (the harness drives the clocks: the whole-system run's build).
set -euo pipefail
cd "$(dirname "$0")/../.."
read -r -a src <<< "$(bash rtl/board/sources.sh)"
ts=$(mktemp --suffix=.v)
trap 'rm -f "$ts"' EXIT
echo '`timescale 1ps/1ps' > "$ts"
for a in 1 5; do
  verilator --lint-only -Wall --timing --top-module de2_70_top "-GARCH=$a" "$ts" "${src[@]}"
  verilator --lint-only -Wall -DSTEREOVP_SIM_CLOCKS --top-module de2_70_top "-GARCH=$a" "${src[@]}"
done
echo "lint_board: clean (arch 1 and 5, board PLL and harness clocks)"
