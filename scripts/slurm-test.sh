#!/usr/bin/env bash
# `replan bench --slurm` against a real single-node Slurm: installs slurm-wlm and munge when
# missing (Debian packages), starts munged, slurmctld and slurmd with a configuration in a
# scratch folder, writes and submits a 2-shard array of a small grid, waits for it, merges the
# shards with `replan report` and checks that every cell is recorded exactly once.
# Needs root (the daemons). Stops every daemon and job it started, also on failure or Ctrl-C.
# Exit status 77: skipped (not root, or the packages are missing and cannot be installed).
# Usage: scripts/slurm-test.sh [REPLAN_EXECUTABLE]   (default build/replan)
# SLURM_TEST_TIMEOUT_S: how long to wait for the job (300 s); SLURM_TEST_KEEP=1: keep the
# scratch folder (configuration, daemon logs, results) after a pass too.
set -euo pipefail
started_s=$SECONDS
replan=$(realpath -e "${1:-$(dirname "$0")/../build/replan}" 2>/dev/null) || {
  echo "slurm-test: no replan executable at ${1:-build/replan}; build it first" >&2
  exit 1
}
job_timeout_s=${SLURM_TEST_TIMEOUT_S:-300}

if [ "$(id -u)" -ne 0 ]; then
  echo "slurm-test: skipped: needs root to run the Slurm and munge daemons" >&2
  exit 77
fi

# The packages, only if missing.
missing=()
for p in slurm-wlm munge; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "slurm-test: installing ${missing[*]}"
  apt_install() {
    DEBIAN_FRONTEND=noninteractive apt-get -o DPkg::Lock::Timeout=600 install -y -qq \
      --no-install-recommends "${missing[@]}" >/dev/null
  }
  if ! apt_install && ! { apt-get -o DPkg::Lock::Timeout=600 update -qq && apt_install; }; then
    echo "slurm-test: skipped: cannot install ${missing[*]} with apt-get" >&2
    exit 77
  fi
fi

scratch=$(mktemp -d /tmp/replan-slurm.XXXXXX)
results="$scratch/bench results"  # a space: the script's quoting is part of the test
export SLURM_CONF="$scratch/slurm.conf"
daemon_pids=()
munged_pid=""
job=""

# Cancels the job, stops the daemons this script started (by pid) and waits for them to go.
cleanup() {
  local status=$?
  set +e
  if [ -n "$job" ] && [ -n "$(squeue -h -j "$job" 2>/dev/null)" ]; then
    local pids
    pids=$(scontrol listpids "$job" 2>/dev/null | awk 'NR > 1 && $1 ~ /^[0-9]+$/ {print $1}')
    scancel "$job" 2>/dev/null || true
    for _ in $(seq 50); do [ -z "$(squeue -h -j "$job" 2>/dev/null)" ] && break; sleep 0.2; done
    for pid in $pids; do kill -9 "$pid" 2>/dev/null || true; done
  fi
  for pid in "${daemon_pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  for pid in "${daemon_pids[@]}"; do wait "$pid" 2>/dev/null || true; done
  if [ -n "$munged_pid" ]; then
    kill "$munged_pid" 2>/dev/null || true
    for _ in $(seq 50); do kill -0 "$munged_pid" 2>/dev/null || break; sleep 0.1; done
  fi
  if [ "$status" -eq 0 ] && [ -z "${SLURM_TEST_KEEP:-}" ]; then
    rm -rf "$scratch"
  else
    echo "slurm-test: the files are in $scratch" >&2
  fi
  exit "$status"
}
trap cleanup EXIT
trap 'exit 130' INT TERM

fail() {
  echo "slurm-test: $*" >&2
  for f in "$results"/slurm-*.out "$scratch"/slurmctld.log "$scratch"/slurmd.log; do
    [ -f "$f" ] && { echo "==== $f" >&2; tail -n 20 "$f" >&2; }
  done
  exit 1
}

