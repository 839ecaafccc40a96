#!/usr/bin/env bash
# Driving the window on a cooperative scenario under Xvfb, as a user does:
# mmsim starts paused on coop_bar (nothing runs); F12 takes a screenshot;
# the wheel zooms in 4 notches about the object and a right-drag pans by
# (-150, +100) points (F12 again: the object's bounding box in the object's
# colour is about 1.15^4 times as large, its centre moved by the drag); N steps
# three times, R resets, N steps once, Space runs to --exit-after 0.2.
# Every input waits for the window to acknowledge it (--echo-input, act in
# xvfb_lib.sh); the wheel notches and two of the N presses go as bursts.
# The trace must read t = 0, 1, 2, 3 ms, then 0 (the reset) and every step
# from 1 ms to 200 ms.
#   coop_keys_test.sh MMSIM
set -u
TEST_NAME=app.coop_keys
MMSIM=$1
# shellcheck source=xvfb_lib.sh
. "$(dirname "$0")/xvfb_lib.sh"

start_xvfb 1280x720
cd "$WORK" || fail "cannot enter $WORK"  # F12 writes mmsim-screenshot-N.png here
"$MMSIM" coop_bar --size 1280x720 --paused --exit-after 0.2 --trace "$WORK/trace.csv" --echo-input \
  >"$WORK/out.txt" 2>"$WORK/err.txt" &
APP_PID=$!
wid=$(find_window) || true
[ -n "$wid" ] || fail "no mmsim window appeared"
xdotool windowfocus --sync "$wid" 2>/dev/null || true
act 'input motion 300 600' xdotool mousemove --window "$wid" 300 600

# The object's bounding box in a screenshot: W H X Y [px], from the pixels
# of its fill colour (8B5A2B, see coop_window_test.sh) left of the panel.
object_box() {
  convert "$1" -crop 880x720+0+0 +repage -fuzz 10% -fill black +opaque '#8B5A2B' -fill white -opaque '#8B5A2B' \
    -format '%@' info: | tr 'x+' '  '
}
# F12; the status line names the file once it is written (renamed into place).
shot() {
  act "status saved $1" xdotool key F12
  [ -s "$1" ] || fail "F12 wrote no $1"
}

shot mmsim-screenshot-1.png
read -r w1 h1 x1 y1 < <(object_box mmsim-screenshot-1.png)
[ -n "${y1:-}" ] || fail "no object in the first screenshot"
cx=$((x1 + w1 / 2))
cy=$((y1 + h1 / 2))
act "input motion $cx $cy" xdotool mousemove --window "$wid" "$cx" "$cy"
# The four notches as one burst: at a low frame rate they land in one frame,
# and each must still zoom one step.
act_all 4 'input wheel 1' xdotool click --repeat 4 --delay 1 4
act 'input button 3 down' xdotool mousedown 3
act "input motion $((cx - 75)) $((cy + 50))" xdotool mousemove --window "$wid" $((cx - 75)) $((cy + 50))
act "input motion $((cx - 150)) $((cy + 100))" xdotool mousemove --window "$wid" $((cx - 150)) $((cy + 100))
act 'input button 3 up' xdotool mouseup 3
shot mmsim-screenshot-2.png
read -r w2 h2 x2 y2 < <(object_box mmsim-screenshot-2.png)
[ -n "${y2:-}" ] || fail "no object in the second screenshot"
echo "$TEST_NAME: object box ${w1}x${h1} at ($x1, $y1), after zoom and pan ${w2}x${h2} at ($x2, $y2)"
awk -v w1="$w1" -v w2="$w2" -v x1="$x1" -v y1="$y1" -v h1="$h1" -v x2="$x2" -v y2="$y2" -v h2="$h2" 'BEGIN {
  zoom = 1.15 ^ 4
  dx = (x2 + w2 / 2) - (x1 + w1 / 2); dy = (y2 + h2 / 2) - (y1 + h1 / 2)
  # The box does not scale exactly with the zoom (its anti-aliased ends and
  # the pixel-sized grasp markers over them do not): ask for four notches
  # rather than three or five.
  ok = w2 / w1 > 1.15 ^ 3 && w2 / w1 < 1.15 ^ 5 && (dx + 150) ^ 2 + (dy - 100) ^ 2 < 8 ^ 2
  printf "zoom %.3f (4 notches: %.3f), centre moved (%.1f, %.1f) (expected (-150, 100))\n", w2 / w1, zoom, dx, dy
  exit !ok }' || fail "the wheel or the right-drag did not zoom and pan as expected"

# N, then two N at once (one frame when frames are slow: still two steps),
# R, N; each acknowledged before the next. (The two presses are 40 ms apart:
# closer, X reports the second as an auto-repeat.)
act 'input key N' xdotool key n
act_all 2 'input key N' xdotool key --delay 40 n n
act 'input key R' xdotool key r
act 'input key N' xdotool key n
act 'input key Space' xdotool key space
wait_app 60
[ "$APP_RC" -eq 0 ] || fail "mmsim exited with $APP_RC"

python3 - "$WORK/trace.csv" <<'PY' || fail "the trace does not show step, reset and run"
import csv, sys
t = [float(r["t"]) for r in csv.DictReader(open(sys.argv[1]))]
dt = 1e-3
expected = [0, dt, 2 * dt, 3 * dt] + [k * dt for k in range(0, 201)]
ok = len(t) == len(expected) and all(abs(a - b) < 1e-9 for a, b in zip(t, expected))
print(f"app.coop_keys: {len(t)} trace rows, t starts {t[:7]}, ends at {t[-1]} (expected {len(expected)} rows)")
sys.exit(0 if ok else 1)
PY
echo "$TEST_NAME: PASS"
