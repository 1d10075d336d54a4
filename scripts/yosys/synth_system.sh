#!/usr/bin/env bash
# Whole-system resources (issue 16 §3; scripts/synth_report.sh --system [arch ...]): synthesizes
# rtl/board/de2_70_top.v per architecture with scripts/yosys/synth_system.ys and rewrites the
# whole-system section of docs/resources.md (scripts/yosys/resources_system_md.py).
#   LINE_WIDTH=640 (default, the thesis' lines)   SYNTH_OUT=dir (default build-synth/system)
set -euo pipefail
cd "$(dirname "$0")/../.."
ARCHS=("$@")
[ ${#ARCHS[@]} -gt 0 ] || ARCHS=(1 2 3 4 5)
LINE_WIDTH=${LINE_WIDTH:-640}
OUT=${SYNTH_OUT:-$PWD/build-synth/system}
mkdir -p "$OUT"
# The board's sources: the .qsf's file list (the same files Quartus would read).
SRC=$(bash rtl/board/sources.sh)
for a in "${ARCHS[@]}"; do
  p="$OUT/arch$a"
  sed -e "s|{SOURCES}|$SRC|" -e "s|{ARCH}|$a|" -e "s|{LINE_WIDTH}|$LINE_WIDTH|" -e "s|{ABC_FAST}|-fast|" \
      -e "s|{STAT}|$p.stat|" -e "s|{LTP}|$p.ltp|" -e "s|{MEM}|$p.mem|" -e "s|{ALU}|$p.alu|" \
      scripts/yosys/synth_system.ys > "$p.ys"
  echo "== system, arch $a (LINE_WIDTH $LINE_WIDTH)" >&2
  t0=$(date +%s.%N)
  yosys -q -w "tri-state" -l "$p.log" -s "$p.ys" > /dev/null
  t1=$(date +%s.%N)
  echo "$t0 $t1" | awk '{printf "%.1f\n", $2 - $1}' > "$p.time"
  echo "$LINE_WIDTH" > "$p.width"
  echo "   $(cat "$p.time") s" >&2
done
python3 scripts/yosys/resources_system_md.py --update docs/resources.md "$OUT"
echo "updated the whole-system section of docs/resources.md" >&2
