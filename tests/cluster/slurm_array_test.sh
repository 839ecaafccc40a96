#!/usr/bin/env bash
# scripts/sweep-array.sbatch, unchanged, on a real single-node Slurm cluster
# started here: munged, slurmctld and slurmd on localhost with a generated
# slurm.conf, key and socket in a temporary directory (SLURM_CONF points the
# commands at it; /etc/slurm and /etc/munge are not read or written).
#  1. The array of 4 shards runs; sweep-merge of its files equals the
#     unsharded sweep but for wall_s.
#  2. Again, with shard 0 cancelled (scancel) once its OUT.partial holds a
#     row; the merge is refused; shard 0 resubmitted (sbatch --array=0)
#     resumes from its partial file, and the merge is exact again.
# Exits 77 (ctest SKIP) with the reason when the daemons cannot run here.
#   slurm_array_test.sh MMSIM_HEADLESS SWEEP_ARRAY_SBATCH
set -u
NAME=cluster.slurm_array
. "$(dirname "$0")/sweep_lib.sh"
BIN=$(realpath "$1")
SCRIPT=$(realpath "$2")

for tool in munged slurmctld slurmd sbatch squeue scancel scontrol sinfo; do
  command -v "$tool" >/dev/null ||
    skip "no $tool on PATH (Debian packages slurmctld, slurmd, slurm-client and munge: scripts/install-deps.sh test)"
done

