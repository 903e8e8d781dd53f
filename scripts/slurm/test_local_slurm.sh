#!/usr/bin/env bash
# The Slurm path end to end on this machine: a real single-node Slurm (Debian's slurmctld,
# slurmd and munged, installed with apt-get if missing), loopback only, 2 CPUs, private
# config, state, sockets and ports under a temporary directory. Submits
# `amos run weights --quick` as a 2-task job array + the dependent merge job
# (scripts/slurm/submit.sh), waits (timeout), checks the merged results and stops the
# daemons it started. Needs root (the daemons run as root here).
#   scripts/slurm/test_local_slurm.sh [EXPERIMENT [amos run options...]]
# Environment: AMOS (default build/app/amos), TIMEOUT_S (default 1500), KEEP=1 keeps the
# temporary directory.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
amos="${AMOS:-$root/build/app/amos}"
timeout_s="${TIMEOUT_S:-1500}"
experiment="${1:-weights}"
shift || true
run_args=("$@")
[[ ${#run_args[@]} -gt 0 ]] || run_args=(--quick)
[[ -x "$amos" ]] || { echo "test_local_slurm: no amos at $amos (scripts/build.sh, or set AMOS)" >&2; exit 2; }
[[ $(id -u) -eq 0 ]] || { echo "test_local_slurm: run as root (the test starts slurmctld, slurmd and munged)" >&2; exit 2; }

if ! command -v slurmctld >/dev/null || ! command -v slurmd >/dev/null || ! command -v munged >/dev/null || ! command -v sbatch >/dev/null; then
  echo "test_local_slurm: installing slurm-wlm and munge (apt-get)"
  DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends slurm-wlm slurm-client munge >/dev/null ||
    { apt-get update >/dev/null && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends slurm-wlm slurm-client munge >/dev/null; }
fi

t="$(mktemp -d /tmp/amos-slurm.XXXXXX)"
chmod 755 "$t"
pids=()
cleanup() {
  local rc=$?
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  for p in "${pids[@]}"; do
    for _ in $(seq 50); do kill -0 "$p" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$p" 2>/dev/null || true
  done
  if [[ $rc -ne 0 ]]; then
    echo "--- slurmctld log"; tail -n 30 "$t/slurmctld.log" 2>/dev/null || true
    echo "--- slurmd log"; tail -n 30 "$t/slurmd.log" 2>/dev/null || true
    for f in "$t"/results/*.out; do [[ -f "$f" ]] && { echo "--- $f"; tail -n 20 "$f"; }; done
  fi
  if [[ "${KEEP:-0}" == 1 || $rc -ne 0 ]]; then echo "test_local_slurm: kept $t"; else rm -rf "$t"; fi
  exit $rc
}
trap cleanup EXIT

# Free ports on loopback for slurmctld and slurmd.
port() { python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1",0)); print(s.getsockname()[1])'; }
ctl_port=$(port)
d_port=$(port)
host="$(hostname -s)"

# munge: a private key, socket and daemon.
mkdir -p "$t/munge"
chmod 711 "$t/munge"
dd if=/dev/urandom of="$t/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$t/munge/munge.key"
munged --force --key-file="$t/munge/munge.key" --socket="$t/munge/munge.sock" --pid-file="$t/munge/munged.pid" \
  --log-file="$t/munge/munged.log" --seed-file="$t/munge/munged.seed" --foreground 2>"$t/munge/munged.stderr" &
pids+=($!)
for _ in $(seq 50); do [[ -S "$t/munge/munge.sock" ]] && break; sleep 0.1; done
[[ -S "$t/munge/munge.sock" ]] || { echo "test_local_slurm: munged did not start" >&2; exit 1; }

mkdir -p "$t/state" "$t/spool" "$t/results"
cat > "$t/slurm.conf" <<CONF
ClusterName=amoslocal
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctl_port
SlurmdPort=$d_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$t/munge/munge.sock
StateSaveLocation=$t/state
SlurmdSpoolDir=$t/spool
SlurmctldPidFile=$t/slurmctld.pid
SlurmdPidFile=$t/slurmd.pid
SlurmctldLogFile=$t/slurmctld.log
SlurmdLogFile=$t/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
ReturnToService=2
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SlurmctldTimeout=30
SlurmdTimeout=30
InactiveLimit=0
KillWait=5
NodeName=$host NodeAddr=127.0.0.1 CPUs=2 State=UNKNOWN
PartitionName=local Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$t/slurm.conf"
slurmctld -D -c -f "$SLURM_CONF" >"$t/slurmctld.out" 2>&1 &
pids+=($!)
slurmd -D -f "$SLURM_CONF" -N "$host" >"$t/slurmd.out" 2>&1 &
pids+=($!)

t0=$(date +%s)
echo "test_local_slurm: waiting for node $host (ports $ctl_port/$d_port, $t)"
for _ in $(seq 120); do
  state=$(sinfo -h -n "$host" -o %t 2>/dev/null || true)
  [[ "$state" == idle* ]] && break
  sleep 1
done
[[ "$state" == idle* ]] || { echo "test_local_slurm: node not idle (state '$state')" >&2; sinfo || true; exit 1; }

echo "test_local_slurm: submitting $experiment ${run_args[*]} in 2 shards + merge"
AMOS="$amos" "$here/submit.sh" "$experiment" 2 "$t/results" "${run_args[@]}"
deadline=$((t0 + timeout_s))
while [[ -n "$(squeue -h -o %i 2>/dev/null)" ]]; do
  if (($(date +%s) > deadline)); then
    echo "test_local_slurm: timeout after $timeout_s s" >&2
    squeue || true
    exit 1
  fi
  sleep 5
done
elapsed=$(($(date +%s) - t0))

m="$t/results/merged"
[[ -f "$m/manifest.json" ]] || { echo "test_local_slurm: no merged manifest (a shard or the merge failed)" >&2; exit 1; }
python3 - "$m" "$t/results" <<'PY'
import json, sys, os
m, base = sys.argv[1], sys.argv[2]
man = json.load(open(f"{m}/manifest.json"))
recs = [json.loads(l) for l in open(f"{m}/records.jsonl") if l.endswith("\n")]
keys = [r["key"] for r in recs]
assert man["complete"] is True, "merged manifest not complete"
assert len(keys) == len(set(keys)) == man["shard_runs"], (len(keys), man["shard_runs"])
shards = sorted(f["shard"] for f in man["merged_from"])
assert shards == ["0/2", "1/2"], shards
for k in (0, 1):
    sm = json.load(open(f"{base}/shard-{k}/manifest.json"))
    assert sm["config_hash"] == man["config_hash"]
    assert sm["complete"] is True
if man["experiment"] == "weights":
    w = json.load(open(f"{m}/weights.json"))
    assert len(w["cells"]) > 0
assert os.listdir(f"{m}/tables")
print(f"test_local_slurm: merged {len(keys)} runs of {man['experiment']} from shards {shards}: ok")
PY
echo "test_local_slurm: passed in $elapsed s (Slurm up to merged results)"
