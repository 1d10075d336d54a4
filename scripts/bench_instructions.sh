#!/usr/bin/env bash
# Speed figures that do not depend on the machine's load: instructions per 640x480 frame of
# `stereovp run` (callgrind, the marginal cost: runs of 1 and 1+N frames, so process start,
# scene generation and the cameras' first frames cancel out) and of the bare Verilated loop
# (`stereovp match --impl rtl`, its run_frame). Wall-clock figures on a shared or virtual machine
# swing by tens of percent; these repeat to about 0.01 % (the PNG thread's scheduling). Frames
# differ a little (monitor frames per PU frame), so N > 1 averages. They say nothing about cache
# behaviour (see docs/platform.md, "Speed"). Slow: valgrind runs ~50x slower than native.
# Usage: scripts/bench_instructions.sh [ARCH [CORE [N]]]   (defaults 5 model 1; BIN= another build)
# Needs valgrind (apt-get install valgrind).
set -euo pipefail
BIN=$(realpath "${BIN:-$(dirname "$0")/../build/bin/stereovp}")
ARCH=${1:-5} CORE=${2:-model} N=${3:-1}
command -v valgrind >/dev/null || { echo "bench_instructions: needs valgrind (apt-get install valgrind)" >&2; exit 2; }
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT

instr() {  # callgrind total instructions of the command
  valgrind --tool=callgrind --callgrind-out-file="$T/cg.out" "$@" >/dev/null 2>"$T/err" || {
    cat "$T/err" >&2
    exit 1
  }
  sed -n 's/.*refs: *\([0-9,]*\).*/\1/p' "$T/err" | tr -d ,
}

one=$(instr "$BIN" run --quiet --frames 1 --arch "$ARCH" --core "$CORE" --out "$T/run1")
many=$(instr "$BIN" run --quiet --frames $((N + 1)) --arch "$ARCH" --core "$CORE" --out "$T/run2")
per=$(((many - one) / N))
printf 'run arch %s core %s: %d instructions per frame (marginal over %d frame(s))\n' "$ARCH" "$CORE" "$per" "$N"
if [ "$CORE" = rtl ]; then
  "$BIN" scene --out "$T/scene" >/dev/null
  valgrind --tool=callgrind --callgrind-out-file="$T/bare.out" "$BIN" match --impl rtl --arch "$ARCH" \
    --left "$T/scene/left.png" --right "$T/scene/right.png" --out "$T/m.png" >/dev/null 2>&1
  bare=$(callgrind_annotate --inclusive=yes "$T/bare.out" | sed -n 's/^ *\([0-9,]*\) .*stereovp::pu::run_frame(.*/\1/p' | head -1 | tr -d ,)
  printf 'bare Verilated loop arch %s: %d instructions per frame; board/bare by instructions = %s\n' "$ARCH" "$bare" \
    "$(python3 -c "print(f'{$per / $bare:.2f}')")"
fi
