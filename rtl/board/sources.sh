#!/usr/bin/env bash
# Prints the DE2-70 top's Verilog sources, relative to the repository root: the file list of
# rtl/board/de2_70/de2_70.qsf, so lint, Yosys and Quartus read the same files.
set -euo pipefail
cd "$(dirname "$0")/../.."
sed -n 's|^set_global_assignment -name VERILOG_FILE \(.*\)$|rtl/board/de2_70/\1|p' rtl/board/de2_70/de2_70.qsf |
  while read -r f; do realpath --relative-to=. "$f"; done | tr '\n' ' '
