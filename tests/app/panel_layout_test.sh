#!/usr/bin/env bash
# The panel's layout across runs, under Xvfb: Dear ImGui saves the panel's
# place and size (imgui.ini, in the test's private HOME). A run at 640x360
# saves a small panel; the next run, at 1280x720, must still open with the
# panel docked to the right edge, full height, at the dock width for 1280
# (400 px), not floating where the small window left it. Then the other
# way round: back at 640x360 it is docked at 288 px (0.45 of the width).
#   panel_layout_test.sh MMSIM
set -u
TEST_NAME=app.panel_layout
MMSIM=$1
# shellcheck source=xvfb_lib.sh
. "$(dirname "$0")/xvfb_lib.sh"

start_xvfb 1280x720

# run_at WxH: a short run; prints the panel's last "x0 y0 x1 y1".
run_at() {
  "$MMSIM" --size "$1" --exit-after 0.3 --print-item panel >"$WORK/out.txt" 2>"$WORK/err.txt" &
  APP_PID=$!
  wait_app 60
  [ "$APP_RC" -eq 0 ] || fail "mmsim at $1 exited with $APP_RC: $(cat "$WORK/err.txt")"
  grep -E '^mmsim: item panel at ' "$WORK/out.txt" | tail -1 | cut -d' ' -f5-8
}

# docked WxH DOCK_W X0 Y0 X1 Y1: the panel spans [W - DOCK_W, W] x [0, H].
docked() {
  python3 - "$@" <<'PY' || fail "at $1 the panel is at $4 $5 $6 $7, not docked right at width $3"
import sys
w, h = map(float, sys.argv[1].split("x"))
dock = float(sys.argv[3])
x0, y0, x1, y1 = map(float, sys.argv[4:8])
ok = abs(x1 - w) <= 1 and abs(x0 - (w - dock)) <= 1 and abs(y0) <= 1 and abs(y1 - h) <= 1
print(f"app.panel_layout: at {sys.argv[1]} the panel spans x {x0:.0f}..{x1:.0f}, y {y0:.0f}..{y1:.0f}")
sys.exit(0 if ok else 1)
PY
}

read -r a b c d < <(run_at 640x360)
docked 640x360 _ 288 "$a" "$b" "$c" "$d"
[ -f "$HOME/.config/mmsim/imgui.ini" ] || fail "no saved layout at $HOME/.config/mmsim/imgui.ini"
read -r a b c d < <(run_at 1280x720)
docked 1280x720 _ 400 "$a" "$b" "$c" "$d"
read -r a b c d < <(run_at 640x360)
docked 640x360 _ 288 "$a" "$b" "$c" "$d"
echo "$TEST_NAME: PASS"
