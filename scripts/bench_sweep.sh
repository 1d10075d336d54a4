#!/usr/bin/env bash
# The sweep machinery's cost (docs/sweeps.md): a contention sweep of 10 grid points x COUNT random
# samples (default 100: 1000 points of 1 camera frame) with --jobs 1 and with --jobs 2, and the
# same points as bare `stereovp contention` runs one after another (the command lines --dry-run
# writes). Prints wall times, the speed-up of 2 workers, the overhead per point and whether the
# two sweeps' results agree. On a shared machine run it in a quiet minute.
# Usage: scripts/bench_sweep.sh [COUNT]     (BIN=... picks another binary)
set -euo pipefail
cd "$(dirname "$0")/.."
COUNT=${1:-100}
BIN=$(realpath "${BIN:-build/bin/stereovp}")
LOAD=$(cut -d' ' -f1-3 /proc/loadavg)
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
python3 - "$COUNT" >"$T/spec.json" <<'PY'
import json, sys
print(json.dumps({"command": "contention", "description": "sweep benchmark", "base": {"frames": 1},
    "grid": {"memory.fifo_depth": [16, 32, 64, 128, 256], "memory.policy": ["self-initiating", "request"]},
    "random": {"count": int(sys.argv[1]), "seed": 1,
               "keys": {"clocks.sram_mhz": {"uniform": [30, 60], "step": 0.1},
                        "camera.right.phase_us": {"uniform": [0, 23000], "step": 0.5}}},
    "metrics": ["words_lost", "busy_fraction"]}))
PY
"$BIN" sweep "$T/spec.json" --out "$T/plan" --dry-run >/dev/null
N=$(wc -l <"$T/plan/commands.txt")
# The bare runs: the same command lines, their JSON to one scratch file, no sweep around them.
sed -E "s|^stereovp |$BIN |; s|--json [^ ]+|--json $T/bare.json|; s|$| \|\| true|" "$T/plan/commands.txt" >"$T/bare.sh"
# wall s, CPU s (user + sys, the children's included) of a command
measure() { /usr/bin/time -f "%e %U %S" -o "$T/time" "$@" >/dev/null 2>"$T/err"; awk '{printf "%s %.2f", $1, $2 + $3}' "$T/time"; }
read -r w1 c1 <<<"$(measure "$BIN" sweep "$T/spec.json" --out "$T/j1" --jobs 1)"
read -r w2 c2 <<<"$(measure "$BIN" sweep "$T/spec.json" --out "$T/j2" --jobs 2)"
read -r wb cb <<<"$(measure bash "$T/bare.sh")"
same=no
cmp -s <(sed 's/,[^,]*$//' "$T/j1/results.csv") <(sed 's/,[^,]*$//' "$T/j2/results.csv") && same=yes
per() { echo "($1) * 1000 / $N" | bc -l; }
printf 'points %d (load average before: %s)\n' "$N" "$LOAD"
printf '%-10s %8.1f s wall %8.1f s CPU  (%6.1f ms wall, %6.1f ms CPU per point)\n' \
  "--jobs 1" "$w1" "$c1" "$(per "$w1")" "$(per "$c1")" \
  "--jobs 2" "$w2" "$c2" "$(per "$w2")" "$(per "$c2")" \
  "bare runs" "$wb" "$cb" "$(per "$wb")" "$(per "$cb")"
printf 'speed-up of --jobs 2 over --jobs 1: %.2f\n' "$(echo "$w1 / $w2" | bc -l)"
printf 'sweep overhead per point: %.1f ms wall, %.1f ms CPU (jobs 1 - bare)\n' \
  "$(per "$w1 - $wb")" "$(per "$c1 - $cb")"
printf 'results of --jobs 1 and --jobs 2 identical: %s\n' "$same"
