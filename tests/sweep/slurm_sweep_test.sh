#!/usr/bin/env bash
# A real single-node Slurm cluster on localhost (munged, slurmctld, slurmd from Debian's munge and
# slurm-wlm, a generated slurm.conf, every state/spool/log/pid file in a temporary folder, ports
# off the defaults), a sweep through `stereovp sweep --backend slurm`, and its results.csv compared
# with the local backend's (all columns but wall_s). The daemons started here are stopped by their
# pids on every exit. If they cannot start, the test fails with their logs; it never skips.
# Usage: slurm_sweep_test.sh STEREOVP SPEC     (as root: munged runs as the munge user)
set -euo pipefail
BIN=$1 SPEC=$2
T=$(mktemp -d /tmp/stereovp_slurm.XXXXXX)
chmod 755 "$T"
PIDS=()

stop_daemons() {
  for pidfile in "$T/slurmd.pid" "$T/slurmctld.pid" "$T/munge/munged.pid"; do
    [ -s "$pidfile" ] && kill "$(cat "$pidfile" 2>/dev/null)" 2>/dev/null || true
  done
  for pidfile in "$T/slurmd.pid" "$T/slurmctld.pid" "$T/munge/munged.pid"; do
    [ -s "$pidfile" ] || continue
    for _ in $(seq 50); do kill -0 "$(cat "$pidfile" 2>/dev/null)" 2>/dev/null || break; sleep 0.1; done
  done
}
fail() {
  echo "slurm_sweep_test: FAIL: $*" >&2
  for log in "$T"/munge/munged.log "$T"/log/*.log "$T"/out/*/slurm/task_*.log "$T"/out/*/slurm/sbatch.err; do
    [ -f "$log" ] && { echo "--- $log" >&2; tail -n 30 "$log" >&2; }
  done
  exit 1
}
trap 'stop_daemons; rm -rf "$T"' EXIT

for tool in munged slurmctld slurmd sbatch sinfo; do
  command -v "$tool" >/dev/null || PATH="$PATH:/usr/sbin"
  command -v "$tool" >/dev/null || fail "$tool not installed (scripts/setup.sh installs munge and slurm-wlm)"
done
[ "$(id -u)" -eq 0 ] || fail "must run as root (munged runs as the munge user, slurmd as root)"

# munge: its own socket in the temporary folder, the packaged key.
mkdir -p "$T/munge" "$T/state" "$T/spool" "$T/log" "$T/out"
chown munge:munge "$T/munge"
chmod 755 "$T/munge"
runuser -u munge -- munged --socket="$T/munge/munge.socket" --pid-file="$T/munge/munged.pid" \
  --log-file="$T/munge/munged.log" --seed-file="$T/munge/munged.seed" --key-file=/etc/munge/munge.key \
  || fail "munged did not start"

HOST=$(hostname -s)
PORT=$((47000 + RANDOM % 2000))
cat >"$T/slurm.conf" <<EOF
ClusterName=stereovp-test
SlurmctldHost=$HOST
SlurmctldPort=$PORT
SlurmdPort=$((PORT + 1))
AuthType=auth/munge
AuthInfo=socket=$T/munge/munge.socket
CredType=cred/munge
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$T/state
SlurmdSpoolDir=$T/spool
SlurmctldPidFile=$T/slurmctld.pid
SlurmdPidFile=$T/slurmd.pid
SlurmctldLogFile=$T/log/slurmctld.log
SlurmdLogFile=$T/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
MpiDefault=none
ReturnToService=2
NodeName=$HOST CPUs=$(nproc) RealMemory=$(($(awk '/^MemTotal/ {print $2}' /proc/meminfo) / 1024 * 9 / 10)) State=UNKNOWN
PartitionName=test Nodes=$HOST Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF=$T/slurm.conf
slurmctld -f "$SLURM_CONF" || fail "slurmctld did not start"
slurmd -f "$SLURM_CONF" || fail "slurmd did not start"
for _ in $(seq 100); do
  state=$(sinfo -h -N -o %T 2>/dev/null || true)
  [ "$state" = "idle" ] && break
  sleep 0.2
done
[ "$state" = "idle" ] || fail "the node did not come up idle (sinfo: '$state')"
echo "slurm_sweep_test: cluster up on $HOST:$PORT" >&2

cd "$T"
start=$(date +%s.%N)
rc=0
"$BIN" sweep "$SPEC" --out "$T/out/slurm" --backend slurm --jobs "$(nproc)" >"$T/slurm.stdout" 2>"$T/slurm.stderr" || rc=$?
[ $rc -eq 0 ] || { cat "$T/slurm.stdout" "$T/slurm.stderr" >&2; fail "the Slurm sweep exited with $rc"; }
slurm_s=$(echo "$(date +%s.%N) - $start" | bc)
start=$(date +%s.%N)
"$BIN" sweep "$SPEC" --out "$T/out/local" --backend local --jobs "$(nproc)" >"$T/local.stdout" 2>"$T/local.stderr" \
  || { cat "$T/local.stderr" >&2; fail "the local sweep failed"; }
local_s=$(echo "$(date +%s.%N) - $start" | bc)

[ -f "$T/out/slurm/slurm/sweep.sbatch" ] || fail "no sbatch script written"
grep -q '^#SBATCH --array=0-' "$T/out/slurm/slurm/sweep.sbatch" || fail "the script is not a job array"
ls "$T"/out/slurm/slurm/task_*.log >/dev/null 2>&1 || fail "no Slurm task ran (no task logs)"
rows=$(($(wc -l <"$T/out/local/results.csv") - 1))
[ "$rows" -ge 12 ] || fail "only $rows points"
# Every column but the last (wall_s) must agree.
diff <(sed 's/,[^,]*$//' "$T/out/local/results.csv") <(sed 's/,[^,]*$//' "$T/out/slurm/results.csv") >&2 \
  || fail "results.csv differs between the local and the Slurm backend"
echo "slurm_sweep_test: $rows points, results identical; Slurm $slurm_s s, local $local_s s" >&2
