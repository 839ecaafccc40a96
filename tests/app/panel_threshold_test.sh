#!/usr/bin/env bash
# End-to-end: change rho' through the panel under Xvfb.
#   panel_threshold_test.sh MMSIM
# The path a user takes: mmsim starts paused on the built-in paper_3r
# scenario; the test clicks into the panel's rho' field (its rectangle is
# printed by --print-item controller.rho_switch, so no pixel offsets are
# hard-coded), selects its text (Ctrl+A), types 10 and Enter: rho' = 10 >
# rho = 5 must be refused with the rule, in the status line, and the field
# go back to 4 (src/ui/panel_edit.hpp). Then it types 3.0 and Enter, which
# must be taken although the last edit was bad, and presses Space to run. Checks in the trace that the first e -> t -> m switch comes
# at ||J+|| between 2.9 and 3.01 (rho' = 3; the predicted switch fires just
# before it) and earlier than with the default rho' = 4 (t = 1.219 s,
# ||J+|| = 3.86).
set -u
TEST_NAME=app.panel_threshold
MMSIM=$1
# shellcheck source=xvfb_lib.sh
. "$(dirname "$0")/xvfb_lib.sh"

start_xvfb 1280x720
"$MMSIM" --size 1280x720 --paused --exit-after 2 --print-item controller.rho_switch \
  --trace "$WORK/trace.csv" --screenshot-on-exit "$WORK/shot.png" --echo-input >"$WORK/out.txt" 2>"$WORK/err.txt" &
APP_PID=$!

item=$(wait_for_line "$WORK/out.txt" '^mmsim: item controller.rho_switch ' 20) ||
  fail "mmsim did not report the rho' field"
case "$item" in *"not found"*) fail "$item" ;; esac
wid=$(find_window) || true
[ -n "$wid" ] || fail "no mmsim window appeared"
read -r fx fy < <(item_centre "$item")
echo "$TEST_NAME: rho' field at ($fx, $fy)"

xdotool windowfocus --sync "$wid" 2>/dev/null || true
# Each input waits for the window's acknowledgement (--echo-input, act in xvfb_lib.sh).
act "input motion $fx $fy" xdotool mousemove --window "$wid" "$fx" "$fy"
enter_text 10 "status controller\.rho_switch = 10 not applied: 0 < rho' < rho .*"
enter_text 3.0 'input key Return'
# Off the panel before running, so Space goes to the scene's keys.
act 'input motion 300 400' xdotool mousemove --window "$wid" 300 400
act 'input key Space' xdotool key space

wait_app 60
[ "$APP_RC" -eq 0 ] || fail "mmsim exited with $APP_RC"

python3 - "$WORK/trace.csv" <<'PY' || fail "trace check failed"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
first_t = next((r for r in rows if r["mode"] == "t"), None)
if first_t is None:
    print(f"app.panel_threshold: no t row in {len(rows)} rows (to t = {rows[-1]['t']} s)")
    sys.exit(1)
t, j = float(first_t["t"]), float(first_t["jpinv"])
print(f"app.panel_threshold: first t ({first_t['from']} -> {first_t['to']}) at t = {t:.3f} s, ||J+|| = {j:.4f}")
sys.exit(0 if (first_t["from"] == "e" and first_t["to"] == "m" and 2.9 <= j <= 3.01 and t < 1.219) else 1)
PY
check_screenshot "$WORK/shot.png" 400
echo "$TEST_NAME: PASS"
