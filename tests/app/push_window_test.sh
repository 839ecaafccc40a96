#!/usr/bin/env bash
# The window runs the [push] task: on obstacle_push the set-point (ref_x,
# ref_y in the trace) starts at the scenario's [target] and heads for the
# barrel, which only the task makes it do.
#   push_window_test.sh MMSIM SCENARIO
set -u
MMSIM=$1
SCENARIO=$2
TEST_NAME=app.push
. "$(dirname "$0")/xvfb_lib.sh"
start_xvfb 1280x720
timeout 120 "$MMSIM" "$SCENARIO" --size 1280x720 --exit-after 4 --trace "$WORK/trace.csv" \
  >"$WORK/out.txt" 2>"$WORK/err.txt" || fail "mmsim exited with $?"
check=$(python3 - "$WORK/trace.csv" <<'PY'
import csv, math, sys
rows = list(csv.DictReader(open(sys.argv[1])))
first, last = rows[0], rows[-1]
start = (float(first["ref_x"]), float(first["ref_y"]))
end = (float(last["ref_x"]), float(last["ref_y"]))
barrel = (1.6, 1.1)  # [[props]] barrel in obstacle_push.toml
if math.dist(start, (1.41, 0.65)) > 1e-9:
    print(f"the set-point starts at {start}, not at [target] (1.41, 0.65)")
elif float(last["t"]) < 3.99:
    print(f"the trace ends at t = {last['t']}")
elif not math.dist(end, barrel) < math.dist(start, barrel) - 0.1:
    print(f"the set-point did not head for the barrel: {start} -> {end}")
else:
    print("ok")
PY
)
[ "$check" = ok ] || fail "$check"
echo "$TEST_NAME: PASS (the set-point moved toward the barrel)"
