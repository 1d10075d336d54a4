#!/usr/bin/env bash
# Full-board speed (issue 5 figures): wall time per 640x480 frame of `stereovp run` for arch 1
# and 5 with each core, the same frames through the bare Verilated PU loop (`stereovp match
# --impl rtl`), their ratio, simulated frames per wall second and peak RSS. Prints figures only.
# Usage: scripts/bench_platform.sh [frames]   (default 3; needs build/ from scripts/setup.sh)
set -euo pipefail
cd "$(dirname "$0")/.."
FRAMES=${1:-3}
BIN=build/bin/stereovp
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
$BIN scene --out "$T/scene" >/dev/null
printf '%-6s %-6s %12s %12s %12s %10s\n' arch core "wall s/frame" "sim fps/wall" "bare PU s" "RSS MB"
for arch in 1 5; do
  # The bare Verilated loop: the same frame, no SystemC, no memory system.
  start=$(date +%s.%N)
  $BIN match --impl rtl --arch $arch --left "$T/scene/left.png" --right "$T/scene/right.png" --out "$T/m.png" >/dev/null
  bare=$(echo "$(date +%s.%N) - $start" | bc -l)
  for core in model rtl; do
    /usr/bin/time -f '%M' -o "$T/rss" $BIN run --quiet --frames "$FRAMES" --arch $arch --core $core --out "$T/run" || true
    python3 - "$T/run/stats.json" "$T/rss" "$arch" "$core" "$bare" "$FRAMES" <<'PY'
import json, sys
s = json.load(open(sys.argv[1])); rss = int(open(sys.argv[2]).read().split()[-1]) / 1024
frames = int(sys.argv[6]); wall = s["wall_s"]; bare = float(sys.argv[5])
per = wall / frames
print(f"{sys.argv[3]:<6} {sys.argv[4]:<6} {per:12.3f} {frames / wall:12.2f} {bare:12.3f} {rss:10.0f}"
      + (f"   board/bare = {per / bare:.2f}" if sys.argv[4] == "rtl" else ""))
PY
  done
done