# munge: the Slurm daemons authenticate with it; started only if it is not running.
if ! munge -n 2>/dev/null | unmunge >/dev/null 2>&1; then
  install -d -o munge -g munge -m 0755 /run/munge
  su -s /bin/sh munge -c munged
  munged_pid=$(cat /run/munge/munged.pid)
  munge -n | unmunge >/dev/null || fail "munged does not answer"
fi

node=$(hostname -s)
mkdir -p "$scratch/state" "$scratch/spool"
cat >"$SLURM_CONF" <<EOF
ClusterName=replan-test
SlurmctldHost=$node
SlurmctldPort=16817
SlurmdPort=16818
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MpiDefault=none
StateSaveLocation=$scratch/state
SlurmdSpoolDir=$scratch/spool
SlurmctldPidFile=$scratch/slurmctld.pid
SlurmdPidFile=$scratch/slurmd.pid
SlurmctldLogFile=$scratch/slurmctld.log
SlurmdLogFile=$scratch/slurmd.log
NodeName=$node CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=$node Default=YES MaxTime=INFINITE State=UP
EOF
# In the foreground of a background job, so that $! is the daemon's pid; they log to files.
slurmctld -D -f "$SLURM_CONF" >/dev/null 2>&1 &
daemon_pids+=($!)
slurmd -D -f "$SLURM_CONF" >/dev/null 2>&1 &
daemon_pids+=($!)
for _ in $(seq 150); do
  [ "$(sinfo -h -n "$node" -o %t 2>/dev/null)" = "idle" ] && break
  sleep 0.2
done
[ "$(sinfo -h -n "$node" -o %t 2>/dev/null)" = "idle" ] || fail "the node is not idle after 30 s"
echo "slurm-test: Slurm up ($((SECONDS - started_s)) s)"

# The grid of the bench tests' fast cells: 1 task x 2 methods x 2 seeds, in 2 shards.
"$replan" bench --tasks t5 --methods l2r,replan --seeds 2 --run-args "--max-model-calls 1" \
  --slurm 2 --out "$results"
job=$(sbatch --parsable "$results/bench.sbatch")
job=${job%%;*}
echo "slurm-test: submitted job $job"
waited_s=0
while [ -n "$(squeue -h -j "$job" 2>/dev/null)" ]; do
  [ "$waited_s" -ge "$job_timeout_s" ] && fail "job $job still runs after $job_timeout_s s"
  sleep 1
  waited_s=$((waited_s + 1))
done
states=$(scontrol -o show job "$job" | grep -o 'JobState=[A-Z_]*' | sort | uniq -c)
[ "$(scontrol -o show job "$job" | grep -c 'JobState=COMPLETED')" -eq 2 ] ||
  fail "the array tasks did not both complete: $states"

"$replan" report "$results" >/dev/null || fail "replan report failed"

# Every cell exactly once across the shards' records, two in each shard's file.
cells() {
  cat "$@" | while read -r line; do
    echo "$(grep -o '"task":"[^"]*"' <<<"$line") $(grep -o '"method":"[^"]*"' <<<"$line") \
$(grep -o '"seed":[0-9]*' <<<"$line")"
  done | sed 's/"[a-z]*"://g; s/"//g' | sort
}
for i in 0 1; do
  [ -f "$results/records-${i}of2.jsonl" ] || fail "shard $i wrote no records-${i}of2.jsonl"
  [ "$(cells "$results/records-${i}of2.jsonl" | wc -l)" -eq 2 ] ||
    fail "shard $i recorded $(cells "$results/records-${i}of2.jsonl" | wc -l) cells, not 2"
done
expected=$(printf '%s\n' "t5 l2r 0" "t5 l2r 1" "t5 replan 0" "t5 replan 1")
recorded=$(cells "$results"/records-*of2.jsonl)
[ "$recorded" = "$expected" ] || fail "recorded cells:"$'\n'"$recorded"$'\n'"expected:"$'\n'"$expected"
grep -q "l2r" "$results/table.md" && grep -q "replan" "$results/table.md" ||
  fail "table.md lacks a method's row"
[ -s "$results/table.csv" ] || fail "no table.csv"
echo "slurm-test: passed: 4 cells in 2 array tasks, each once; table.md written" \
  "($((SECONDS - started_s)) s in all)"
