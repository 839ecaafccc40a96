#!/usr/bin/env bash
# A live edit on one robot of a cooperative run, under Xvfb. mmsim starts
# paused on coop_bar; the test chooses robot 1 in the panel's Robots section
# (its button found by --print-item robots.1), then types eps^e' = 0.4 into
# the field of controller.eps_e_switch (found by --print-item; the layout
# is the same for every robot), and runs 9 simulated seconds. Without the
# edit robot 1 stays in e all that time (d(q, F^c) falls from 0.60 to
# 0.26); with it, the trace must show robot 1 leave e, e -> t -> m, where
# its d(q, F^c) crosses 0.4, and robot 0 not moved by the edit: the dump
# of the parameters in force has eps_e_switch = 0.4 for robot 1 only.
#   coop_edit_test.sh MMSIM
set -u
TEST_NAME=app.coop_edit
MMSIM=$1
# shellcheck source=xvfb_lib.sh
. "$(dirname "$0")/xvfb_lib.sh"

start_xvfb 1280x720
"$MMSIM" coop_bar --size 1280x720 --paused --exit-after 9 --print-item robots.1 \
  --print-item controller.eps_e_switch --trace "$WORK/trace.csv" --dump-params-on-exit "$WORK/params.toml" \
  --screenshot-on-exit "$WORK/shot.png" --echo-input >"$WORK/out.txt" 2>"$WORK/err.txt" &
APP_PID=$!

robot=$(wait_for_line "$WORK/out.txt" '^mmsim: item robots\.1 ' 30) || fail "mmsim did not report robot 1's button"
field=$(wait_for_line "$WORK/out.txt" '^mmsim: item controller\.eps_e_switch ' 30) ||
  fail "mmsim did not report the eps_e' field"
case "$robot$field" in *"not found"*) fail "$robot / $field" ;; esac
wid=$(find_window) || true
[ -n "$wid" ] || fail "no mmsim window appeared"
read -r rx ry < <(item_centre "$robot")
read -r fx fy < <(item_centre "$field")
echo "$TEST_NAME: robot 1's button at ($rx, $ry), eps_e' field at ($fx, $fy)"

xdotool windowfocus --sync "$wid" 2>/dev/null || true
act "input motion $rx $ry" xdotool mousemove --window "$wid" "$rx" "$ry"
act 'input button 1 up' xdotool click 1
act "input motion $fx $fy" xdotool mousemove --window "$wid" "$fx" "$fy"
enter_text 0.4 'status applied to robot 1 at t = 0\.000 s'
act 'input motion 300 400' xdotool mousemove --window "$wid" 300 400
act 'input key Space' xdotool key space

wait_app 120
[ "$APP_RC" -eq 0 ] || fail "mmsim exited with $APP_RC: $(cat "$WORK/err.txt")"

/usr/bin/python3 - "$WORK/trace.csv" "$WORK/params.toml" <<'PY' || fail "trace or dump check failed"
import csv, sys, tomllib
rows = list(csv.DictReader(open(sys.argv[1])))
left = next((r for r in rows if r["r1.mode"] != "e"), None)
if left is None:
    print(f"app.coop_edit: robot 1 never left e in {rows[-1]['t']} s")
    sys.exit(1)
t, d = float(left["t"]), float(left["r1.d_feas"])
print(f"app.coop_edit: robot 1 leaves e ({left['r1.from']} -> {left['r1.to']}) at t = {t:.3f} s, d(q, F^c) = {d:.4f}")
ok = left["r1.mode"] == "t" and left["r1.to"] == "m" and 0.39 <= d <= 0.41 and t < 6.0
params = tomllib.load(open(sys.argv[2], "rb"))
eps = [r["controller"]["eps_e_switch"] for r in params["robots"]]
print(f"app.coop_edit: eps_e_switch in force per robot: {eps}")
sys.exit(0 if ok and eps == [0.15, 0.4] else 1)
PY
check_screenshot "$WORK/shot.png" 400
echo "$TEST_NAME: PASS"
