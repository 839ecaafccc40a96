#!/usr/bin/env bash
# End-to-end: a joint limit dragged past the other one is refused when the
# drag ends, and never runs partway. On the built-in paper_3r, paused, in a
# window tall enough for the Joints section (1280x1400), the test presses
# the mouse on q3's max (2.0944, found by --print-item), drags it 500 px to
# the left (0.01 a pixel, src/ui/panel.cpp: to about -2.9, below its min
# -2.0944) and lets go. Nothing may apply while the button is held; at the
# release the edit must be refused with the rule. The sim then runs 0.5 s:
# the dump of the parameters in force must hold q3's limits as in the file,
# and q3 must stay inside them in the trace.
#   drag_limit_test.sh MMSIM
set -u
TEST_NAME=app.drag_limit
MMSIM=$1
# shellcheck source=xvfb_lib.sh
. "$(dirname "$0")/xvfb_lib.sh"

start_xvfb 1280x1400
"$MMSIM" --size 1280x1400 --paused --exit-after 0.5 --print-item joints.3.max --trace "$WORK/trace.csv" \
  --dump-params-on-exit "$WORK/params.toml" --echo-input >"$WORK/out.txt" 2>"$WORK/err.txt" &
APP_PID=$!

point_at_item joints.3.max "q3's max field"
act 'input button 1 down' xdotool mousedown 1
# In steps, as a hand drags: every frame with the button held sees a value.
for dx in 100 200 300 400 500; do
  act "input motion $((fx - dx)) $fy" xdotool mousemove --window "$wid" $((fx - dx)) "$fy"
done
act "input motion $((fx - 500)) $((fy + 1))" xdotool mousemove --window "$wid" $((fx - 500)) $((fy + 1))
if grep -q '^mmsim: status .*\(applied\|joints\)' "$WORK/out.txt"; then
  fail "an edit was taken while the drag went on: $(grep '^mmsim: status' "$WORK/out.txt")"
fi
act 'status joints\.3\.max = .* not applied: .*' xdotool mouseup 1
act 'input motion 300 400' xdotool mousemove --window "$wid" 300 400
act 'input key Space' xdotool key space

wait_app 90
[ "$APP_RC" -eq 0 ] || fail "mmsim exited with $APP_RC: $(cat "$WORK/err.txt")"
grep '^mmsim: status' "$WORK/out.txt" | sed "s/^/$TEST_NAME: /"
python3 - "$WORK/params.toml" "$WORK/trace.csv" <<'PY' || fail "the dump or the trace is wrong"
import csv, sys, tomllib
j3 = tomllib.load(open(sys.argv[1], "rb"))["joints"][2]
bad = []
if (j3["min"], j3["max"]) != (-2.0944, 2.0944):
    bad.append(f"q3 limits in force [{j3['min']}, {j3['max']}], not the file's [-2.0944, 2.0944]")
rows = list(csv.DictReader(open(sys.argv[2])))
if len(rows) < 400:
    bad.append(f"the trace has {len(rows)} rows: the sim did not run")
outside = [r["t"] for r in rows if not -2.0944 <= float(r["q3"]) <= 2.0944]
if outside:
    bad.append(f"q3 left its limits at t = {outside[0]} s")
print("\n".join("app.drag_limit: " + b for b in bad))
sys.exit(1 if bad else 0)
PY
echo "$TEST_NAME: PASS"
