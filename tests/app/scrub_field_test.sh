#!/usr/bin/env bash
# End-to-end: scrub a number by dragging its field under Xvfb. On the
# built-in paper_3r, paused, the test presses the mouse on the rho' field
# (found by --print-item), drags 100 px to the left and lets go. A drag
# steps by a hundredth of the value's decade per pixel (0.01 for rho' = 4,
# src/ui/panel.cpp), so rho' goes to 3. The edit applies only when the drag
# ends: no "applied" status may come before the release. The dump of the
# parameters in force must then hold rho_switch = 3, and rho = 5 as in the
# file.
#   scrub_field_test.sh MMSIM
set -u
TEST_NAME=app.scrub_field
MMSIM=$1
# shellcheck source=xvfb_lib.sh
. "$(dirname "$0")/xvfb_lib.sh"

start_xvfb 1280x720
"$MMSIM" --size 1280x720 --paused --exit-after 0.2 --print-item controller.rho_switch \
  --dump-params-on-exit "$WORK/params.toml" --echo-input >"$WORK/out.txt" 2>"$WORK/err.txt" &
APP_PID=$!

point_at_item controller.rho_switch "the rho' field"
act 'input button 1 down' xdotool mousedown 1
act "input motion $((fx - 100)) $fy" xdotool mousemove --window "$wid" $((fx - 100)) "$fy"
# One more frame with the button held, so the drag has been seen.
act "input motion $((fx - 100)) $((fy + 1))" xdotool mousemove --window "$wid" $((fx - 100)) $((fy + 1))
if grep -q '^mmsim: status applied' "$WORK/out.txt"; then
  fail "the edit applied while the drag went on: $(grep '^mmsim: status' "$WORK/out.txt")"
fi
act 'status applied at t = 0\.000 s' xdotool mouseup 1
act 'input motion 300 400' xdotool mousemove --window "$wid" 300 400
act 'input key Space' xdotool key space

wait_app 90
[ "$APP_RC" -eq 0 ] || fail "mmsim exited with $APP_RC: $(cat "$WORK/err.txt")"
grep -Eq '^rho_switch = 3(\.0)?$' "$WORK/params.toml" ||
  fail "the dump has $(grep rho_switch "$WORK/params.toml"), not rho_switch = 3 (4 dragged 100 px left)"
grep -Eq '^rho = 5(\.0)?$' "$WORK/params.toml" || fail "the dump has $(grep '^rho =' "$WORK/params.toml"), not rho = 5"
echo "$TEST_NAME: ok"
