#!/bin/sh
# Runs each libFuzzer target for SECONDS of wall time on a corpus seeded from
# the shipped scenarios (copied in at run time, so new ones are included) and
# from fuzz/seeds. Fails on the first crash, leak, sanitizer report, timeout
# or out-of-memory; the input is kept as BUILD/artifacts/<target>-crash-*.
# Usage: fuzz/run.sh BUILD_DIR SECONDS
set -eu
build=$1
seconds=$2
root=$(cd "$(dirname "$0")/.." && pwd)
mkdir -p "$build/artifacts"
run() {
  target=$1
  shift
  corpus="$build/corpus/$target"
  mkdir -p "$corpus"
  for seed in "$@"; do cp "$seed" "$corpus/"; done
  echo "fuzz: $target for ${seconds}s ($(ls "$corpus" | wc -l) inputs in the corpus)"
  # -timeout: one input may take at most 10 s; -rss_limit_mb: 2 GB.
  "$build/$target" "$corpus" -dict="$root/fuzz/toml.dict" -max_total_time="$seconds" \
    -timeout=10 -rss_limit_mb=2048 -max_len=16384 -print_final_stats=1 \
    -artifact_prefix="$build/artifacts/$target-" 2>"$build/$target.log" || {
    status=$?
    tail -n 60 "$build/$target.log" >&2
    echo "fuzz: $target FAILED (status $status); input in $build/artifacts/" >&2
    exit 1
  }
  grep -E '^stat::(number_of_executed_units|peak_rss_mb)|^#[0-9]+.*DONE' "$build/$target.log" | sed "s/^/fuzz: $target: /"
}
# The inputs found so far (tests/core/io/fuzz_regressions) seed it too.
regressions="$root/tests/core/io/fuzz_regressions"
run fuzz_scenario_loader "$root"/assets/scenarios/*.toml "$regressions"/*.toml
run fuzz_set_overrides "$root"/fuzz/seeds/set/*.txt "$regressions"/set_*.txt
