#!/usr/bin/env bash
# The window on a cooperative scenario under Xvfb: coop_bar runs for 3
# simulated seconds (--exit-after) and exits 0; its --trace has the coop
# columns and is byte-identical to mmsim-headless run's trace of the same
# 3 s (so the window took exactly the steps of the core, none missed); the
# screenshot shows the panel, the carried bar in the object's colour and
# the robots' links in mode e's colour outside the overlay; --record wrote
# 30 frames per simulated second, listed in frames.json with a mode each.
#   coop_window_test.sh MMSIM MMSIM_HEADLESS
set -u
TEST_NAME=app.coop_window
MMSIM=$1
HEADLESS=$2
# shellcheck source=xvfb_lib.sh
. "$(dirname "$0")/xvfb_lib.sh"

start_xvfb 1280x720
timeout 120 "$MMSIM" coop_bar --size 1280x720 --exit-after 3 --trace "$WORK/trace.csv" \
  --screenshot-on-exit "$WORK/shot.png" --record "$WORK/rec" >"$WORK/out.txt" 2>"$WORK/err.txt"
rc=$?
[ "$rc" -eq 0 ] || fail "mmsim exited with $rc"

header=$(head -1 "$WORK/trace.csv")
case "$header" in
  t,s,rate,obj_ref_x,obj_ref_y,obj_ref_phi,obj_x,obj_y,obj_phi,r0.mode,*) ;;
  *) fail "the trace does not have the coop columns: ${header:0:80}" ;;
esac
case "$header" in *,r1.mode,*) ;; *) fail "the trace has no block for robot 1" ;; esac
"$HEADLESS" run coop_bar --duration 3 --trace "$WORK/headless.csv" >/dev/null 2>"$WORK/headless-err.txt" ||
  fail "mmsim-headless run failed: $(cat "$WORK/headless-err.txt")"
cmp -s "$WORK/trace.csv" "$WORK/headless.csv" ||
  fail "the window's trace differs from mmsim-headless run's ($(wc -l <"$WORK/trace.csv") vs $(wc -l <"$WORK/headless.csv") lines)"
last=$(tail -1 "$WORK/trace.csv" | cut -d, -f1,2)
awk -F, -v l="$last" 'BEGIN { split(l, a, ","); exit !(a[1] == 3 && a[2] > 0.2) }' ||
  fail "the trace ends at t, s = $last, not at t = 3 s with the object moved"

check_screenshot "$WORK/shot.png" 400
/usr/bin/python3 - "$WORK/rec" <<'PY' || fail "the recording is not 91 frames with a mode each"
import json, os, sys
m = json.load(open(os.path.join(sys.argv[1], "frames.json")))
files = sorted(f for f in os.listdir(sys.argv[1]) if f.endswith(".png"))
modes = {f["mode"] for f in m["frames"]}
print(f"app.coop_window: recorded {m['count']} frames, {len(files)} PNGs, modes {sorted(modes)}")
sys.exit(0 if m["count"] == 91 and len(files) == 91 and modes <= set("emtp") and m["scenario"]["name"].startswith("Cooperative") else 1)
PY
# Pixels of colour $3 (within $4 %) in the crop $2 of the screenshot.
count() {
  convert "$WORK/shot.png" -crop "$1" +repage -fuzz "$3%" -fill black +opaque "$2" -fill white -opaque "$2" \
    -colorspace Gray -format '%[fx:round(mean*w*h)]' info:
}
scene=880x720+0+0    # left of the 400-point panel
overlay=300x220+0+0  # the text overlay and the mode legend, top left
# The object's fill (scene/coop_scene.cpp: 8B5A2B, opaque); nothing else
# in the picture is brown. The bar covers about
# 1000 px at this zoom.
object=$(count "$scene" '#8B5A2B' 10)
# Mode e's colour (mode_color(Mode::E), from the mode table), which the overlay also uses for its text
# and legend: count it outside the overlay, where only links are drawn.
e_scene=$(count "$scene" '#0072B2' 6)
e_overlay=$(count "$overlay" '#0072B2' 6)
links=$((e_scene - e_overlay))
echo "$TEST_NAME: object $object px, links in e $links px (outside the overlay)"
[ "$object" -gt 300 ] || fail "the object's colour does not show in the scene ($object px)"
[ "$links" -gt 1000 ] || fail "the robots' links in e do not show in the scene ($links px)"
echo "$TEST_NAME: PASS"
