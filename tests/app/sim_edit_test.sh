#!/usr/bin/env bash
# The [sim] keys edited in the window, under Xvfb, on the built-in paper_3r,
# paused, each field found by --print-item:
#   1. dt = 0.1 breaks dtau^t >= dt and is refused at its field;
#   2. dt = 0.002 applies, and the run restarts at t = 0 (a new step);
#   3. duration = 30 applies the same way;
#   4. Ctrl+Z undoes the duration edit (a restart again), leaving dt.
# Then the sim runs 1 s (--exit-after 1). The dump of the parameters in
# force must hold dt = 0.002 and duration = 20; the trace after the last
# restart must step by 0.002 s and end at t = 1 s, so the window's clock and
# --exit-after follow the new step (500 steps, not 1000).
#   sim_edit_test.sh MMSIM
set -u
TEST_NAME=app.sim_edit
MMSIM=$1
# shellcheck source=xvfb_lib.sh
. "$(dirname "$0")/xvfb_lib.sh"

start_xvfb 1280x720
"$MMSIM" --size 1280x720 --paused --exit-after 1 --print-item sim.dt --print-item sim.duration \
  --trace "$WORK/trace.csv" --dump-params-on-exit "$WORK/params.toml" --echo-input \
  >"$WORK/out.txt" 2>"$WORK/err.txt" &
APP_PID=$!

point_at_item sim.dt "the dt field"
enter_text 0.1 "status sim\.dt = 0\.1 not applied: dtau\^t >= dt .*"
enter_text 0.002 'status applied at t = 0\.000 s: a new \[sim\] \(dt 0\.002 s, duration 20 s, .*\), so the run restarts at t = 0'
point_at_item sim.duration "the duration field"
enter_text 30 'status applied at t = 0\.000 s: a new \[sim\] \(dt 0\.002 s, duration 30 s, .*\), so the run restarts at t = 0'
act 'input motion 300 400' xdotool mousemove --window "$wid" 300 400
act 'status undone: .* 30 -> 20 \(at t = 0\.000 s\)' xdotool key ctrl+z
act 'input key Space' xdotool key space

wait_app 90
[ "$APP_RC" -eq 0 ] || fail "mmsim exited with $APP_RC: $(cat "$WORK/err.txt")"
grep '^mmsim: status' "$WORK/out.txt" | sed "s/^/$TEST_NAME: /"
python3 - "$WORK/params.toml" "$WORK/trace.csv" <<'PY' || fail "the dump or the trace is wrong"
import csv, sys, tomllib
sim = tomllib.load(open(sys.argv[1], "rb"))["sim"]
bad = []
if sim["dt"] != 0.002: bad.append(f"dump: dt = {sim['dt']}, not 0.002")
if sim["duration"] != 20: bad.append(f"dump: duration = {sim['duration']}, not 20 (the undone edit)")
t = [float(r["t"]) for r in csv.DictReader(open(sys.argv[2]))]
last = max(i for i, v in enumerate(t) if v == 0.0)  # the last restart
run = t[last:]
steps = {round(b - a, 9) for a, b in zip(run, run[1:])}
print(f"app.sim_edit: after the last restart {len(run)} rows, steps {sorted(steps)}, last t = {run[-1]}")
if steps != {0.002}: bad.append(f"trace steps {sorted(steps)}, not 0.002 s")
if abs(run[-1] - 1.0) > 1e-9: bad.append(f"trace ends at t = {run[-1]}, not 1 s")
print("\n".join("app.sim_edit: " + b for b in bad))
sys.exit(1 if bad else 0)
PY
echo "$TEST_NAME: PASS"
