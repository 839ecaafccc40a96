#!/usr/bin/env bash
# End-to-end: drag the target crosshair with the mouse under Xvfb.
#   drag_target_test.sh MMSIM SCENARIO
# mmsim prints its camera and the target's pixel (--print-target-pixel);
# xdotool presses on the target, drags it in small steps to a point
# (+80, +60) points away and releases. The hint beside the target ("drag the
# red target") shows until then, and goes. Checks, in the trace: the reference
# followed the drag live (many distinct values on the way) and ended at the
# drop point's world coordinates (within 2 cm), and the EE converged there
# in e (last row within 1 cm). Checks the last frame is not blank and shows
# the panel.
set -u
TEST_NAME=app.drag_target
MMSIM=$1
SCENARIO=$2
# shellcheck source=xvfb_lib.sh
. "$(dirname "$0")/xvfb_lib.sh"

start_xvfb 1280x720
"$MMSIM" "$SCENARIO" --size 1280x720 --exit-after 14 --print-target-pixel --print-item hint.target \
  --trace "$WORK/trace.csv" --screenshot-on-exit "$WORK/shot.png" --echo-input >"$WORK/out.txt" 2>"$WORK/err.txt" &
APP_PID=$!

camera=$(wait_for_line "$WORK/out.txt" '^mmsim: camera ' 20) || fail "mmsim printed no camera line"
target=$(wait_for_line "$WORK/out.txt" '^mmsim: target at pixel ' 5) || fail "mmsim printed no target pixel"
wid=$(find_window) || true
[ -n "$wid" ] || fail "no mmsim window appeared"

read -r cx cy ppm vw vh sx sy < <(echo "$camera" | awk '{print $4, $5, $7, $9, $10, $12, $13}')
read -r tx ty < <(echo "$target" | awk '{printf "%d %d\n", $5 + 0.5, $6 + 0.5}')
dx=80 dy=60
x1=$((tx + dx)) y1=$((ty + dy))
# The drop point in world coordinates, from the camera (scene/camera.hpp).
read -r wx wy < <(awk -v cx="$cx" -v cy="$cy" -v p="$ppm" -v w="$vw" -v h="$vh" -v sx="$sx" -v sy="$sy" \
  -v x="$x1" -v y="$y1" 'BEGIN { printf "%.6f %.6f\n", cx + (x * sx - 0.5 * w) / p, cy - (y * sy - 0.5 * h) / p }')
echo "$TEST_NAME: target at pixel ($tx, $ty), dragging to ($x1, $y1) = world ($wx, $wy)"

# Until the first drag, a hint beside the target says that it can be dragged.
wait_for_line "$WORK/out.txt" '^mmsim: item hint.target at ' 20 >/dev/null || fail "no hint beside the target"

# Each input waits for the window's acknowledgement (--echo-input, act in xvfb_lib.sh).
act "input motion $tx $ty" xdotool mousemove --window "$wid" "$tx" "$ty"
act 'input button 1 down' xdotool mousedown 1
for i in $(seq 1 20); do
  x=$((tx + dx * i / 20)) y=$((ty + dy * i / 20))
  act "input motion $x $y" xdotool mousemove --window "$wid" "$x" "$y"
done
act 'input button 1 up' xdotool mouseup 1
wait_for_line "$WORK/out.txt" '^mmsim: item hint.target gone$' 20 >/dev/null || fail "the hint stayed after the drag"

wait_app 240
[ "$APP_RC" -eq 0 ] || fail "mmsim exited with $APP_RC"
grep -E '^mmsim: [0-9]+ frames, ' "$WORK/err.txt" | sed "s/^/$TEST_NAME: /"

python3 - "$WORK/trace.csv" "$wx" "$wy" <<'PY' || fail "trace check failed"
import csv, math, sys
rows = list(csv.DictReader(open(sys.argv[1])))
wx, wy = float(sys.argv[2]), float(sys.argv[3])
refs = []
for r in rows:
    p = (round(float(r["ref_x"]), 6), round(float(r["ref_y"]), 6))
    if not refs or refs[-1] != p:
        refs.append(p)
last = rows[-1]
ref_err = math.hypot(float(last["ref_x"]) - wx, float(last["ref_y"]) - wy)
ee_err = math.hypot(float(last["ee_x"]) - wx, float(last["ee_y"]) - wy)
finite = all(math.isfinite(float(r[k])) for r in rows for k in ("x", "y", "theta", "ee_x", "ee_y"))
print(f"app.drag_target: {len(rows)} rows to t = {last['t']} s; {len(refs)} distinct references; "
      f"final reference {ref_err * 100:.2f} cm from the drop point, EE {ee_err * 100:.2f} cm, mode {last['mode']}")
ok = finite and len(refs) >= 5 and ref_err < 0.02 and ee_err < 0.01 and last["mode"] == "e"
sys.exit(0 if ok else 1)
PY
check_screenshot "$WORK/shot.png" 400
echo "$TEST_NAME: PASS"
