#!/usr/bin/env bash
# Static check of the camera interface and VGA controller RTL: `verilator --lint-only -Wall` must
# be clean, for the default sizes and for others (line-buffer depths, disparity scalings).
set -euo pipefail
cd "$(dirname "$0")/../.."
for params in "" "-GMAX_PIXELS=640" "-GMAX_PIXELS=16" "-GMAX_PIXELS=1000"; do
  # shellcheck disable=SC2086
  verilator --lint-only -Wall --top-module camif $params rtl/camif/camif.v
done
for params in "" "-GNUM_DISPARITIES=32" "-GNUM_DISPARITIES=2" "-GNUM_DISPARITIES=256 -GRESET_LINE=0"; do
  # shellcheck disable=SC2086
  verilator --lint-only -Wall --top-module vga_ctrl $params rtl/vga/vga_ctrl.v
done
echo "lint_camif_vga: clean"
