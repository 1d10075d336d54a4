#!/usr/bin/env bash
# The soak (issue 17 §4; a benchmark, not a test): one long model-core run of the whole board,
# printing its resident set size when the processing unit has finished frame 10, 100 and 1000
# (sampled from /proc), the peak RSS (VmHWM), the losses stats.json reports and the
# wall time. Flat means RSS at 1000 frames within 5 % of RSS at 10; the speed issue wants the
# peak within 300 MB. Exits 1 when either does not hold or the run lost data.
# Usage: scripts/soak.sh [FRAMES] [extra `stereovp run` arguments...]  (default 1000; needs build/)
#   BIN=path/to/stereovp overrides the binary; KEEP=DIR keeps the run's folder there.
set -euo pipefail
BIN=$(realpath "${BIN:-$(dirname "$0")/../build/bin/stereovp}")
FRAMES=${1:-1000}
shift || true
OUT=${KEEP:-$(mktemp -d)}
[ -n "${KEEP:-}" ] || trap 'rm -rf "$OUT"' EXIT
mkdir -p "$OUT"

# The run's progress line ("PU frame N/FRAMES", printed when stderr is a terminal) tells when a
# frame is done: run under script(1) for a terminal, and sample /proc when N reaches a mark.
start=$(date +%s.%N)
cmd="$(printf '%q ' "$BIN" run --quiet --core model --frames "$FRAMES" --out "$OUT/run" "$@")"
script -qefc "$cmd" /dev/null > "$OUT/progress" 2>&1 &
runner=$!
pid=""
for _ in $(seq 100); do
  pid=$(pgrep -n -f -- "--frames $FRAMES --out $OUT/run" || true)
  [ -z "$pid" ] || break
  sleep 0.1
done
[ -n "$pid" ] || { echo "soak: the run did not start" >&2; exit 2; }
status_of() { awk -v k="$2" '$1 == k ":" {print $2}' "/proc/$1/status" 2>/dev/null || true; }  # the run may just have ended
declare -A at
peak=0
while kill -0 "$pid" 2>/dev/null; do
  frame=$(tr '\r' '\n' < "$OUT/progress" | sed -n 's|.*PU frame \([0-9]*\)/.*|\1|p' | tail -1)
  for m in 10 100 1000; do
    [ -z "${at[$m]:-}" ] && [ -n "$frame" ] && [ "$frame" -ge "$m" ] && at[$m]=$(status_of "$pid" VmRSS) || true
  done
  hwm=$(status_of "$pid" VmHWM); [ -z "$hwm" ] || peak=$hwm
  sleep 0.2
done
status=0
wait "$runner" || status=$?
wall=$(echo "$(date +%s.%N) - $start" | bc)

python3 - "$OUT/run/stats.json" "$FRAMES" "$wall" "$status" "$peak" "${at[10]:-}" "${at[100]:-}" "${at[1000]:-}" <<'PY'
import json, sys
stats_path, frames, wall, status, peak = sys.argv[1], int(sys.argv[2]), float(sys.argv[3]), int(sys.argv[4]), int(sys.argv[5])
marks = dict(zip((10, 100, 1000), sys.argv[6:9]))
s = json.load(open(stats_path))
print(f"soak: {frames} frames, {s['image']['width']}x{s['image']['height']}, arch {s['pu']['arch']}, core {s['pu']['core']}")
for m, kb in marks.items():
    if kb:
        print(f"  RSS at frame {m:5d}: {int(kb) / 1024:8.1f} MB")
print(f"  peak RSS (VmHWM):   {peak / 1024:8.1f} MB")
print(f"  wall: {wall:.1f} s ({wall / frames:.3f} s/frame), simulated {s['simulated_s']:.3f} s, exit status {status}")
print(f"  PU frames {s['pu']['frames']}, torn {s['pu']['torn_frames']}, data lost: {s['data_lost']}, losses: {s.get('losses', [])}")
ok = status == 0 and not s['data_lost'] and s['pu']['frames'] == frames
known = [int(kb) for kb in marks.values() if kb]
if len(known) >= 2:
    drift = (known[-1] - known[0]) / known[0] * 100
    print(f"  RSS drift from frame 10 to the last mark: {drift:+.1f} % (flat: within 5 %)")
    ok = ok and abs(drift) <= 5
ok = ok and peak / 1024 <= 300
print("soak: " + ("ok" if ok else "NOT ok"))
sys.exit(0 if ok else 1)
PY
