#!/usr/bin/env bash
# Full-board speed (issue 5 figures): wall time per 640x480 frame of `stereovp run` for arch 1
# and 5 with each core, the same frame through the bare Verilated PU loop (`stereovp match
# --impl rtl`), their ratio, simulated frames per wall second and peak RSS. Prints figures only.
#
# Per frame is the marginal cost: (wall of a run of 1+N frames - wall of a 1-frame run) / N, so the
# run's fixed costs (scene generation, elaboration, the cameras' first frames before the PU can
# start) are not spread over the frames. The bare loop's time is the matcher's own time as
# `stereovp match` prints it (no process start, no image files). Both are stated as measured;
# runs on a loaded or virtual machine swing, so repeat (REPEAT=n keeps the best of n).
# Usage: scripts/bench_platform.sh [N]   (default 3; needs build/ from scripts/setup.sh)
set -euo pipefail
# BIN (default build/bin/stereovp of this checkout) is resolved before changing directory.
BIN=$(realpath "${BIN:-$(dirname "$0")/../build/bin/stereovp}")
cd "$(dirname "$0")/.."
N=${1:-3}
REPEAT=${REPEAT:-1}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
$BIN scene --out "$T/scene" >/dev/null

best() { sort -g | head -1; }
wall_of() {  # frames arch core -> wall_s of the run (its RSS in $T/rss); a failed run stops the bench
  rm -f "$T/run/stats.json"
  /usr/bin/time -f '%M' -o "$T/rss" "$BIN" run --quiet --frames "$1" --arch "$2" --core "$3" --out "$T/run" >/dev/null || true
  python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["wall_s"])' "$T/run/stats.json"
}

printf '%-5s %-6s %14s %14s %13s %11s %8s\n' arch core "marginal s/fr" "wall/frames" "sim fps/wall" "bare PU s" "RSS MB"
for arch in 1 5; do
  bare=$(for _ in $(seq "$REPEAT"); do
    $BIN match --impl rtl --arch $arch --left "$T/scene/left.png" --right "$T/scene/right.png" --out "$T/m.png" |
      sed -n 's/.* rtl \([0-9.]*\) ms.*/\1/p' | awk '{print $1 / 1000}'
  done | best)
  for core in model rtl; do
    one=$(for _ in $(seq "$REPEAT"); do wall_of 1 $arch $core; done | best)
    many=$(for _ in $(seq "$REPEAT"); do wall_of $((N + 1)) $arch $core; done | best)
    rss=$(awk '{print $1 / 1024}' "$T/rss")
    python3 - "$one" "$many" "$N" "$bare" "$rss" "$arch" "$core" <<'PY'
import sys
one, many, n, bare, rss = float(sys.argv[1]), float(sys.argv[2]), int(sys.argv[3]), float(sys.argv[4]), float(sys.argv[5])
arch, core = sys.argv[6], sys.argv[7]
per = (many - one) / n
if per <= 0:
    sys.exit(f"bench: {n + 1} frames ran no slower than 1 ({many:.3f} s vs {one:.3f} s): too noisy, run again with REPEAT")
print(f"{arch:<5} {core:<6} {per:14.3f} {many / (n + 1):14.3f} {1 / per:13.2f} {bare:11.3f} {rss:8.0f}"
      + (f"   board/bare = {per / bare:.2f}" if core == "rtl" else ""))
PY
  done
done
