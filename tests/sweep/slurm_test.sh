#!/usr/bin/env bash
# ctest sweep.slurm: a one-node Slurm cluster on localhost (Debian's slurm-wlm
# and munge), started in a temporary directory with a generated slurm.conf
# and munge key, runs a sweep as a 4-shard job array (`sbatch --wait`); the
# merged table must equal the one of a local `--jobs 2` run of the same sweep
# byte for byte (every run is deterministic, and the table leaves out wall
# times). Every daemon started here is stopped on any exit (trap). Skips
# (exit 77) only when slurm-wlm or munge is not installed.
# usage: slurm_test.sh WAVETANK_CLI SWEEP_FILE
set -uo pipefail
CLI="$1"
SWEEP="$2"
for tool in slurmctld slurmd sbatch sinfo scancel munged mungekey; do
  if ! command -v "$tool" >/dev/null 2>&1; then
    echo "SKIP: $tool not found: install slurm-wlm and munge (the wavetank script's PACKAGES) to run this test"
    exit 77
  fi
done

# a short path: Slurm and munge put unix sockets here (108 bytes at most)
T="$(mktemp -d /tmp/wavetank-slurm.XXXXXX)"
PIDS=()
cleanup() {
  local rc=$?
  if [ -f "$T/slurm.conf" ]; then SLURM_CONF="$T/slurm.conf" scancel --quiet --full --user="$(id -un)" 2>/dev/null; fi
  local p
  for p in "${PIDS[@]}"; do kill "$p" 2>/dev/null; done
  for p in "${PIDS[@]}"; do
    for _ in $(seq 50); do kill -0 "$p" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$p" 2>/dev/null
  done
  if [ "$rc" -ne 0 ]; then
    for log in "$T"/*.log "$T"/*.out "$T"/slurm_out/slurm/*.log; do
      [ -f "$log" ] && { echo "---- $log (last lines)"; tail -n 20 "$log"; }
    done
  fi
  rm -rf "$T"
  exit "$rc"
}
trap cleanup EXIT
trap 'exit 130' INT TERM
fail() { echo "FAIL: $*"; exit 1; }

free_port() { python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'; }
USER_NAME="$(id -un)"
mkdir -p "$T/state" "$T/spool"

# munge: its own key and socket, nothing of the system's touched
mungekey --create --keyfile="$T/munge.key" || fail "mungekey --create"
chmod 600 "$T/munge.key"
munged -F --force --socket="$T/munge.sock" --key-file="$T/munge.key" --pid-file="$T/munged.pid" \
  --log-file="$T/munged.log" --seed-file="$T/munge.seed" > "$T/munged.out" 2>&1 &
PIDS+=($!)
for _ in $(seq 50); do [ -S "$T/munge.sock" ] && break; sleep 0.1; done
[ -S "$T/munge.sock" ] || fail "munged did not start"

# the node as slurmd sees this machine (real CPU count and memory)
NODE="$(slurmd -C | head -n 1 | sed -e 's/^NodeName=[^ ]*//' -e 's/UpTime=.*//')"
cat > "$T/slurm.conf" <<CONF
ClusterName=wavetank
SlurmctldHost=localhost
SlurmctldPort=$(free_port)
SlurmdPort=$(free_port)
SlurmUser=$USER_NAME
SlurmdUser=$USER_NAME
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$T/munge.sock
StateSaveLocation=$T/state
SlurmdSpoolDir=$T/spool
SlurmctldPidFile=$T/slurmctld.pid
SlurmdPidFile=$T/slurmd.pid
SlurmctldLogFile=$T/slurmctld.log
SlurmdLogFile=$T/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
ReturnToService=2
SchedulerType=sched/backfill
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
NodeName=localhost NodeAddr=127.0.0.1 $NODE State=UNKNOWN
PartitionName=wavetank Nodes=localhost Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$T/slurm.conf"
slurmctld -D -i -f "$T/slurm.conf" > "$T/slurmctld.out" 2>&1 &
PIDS+=($!)
slurmd -D -N localhost -f "$T/slurm.conf" > "$T/slurmd.out" 2>&1 &
PIDS+=($!)
state=""
for _ in $(seq 300); do
  state="$(sinfo -h -n localhost -o %T 2>/dev/null | head -n 1)"
  [ "$state" = "idle" ] && break
  sleep 0.1
done
[ "$state" = "idle" ] || fail "the node did not come up (state '$state')"

# the sweep as a 4-shard array, then the same sweep locally
"$CLI" sweep "$SWEEP" --out "$T/slurm_out" --slurm --shards 4 --quiet > "$T/script_path" || fail "sweep --slurm"
grep -q -- '--array=0-3' "$T/slurm_out/sweep.sbatch" || fail "the job script is not a 4-task array"
timeout 150 sbatch --wait --quiet "$T/slurm_out/sweep.sbatch" || fail "sbatch --wait: the array did not complete"
for k in 0 1 2 3; do [ -f "$T/slurm_out/slurm/shard-$k.log" ] || fail "shard $k left no log: it did not run"; done
"$CLI" sweep --merge "$T/slurm_out" > /dev/null || fail "merge of the Slurm run"
"$CLI" sweep "$SWEEP" --out "$T/local" --jobs 2 --quiet || fail "the local --jobs 2 run"
"$CLI" sweep --merge "$T/local" > /dev/null || fail "merge of the local run"
rows="$(($(wc -l < "$T/local/merged.csv") - 1))"
[ "$rows" -ge 4 ] || fail "the local table has $rows rows"
cmp "$T/slurm_out/merged.csv" "$T/local/merged.csv" || {
  diff "$T/slurm_out/merged.csv" "$T/local/merged.csv" | head -n 20
  fail "the Slurm and the local tables differ"
}
echo "sweep.slurm: $rows runs in 4 Slurm shards, table identical to the local --jobs 2 run"
