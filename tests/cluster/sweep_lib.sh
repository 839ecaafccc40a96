# shellcheck shell=bash
# Shared by the cluster tests (sourced): a small sweep run as 4 shards of
# scripts/sweep-array.sbatch, and the checks on its files. Set NAME first.
# The sizes: a sample of 100 simulated seconds takes about 0.05 s on one
# core, so a shard of 24 rows runs more than 1 s, long enough for a kill
# sent after its first row to land well before its last; the whole sweep
# of 96 samples is about 5 CPU seconds.
# Nothing from a Slurm job or user settings around the test (SBATCH_PARTITION,
# SLURM_CONF, ...) reaches the commands it runs.
unset $(compgen -e | grep -E '^(SLURM|SBATCH|SQUEUE|SINFO|SCANCEL|SCONTROL)_')
SWEEP_SCENARIO=paper_3r
SWEEP_SAMPLES=96
SWEEP_DURATION=100
SWEEP_SEED=7
SWEEP_SHARDS=4
# Every sample runs all its 100 s, so that a shard's time is as said above
# (with early stop, the samples that settle would end sooner and a shard
# could finish before the kill lands).
SWEEP_ARGS=--no-early-stop
SHARD_ROWS=$((SWEEP_SAMPLES / SWEEP_SHARDS)) # every shard holds 24 rows
export SWEEP_SCENARIO SWEEP_SAMPLES SWEEP_DURATION SWEEP_SEED SWEEP_SHARDS SWEEP_ARGS

STARTED=$(date +%s.%N)
# A step, with the seconds since the test started (in ctest's log).
note() { echo "$NAME: $(awk -v a="$STARTED" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }') s: $*"; }
fail() {
  echo "$NAME: FAIL: $*"
  exit 1
}
skip() {
  echo "$NAME: SKIP: $*"
  exit 77
}

# The data rows of a results file (not the # lines, not the column names).
data_rows() {
  [ -f "$1" ] || {
    echo 0
    return
  }
  grep -c -v -e '^#' -e '^index,' "$1"
}

# A results file with every row's wall_s field replaced by W: everything
# else must match byte for byte (as in tests/headless/sweep_command_test.cpp).
without_wall() {
  awk -F, -v OFS=, '
    w && !/^#/ { $w = "W" }
    /^index,/ { for (i = 1; i <= NF; ++i) if ($i == "wall_s") w = i }
    { print }
    END { if (!w) exit 3 }' "$1"
}

# The unsharded sweep that the shards must add up to, run here once.
run_reference() { # BIN OUT
  "$1" sweep "$SWEEP_SCENARIO" --samples "$SWEEP_SAMPLES" --duration "$SWEEP_DURATION" --seed "$SWEEP_SEED" \
    $SWEEP_ARGS --threads 2 --out "$2" 2>"$2.err" || fail "the unsharded sweep failed: $(cat "$2.err")"
  [ "$(data_rows "$2")" -eq "$SWEEP_SAMPLES" ] || fail "the unsharded sweep holds $(data_rows "$2") rows"
}

# Merges DIR/results-*.csv into DIR/merged.csv and checks it against the
# unsharded REFERENCE.
merge_and_compare() { # BIN DIR REFERENCE WHAT
  "$1" sweep-merge "$2/merged.csv" "$2"/results-*.csv 2>"$2/merge.err" ||
    fail "$4: sweep-merge failed: $(cat "$2/merge.err")"
  without_wall "$2/merged.csv" >"$2/merged.nowall" || fail "$4: merged.csv has no wall_s column"
  without_wall "$3" >"$2/reference.nowall" || fail "the reference has no wall_s column"
  if ! cmp -s "$2/merged.nowall" "$2/reference.nowall"; then
    diff "$2/reference.nowall" "$2/merged.nowall" | head -20
    fail "$4: the merged file differs from the unsharded sweep (beyond wall_s)"
  fi
}

# The complete rows of an OUT.partial: its lines ended by a newline, but
# the three header lines (a row being written has no newline yet).
complete_rows() {
  [ -f "$1" ] || {
    echo 0
    return
  }
  echo $(($(tr -cd '\n' <"$1" | wc -c) - 3))
}

# Waits up to SECONDS for OUT.partial to hold at least N complete rows.
wait_rows() { # PARTIAL N SECONDS
  local deadline=$(($(date +%s) + $3))
  while [ "$(complete_rows "$1")" -lt "$2" ]; do
    [ "$(date +%s)" -lt "$deadline" ] || fail "$1 holds $(complete_rows "$1") complete rows after $3 s, expected $2"
    sleep 0.05
  done
}

# After a kill: the shard's final file is absent and its OUT.partial holds
# some of its rows, not all (the kill landed midway). Sets KEPT to that count.
check_killed_midway() { # OUT
  [ ! -e "$1" ] || fail "$1 exists: the shard finished before it was killed"
  KEPT=$(complete_rows "$1.partial")
  [ "$KEPT" -ge 1 ] && [ "$KEPT" -lt "$SHARD_ROWS" ] ||
    fail "$1.partial holds $KEPT complete rows after the kill, expected 1 to $((SHARD_ROWS - 1))"
}