# The socket directory must be searchable by all (munged checks).
T=$(mktemp -d "${TMPDIR:-/tmp}/mmsim-slurm-test.XXXXXX")
chmod 755 "$T"
mkdir -m 700 "$T/key" && mkdir -m 755 "$T/run" && mkdir "$T/state" "$T/spool" "$T/log"
pids=()
cleanup() {
  local status=$?
  if [ "$status" -ne 0 ] && [ "$status" -ne 77 ]; then
    echo "$NAME: the daemons' last log lines:"
    tail -n 8 "$T"/log/*.log 2>/dev/null
  fi
  # Jobs first (their slurmstepd processes end with them), then the daemons.
  if [ -n "${SLURM_CONF:-}" ] && [ "${#pids[@]}" -gt 1 ]; then
    scancel --quiet --partition=mmsim 2>/dev/null
    for _ in $(seq 100); do
      [ -z "$(squeue -h -o %i 2>/dev/null)" ] && break
      sleep 0.1
    done
  fi
  local p
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null; done
  for p in "${pids[@]}"; do wait "$p" 2>/dev/null; done
  rm -rf "$T"
}
trap cleanup EXIT
trap 'exit 1' INT TERM

# Two free TCP ports on localhost (nothing answers there).
port_free() { ! (exec 3<>"/dev/tcp/127.0.0.1/$1") 2>/dev/null; }
base=$((20000 + $$ % 20000))
while ! port_free "$base" || ! port_free $((base + 1)); do base=$((base + 2)); done

user=$(id -un)
cpus=$(nproc)
head -c 1024 /dev/urandom >"$T/key/munge.key" && chmod 600 "$T/key/munge.key"
cat >"$T/slurm.conf" <<EOF
ClusterName=mmsimtest
SlurmctldHost=localhost
SlurmctldPort=$base
SlurmdPort=$((base + 1))
SlurmUser=$user
SlurmdUser=$user
AuthType=auth/munge
AuthInfo=socket=$T/run/munge.socket
CredType=cred/munge
StateSaveLocation=$T/state
SlurmdSpoolDir=$T/spool
SlurmctldPidFile=$T/run/slurmctld.pid
SlurmdPidFile=$T/run/slurmd.pid
SlurmctldLogFile=$T/log/slurmctld.log
SlurmdLogFile=$T/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SlurmdParameters=config_overrides
ReturnToService=2
MpiDefault=none
MailProg=/bin/true
KillWait=2
NodeName=mmsimnode NodeHostname=localhost NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=mmsim Nodes=mmsimnode Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF=$T/slurm.conf

log_tail() { tail -n 5 "$T"/log/*.log 2>/dev/null | grep -i -e error -e fatal | tail -n 3 | tr '\n' ' '; }
munged --foreground --key-file="$T/key/munge.key" --socket="$T/run/munge.socket" --pid-file="$T/run/munged.pid" \
  --log-file="$T/log/munged.log" --seed-file="$T/key/munged.seed" 2>>"$T/log/munged.err" &
pids+=($!)
for _ in $(seq 50); do
  [ -S "$T/run/munge.socket" ] && break
  sleep 0.1
done
[ -S "$T/run/munge.socket" ] || skip "munged did not start: $(cat "$T/log/munged.err") $(tail -n 2 "$T/log/munged.log")"
slurmctld -D -i 2>>"$T/log/slurmctld.err" &
pids+=($!)
slurmd -D -N mmsimnode 2>>"$T/log/slurmd.err" &
pids+=($!)
for _ in $(seq 200); do
  state=$(sinfo -h -n mmsimnode -o %T 2>/dev/null)
  [ "$state" = idle ] && break
  for p in "${pids[@]}"; do kill -0 "$p" 2>/dev/null || break 2; done
  sleep 0.1
done
[ "$state" = idle ] ||
  skip "slurmctld and slurmd did not come up (node state '$state'): $(log_tail) $(cat "$T"/log/*.err 2>/dev/null | tail -n 2)"
note "single-node Slurm up ($(sinfo -V), $cpus CPUs, ports $base and $((base + 1)))"

# A trivial job first: when even that cannot run (slurmstepd needs what the
# machine does not give), skip; every later failure is the test's.
probe=$(cd "$T" && sbatch --parsable --output=probe.out --wrap "echo probe ran" 2>&1) ||
  skip "sbatch cannot submit here: $probe"
for _ in $(seq 200); do
  [ -z "$(squeue -h -j "$probe" -o %i 2>/dev/null)" ] && break
  sleep 0.1
done
grep -q -x "probe ran" "$T/probe.out" 2>/dev/null ||
  skip "slurmd cannot run a job here (job $probe: $(scontrol -o show job "$probe" 2>&1 | grep -o 'JobState=[A-Z]*'),"\
    "$(log_tail))"

run_reference "$BIN" "$T/reference.csv"
note "the unsharded sweep done"

# The array's environment, passed on by sbatch --export.
exports="ALL,MMSIM_HEADLESS=$BIN,SWEEP_OUT=results"
# Sets JOB to the job id.
submit() { # DIR sbatch-options...
  local dir=$1
  shift
  JOB=$(cd "$dir" && sbatch --parsable --cpus-per-task=1 --output=slurm-%A_%a.out --export="$exports" "$@" \
    "$SCRIPT" 2>"$dir/sbatch.err") || fail "sbatch $* failed: $(cat "$dir/sbatch.err")"
}
# Waits until no element of JOB is pending or running.
wait_job() { # JOB SECONDS
  local deadline=$(($(date +%s) + $2))
  while [ -n "$(squeue -h -j "$1" -o %i 2>/dev/null)" ]; do
    [ "$(date +%s)" -lt "$deadline" ] || fail "job $1 still queued or running after $2 s: $(squeue -h -j "$1")"
    sleep 0.5
  done
}
# The state of array element JOB_TASK (Slurm keeps finished jobs for MinJobAge, 300 s).
job_state() { scontrol -o show job "$1" | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p' | head -n 1; }
expect_completed() { # JOB TASK...
  local job=$1 task state
  shift
  for task in "$@"; do
    state=$(job_state "${job}_$task")
    [ "$state" = COMPLETED ] || fail "array task ${job}_$task ended $state: $(cat "$dir"/slurm-"$job"_"$task".out)"
  done
}

# 1. The whole array.
dir=$T/whole
mkdir "$dir"
submit "$dir" --array=0-$((SWEEP_SHARDS - 1))
job=$JOB
wait_job "$job" 45
note "array $job done"
expect_completed "$job" $(seq 0 $((SWEEP_SHARDS - 1)))
merge_and_compare "$BIN" "$dir" "$T/reference.csv" "the whole array"

# 2. Task 0 cancelled midway, resubmitted with the same script (--resume).
dir=$T/killed
mkdir "$dir"
submit "$dir" --array=0-$((SWEEP_SHARDS - 1))
job=$JOB
wait_rows "$dir/results-0.csv.partial" 1 30
note "cancelling ${job}_0"
scancel "${job}_0" || fail "scancel ${job}_0 failed"
for _ in $(seq 100); do
  [ "$(job_state "${job}_0")" = CANCELLED ] && [ -z "$(squeue -h -j "${job}_0" -o %i)" ] && break
  sleep 0.1
done
[ "$(job_state "${job}_0")" = CANCELLED ] || fail "task ${job}_0 is $(job_state "${job}_0") after scancel"
check_killed_midway "$dir/results-0.csv"
note "${job}_0 cancelled"
wait_job "$job" 45
note "array $job done"
expect_completed "$job" $(seq 1 $((SWEEP_SHARDS - 1)))
"$BIN" sweep-merge "$dir/merged.csv" "$dir"/results-*.csv 2>/dev/null &&
  fail "sweep-merge accepted the shards with shard 0 missing"
submit "$dir" --array=0
again=$JOB
wait_job "$again" 45
note "array $again done"
expect_completed "$again" 0
grep -q -F "sweep: resuming results-0.csv.partial at row $KEPT ($KEPT rows kept)" "$dir/slurm-${again}_0.out" ||
  fail "the resubmitted task did not resume at row $KEPT: $(cat "$dir/slurm-${again}_0.out")"
merge_and_compare "$BIN" "$dir" "$T/reference.csv" "after the cancelled task was resubmitted"

echo "$NAME: PASS (4 array tasks merged equal the unsharded sweep of $SWEEP_SAMPLES samples;" \
  "task ${job}_0 cancelled after $KEPT of $SHARD_ROWS rows, resubmitted as $again, resumed at row $KEPT, merged exact)"
exit 0
