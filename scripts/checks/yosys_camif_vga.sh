#!/usr/bin/env bash
# Fast synthesizability check of the camera interface and VGA controller RTL with Yosys (as
# yosys_check.sh does for the PU): elaboration, processes, memory inference, `check -assert`.
# The camera interface must infer exactly one memory (the red-row line buffer, thesis 640 x 8);
# the VGA controller none (its disparity scaling is a constant table in logic).
set -euo pipefail
cd "$(dirname "$0")/../.."
log=$(mktemp)
trap 'rm -f "$log" "$log".*' EXIT
fail=0
check() {  # name, top, want_memories, script before hierarchy
  local name=$1 top=$2 want=$3 pre=$4
  if ! yosys -q -l "$log.$name" -p "$pre; hierarchy -check -top $top; \
      proc; flatten; opt -fast; memory -nomap; check -assert; tee -o $log.$name.stat stat" > /dev/null; then
    echo "yosys_camif_vga: $name FAILED" >&2
    cat "$log.$name" >&2
    fail=1
    return
  fi
  local mems
  mems=$(awk '$1 == "$mem_v2" {print $2}' "$log.$name.stat" | tail -1)
  if [ "${mems:-0}" != "$want" ]; then
    echo "yosys_camif_vga: $name infers ${mems:-0} memories, expected $want" >&2
    fail=1
  fi
}
check camif640 camif 1 "read_verilog rtl/camif/camif.v; chparam -set MAX_PIXELS 640 camif"
check camif1024 camif 1 "read_verilog rtl/camif/camif.v"
check vga64 vga_ctrl 0 "read_verilog rtl/vga/vga_ctrl.v"
check vga32 vga_ctrl 0 "read_verilog rtl/vga/vga_ctrl.v; chparam -set NUM_DISPARITIES 32 vga_ctrl"
[ $fail = 0 ] || exit 1
echo "yosys_camif_vga: clean (camif, vga_ctrl)"
