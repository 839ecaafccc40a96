#!/usr/bin/env bash
# F1's help under Xvfb: mmsim starts paused (the scene holds still); F12
# takes a screenshot, F1 opens the help, F12, F1 closes it, F12. Left of the
# panel, the second screenshot must differ from the first over a large box
# in the middle of the scene (the overlay), and the third must equal the
# first (closed again, nothing left over).
#   help_overlay_test.sh MMSIM
set -u
TEST_NAME=app.help_overlay
MMSIM=$1
# shellcheck source=xvfb_lib.sh
. "$(dirname "$0")/xvfb_lib.sh"

start_xvfb 1280x720
cd "$WORK" || fail "cannot enter $WORK"  # F12 writes mmsim-screenshot-N.png here
"$MMSIM" --size 1280x720 --paused --echo-input >"$WORK/out.txt" 2>"$WORK/err.txt" &
APP_PID=$!
wid=$(find_window) || true
[ -n "$wid" ] || fail "no mmsim window appeared"
xdotool windowfocus --sync "$wid" 2>/dev/null || true
# The pointer in a corner of the scene, away from the overlay and the panel.
act 'input motion 10 710' xdotool mousemove --window "$wid" 10 710

shot() {
  act "status saved $1" xdotool key F12
  [ -s "$1" ] || fail "F12 wrote no $1"
}
# The box (W H X Y) of the pixels that differ between two screenshots left
# of the panel (the right 400 points at 1280), and how many there are.
diff_box() {
  convert "$1" "$2" -crop 880x720+0+0 +repage -compose difference -composite -colorspace Gray \
    -threshold 4% -format '%@ %[fx:mean*w*h]' info: | tr 'x+' '  '
}

shot mmsim-screenshot-1.png
act 'input key F1' xdotool key F1
shot mmsim-screenshot-2.png
act 'input key F1' xdotool key F1
shot mmsim-screenshot-3.png
act 'input key Escape' xdotool key Escape
wait_app 30
[ "$APP_RC" -eq 0 ] || fail "mmsim exited with $APP_RC"

read -r w h x y n < <(diff_box mmsim-screenshot-1.png mmsim-screenshot-2.png)
read -r _ _ _ _ n_closed < <(diff_box mmsim-screenshot-1.png mmsim-screenshot-3.png)
echo "$TEST_NAME: with F1: ${n} pixels differ, box ${w}x${h} at ($x, $y); closed again: ${n_closed} differ"
awk -v w="$w" -v h="$h" -v x="$x" -v y="$y" -v n="$n" -v m="$n_closed" 'BEGIN {
  cx = x + w / 2; cy = y + h / 2
  # The overlay: at least 300x250 points, centred in the 880x720 scene.
  exit !(w >= 300 && h >= 250 && n >= 20000 && (cx - 440) ^ 2 + (cy - 360) ^ 2 < 40 ^ 2 && m == 0) }' ||
  fail "F1 did not show a help overlay in the middle of the scene, or a second F1 did not hide it"
echo "$TEST_NAME: PASS"
