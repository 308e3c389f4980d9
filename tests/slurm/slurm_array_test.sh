#!/usr/bin/env bash
# A Monte Carlo study as a 4-task Slurm job array plus the dependent merge job, on a real
# single-node Slurm cluster brought up here: the merged tables must equal the unsharded run's
# byte for byte. The Slurm scripts are the ones in doc/cluster.md, extracted from the page.
# Usage: slurm_array_test.sh AGTRACK_BINARY SOURCE_DIR
set -euo pipefail

agtrack=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
source_dir=$2
deadline_s=100  # ctest's TIMEOUT (120 s) is the backstop
start_s=$SECONDS

say() { echo "slurm test: $*"; }
fail() {
  echo "slurm test: FAILED: $*" >&2
  exit 1
}

for tool in slurmctld slurmd sbatch squeue scontrol scancel sinfo munged mungekey setpriv; do
  command -v "$tool" >/dev/null || fail "'$tool' not found (bash .ci/install-deps installs slurm-wlm and munge)"
done
[ "$(id -u)" -eq 0 ] || fail "must run as root (SlurmUser=root; CI runs as root)"

tmp=$(mktemp -d "${TMPDIR:-/tmp}/agtrack-slurm.XXXXXX")
chmod 755 "$tmp"  # munged requires every folder above its socket to be searchable by all
pids=()
jobs_to_cancel=""
export SLURM_CONF=$tmp/slurm.conf

