#!/usr/bin/env bash
# scripts/sweep-array.sbatch, unchanged, as the 4 tasks of an array run by
# GNU parallel on this machine (each job sets SLURM_ARRAY_TASK_ID, as Slurm
# would), as docs/sweeps-on-clusters.md shows it:
#  1. The 4 shards merged with sweep-merge equal the unsharded sweep but for
#     wall_s.
#  2. Again, with shard 0 killed (SIGKILL) once its OUT.partial holds a row;
#     parallel reports the job failed, the merge is refused; the same command
#     with --resume-failed runs shard 0 again, which resumes from its partial
#     file, and the merge is exact again.
#   parallel_array_test.sh MMSIM_HEADLESS SWEEP_ARRAY_SBATCH
set -u
NAME=cluster.parallel_array
. "$(dirname "$0")/sweep_lib.sh"
BIN=$(realpath "$1")
SCRIPT=$(realpath "$2")
command -v parallel >/dev/null || fail "no GNU parallel on PATH (Debian package parallel: scripts/install-deps.sh test)"

T=$(mktemp -d "${TMPDIR:-/tmp}/mmsim-parallel-test.XXXXXX")
runner=
cleanup() {
  if [ -n "$runner" ]; then
    kill "$runner" 2>/dev/null
    kill -KILL $(pids_with_argument "$T/") 2>/dev/null
    wait "$runner" 2>/dev/null
  fi
  rm -rf "$T"
}
trap cleanup EXIT
trap 'exit 1' INT TERM
# parallel keeps its state under $HOME/.parallel: here, not in the user's home.
export HOME=$T
export MMSIM_HEADLESS=$BIN

# The processes with an argument that starts with PREFIX: the sweeps this
# test started, found by their --out path under its temporary directory.
pids_with_argument() { # PREFIX
  local f arg args
  for f in /proc/[0-9]*/cmdline; do
    mapfile -d '' args 2>/dev/null <"$f" || continue
    for arg in "${args[@]}"; do
      if [ "${arg#"$1"}" != "$arg" ]; then
        f=${f#/proc/}
        echo "${f%/cmdline}"
        break
      fi
    done
  done
}

run_reference "$BIN" "$T/reference.csv"
note "the unsharded sweep done"

# The documented command (2 jobs at a time here), with the sweep's sizes
# from the environment; the shards' messages collect in DIR/parallel.err.
array() { # DIR parallel-options...
  local dir=$1
  shift
  (cd "$dir" && seq 0 $((SWEEP_SHARDS - 1)) | SWEEP_OUT=$dir/results \
    parallel -j 2 --joblog jobs.log "$@" SLURM_ARRAY_TASK_ID={} SLURM_CPUS_PER_TASK=1 "$SCRIPT" 2>>"$dir/parallel.err")
}

# 1. The whole array.
dir=$T/whole
mkdir "$dir"
array "$dir" || fail "parallel exited $?: $(cat "$dir/parallel.err")"
merge_and_compare "$BIN" "$dir" "$T/reference.csv" "the whole array"

# 2. Shard 0 killed midway, then the failed job run again.
dir=$T/killed
mkdir "$dir"
array "$dir" &
runner=$!
wait_rows "$dir/results-0.csv.partial" 1 30
pid=$(pids_with_argument "$dir/results-0.csv")
[ -n "$pid" ] || fail "no process writes $dir/results-0.csv"
note "killing shard 0 (pid $pid)"
kill -KILL $pid
wait "$runner"
rc=$?
runner=
note "parallel done"
[ "$rc" -eq 1 ] || fail "parallel exited $rc after one job was killed, expected 1 (one job failed)"
check_killed_midway "$dir/results-0.csv"
# The job log (Exitval and Signal are columns 7 and 8): the job of shard 0
# failed, the others exited 0.
jobs_log=$(awk -F'\t' 'NR > 1 { split($NF, w, " "); print w[1], ($7 != 0 || $8 != 0) ? "failed" : "ok" }' \
  "$dir/jobs.log" | sort)
expected=$(for task in $(seq 0 $((SWEEP_SHARDS - 1))); do
  echo "SLURM_ARRAY_TASK_ID=$task $([ "$task" -eq 0 ] && echo failed || echo ok)"
done | sort)
[ "$jobs_log" = "$expected" ] || fail "parallel's job log: $(cat "$dir/jobs.log")"
"$BIN" sweep-merge "$dir/merged.csv" "$dir"/results-*.csv 2>/dev/null &&
  fail "sweep-merge accepted the shards with shard 0 missing"
array "$dir" --resume-failed || fail "parallel --resume-failed exited $?: $(cat "$dir/parallel.err")"
grep -q -F "sweep: resuming $dir/results-0.csv.partial at row $KEPT ($KEPT rows kept)" "$dir/parallel.err" ||
  fail "the job run again did not resume at row $KEPT: $(cat "$dir/parallel.err")"
[ "$(grep -c -v '^Seq' "$dir/jobs.log")" -eq $((SWEEP_SHARDS + 1)) ] ||
  fail "--resume-failed ran more than the failed job: $(cat "$dir/jobs.log")"
merge_and_compare "$BIN" "$dir" "$T/reference.csv" "after the killed shard was run again"

echo "$NAME: PASS (4 shards under GNU parallel merged equal the unsharded sweep of $SWEEP_SAMPLES samples;" \
  "shard 0 killed after $KEPT of $SHARD_ROWS rows, run again with --resume-failed, resumed at row $KEPT, merged exact)"
exit 0