cleanup() {
  local code=$?
  trap - EXIT INT TERM
  if [ -n "$jobs_to_cancel" ]; then scancel $jobs_to_cancel >/dev/null 2>&1 || true; fi
  for pid in "${pids[@]}"; do kill -TERM "$pid" 2>/dev/null || true; done
  for pid in "${pids[@]}"; do
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -KILL "$pid" 2>/dev/null || true
    wait "$pid" 2>/dev/null || true
  done
  if [ "$code" -ne 0 ]; then
    for log in "$tmp"/log/* "$tmp"/sharded/logs/*.out; do
      [ -f "$log" ] && { echo "--- $log (last 30 lines)"; tail -n 30 "$log"; }
    done
  fi
  if [ -n "${AGTRACK_KEEP_SLURM_TMP:-}" ]; then echo "slurm test: kept $tmp"; else rm -rf "$tmp"; fi
  exit "$code"
}
trap cleanup EXIT
trap 'fail "interrupted"' INT TERM

# Runs a daemon in the foreground as our child, its output in log/; it gets SIGKILL if this
# script dies first.
daemon() {
  setpriv --pdeathsig KILL "$@" >"$tmp/log/$1.out" 2>&1 &
  pids+=($!)
}

time_left() { echo $((deadline_s - (SECONDS - start_s))); }

# Waits until "$@" succeeds, at most $1 seconds (and never past the deadline).
wait_for() {
  local limit=$1 what=$2
  shift 2
  local until=$((SECONDS + limit))
  until "$@" >/dev/null 2>&1; do
    [ "$SECONDS" -lt "$until" ] && [ "$(time_left)" -gt 0 ] || fail "timed out waiting for $what"
    sleep 0.2
  done
}

free_port() {
  local port
  for _ in $(seq 100); do
    port=$((20000 + RANDOM % 40000))
    (exec 3<>"/dev/tcp/127.0.0.1/$port") 2>/dev/null || { echo "$port"; return; }
  done
  fail "no free port found"
}

# --- munge: a key of our own and a daemon on a private socket
mkdir -m 700 "$tmp/munge"
mkdir -m 755 "$tmp/run"
mkdir -p "$tmp/state" "$tmp/spool" "$tmp/log"
mungekey --create --keyfile="$tmp/munge/munge.key" >/dev/null
daemon munged --foreground --socket="$tmp/run/munge.socket" --key-file="$tmp/munge/munge.key" \
  --pid-file="$tmp/run/munged.pid" --seed-file="$tmp/munge/munged.seed" \
  --log-file="$tmp/log/munged.log"
wait_for 10 "munged" test -S "$tmp/run/munge.socket"

# --- slurm.conf: controller and node on 127.0.0.1, everything in the temporary folder
ctld_port=$(free_port)
slurmd_port=$(free_port)
[ "$slurmd_port" != "$ctld_port" ] || slurmd_port=$((ctld_port + 1))
node=agtrack-test-node
hardware=$(slurmd -C | head -n 1 | sed 's/^NodeName=[^ ]* //')
cat >"$SLURM_CONF" <<CONF
ClusterName=agtrack-test
SlurmctldHost=$(hostname -s)(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$tmp/run/munge.socket
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/run/slurmctld.pid
SlurmdPidFile=$tmp/run/slurmd.pid
SlurmctldLogFile=$tmp/log/slurmctld.log
SlurmdLogFile=$tmp/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SwitchType=switch/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
MailProg=/bin/true
NodeName=$node NodeHostname=$(hostname -s) NodeAddr=127.0.0.1 $hardware State=UNKNOWN
PartitionName=test Nodes=$node Default=YES MaxTime=INFINITE State=UP
CONF

daemon slurmctld -D -f "$SLURM_CONF"
daemon slurmd -D -f "$SLURM_CONF" -N "$node"
node_idle() { [ "$(sinfo -h -n "$node" -o %T)" = idle ]; }
wait_for 30 "the node to come up idle (sinfo)" node_idle
slurm_version=$(slurmctld -V)
munge_version=$(munged -V | cut -d' ' -f1)
say "$slurm_version up: slurmctld on 127.0.0.1:$ctld_port, slurmd '$node' ($hardware)," \
  "$munge_version on $tmp/run/munge.socket, after $((SECONDS - start_s)) s"

# --- the Slurm scripts of doc/cluster.md
mkdir "$tmp/scripts"
for name in agtrack-shard.sbatch agtrack-merge.sbatch agtrack-submit.sh; do
  awk -v title="\`$name\`:" '
    $0 == title { found = 1; next }
    found && $0 == "```bash" { inside = 1; next }
    inside && $0 == "```" { exit }
    inside { print }' "$source_dir/doc/cluster.md" >"$tmp/scripts/$name"
  [ -s "$tmp/scripts/$name" ] || fail "no script '$name' in doc/cluster.md"
  chmod +x "$tmp/scripts/$name"
done

# --- a small Monte Carlo study: unsharded here, and as 4 shards + merge on Slurm
study=(montecarlo --runs 8 --random-phase --noise --set simulation.duration_s=2
  --set metrics.steady_state_start_s=1 --set output.record_timing=false)
export PATH=$(dirname "$agtrack"):$PATH  # the jobs inherit it: `agtrack` is this build's
cd "$tmp"
submitted=$("$tmp/scripts/agtrack-submit.sh" 4 "$tmp/sharded" "${study[@]}")
echo "$submitted"
array_job=$(sed -n 's/.*array job \([0-9]*\) .*/\1/p' <<<"$submitted")
merge_job=$(sed -n 's/.*merge job \([0-9]*\) .*/\1/p' <<<"$submitted")
[ -n "$array_job" ] && [ -n "$merge_job" ] || fail "cannot read the job ids"
jobs_to_cancel="$array_job $merge_job"
agtrack "${study[@]}" --quiet --out "$tmp/single" >/dev/null || fail "the unsharded run failed"

merge_state() { scontrol show job "$merge_job" | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p'; }
merge_done() {
  local state
  state=$(merge_state)
  if scontrol show job "$merge_job" | grep -q 'Reason=DependencyNeverSatisfied'; then
    fail "a shard failed: the merge job can never start"
  fi
  [ "$state" = COMPLETED ] || [ "$state" = FAILED ] || [ "$state" = CANCELLED ] ||
    [ "$state" = TIMEOUT ] || [ "$state" = NODE_FAIL ] || [ "$state" = OUT_OF_MEMORY ]
}
until merge_done; do
  [ "$(time_left)" -gt 0 ] || fail "timed out waiting for the jobs (merge job: $(merge_state))"
  sleep 0.5
done
jobs_to_cancel=""
[ "$(merge_state)" = COMPLETED ] || fail "merge job $merge_job ended $(merge_state)"
task_states=$(scontrol show job "$array_job" | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p' | sort | uniq -c | xargs)
[ "$task_states" = "4 COMPLETED" ] || fail "array tasks: $task_states"
for i in 0 1 2 3; do
  grep -q "shard $i/4 of the montecarlo" "$tmp/sharded/logs/shard-$i.out" ||
    fail "shard $i's log does not show its run"
done

for table in montecarlo.md montecarlo.csv montecarlo_runs.csv; do
  cmp "$tmp/single/$table" "$tmp/sharded/$table" || fail "$table differs from the unsharded run"
done
say "PASSED on real Slurm ($slurm_version, $munge_version): array job $array_job" \
  "(4 tasks: $task_states) and merge job $merge_job (afterok) merged montecarlo.md," \
  "montecarlo.csv and montecarlo_runs.csv byte-identical to the unsharded run;" \
  "$((SECONDS - start_s)) s"
