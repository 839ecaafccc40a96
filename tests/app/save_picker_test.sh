#!/usr/bin/env bash
# End-to-end: the scenario picker and Save, clicked under Xvfb. mmsim starts
# on the built-in paper_3r, paused, in the test's own directory, in a window
# tall enough for "Scenario and recording" (1280x1400). It types rho' = 10,
# which is refused under its field, then opens that
# section, picks props_walls from the picker (its last shipped scenario: the
# list shows every entry without scrolling; status "opened
# .../props_walls.toml"), types "mine" into the path field and clicks
# Save: Save always writes NAME.toml, so mine.toml appears, with
# props_walls' [[walls]], and "saved mine.toml" shows under the button. The test then marks the file and clicks Save
# again: the window must ask before it overwrites and leave the file alone
# until the answer; Return answers yes, and the file is written again (the
# mark is gone).
#   save_picker_test.sh MMSIM
set -u
TEST_NAME=app.save_picker
MMSIM=$1
# shellcheck source=xvfb_lib.sh
. "$(dirname "$0")/xvfb_lib.sh"

start_xvfb 1280x1400
keys="controller.rho_switch rejected.controller.rho_switch files.section files.picker scenarios.props_walls files.path files.save files.note"
probe_args=()
for k in $keys; do probe_args+=(--print-item "$k"); done
cd "$WORK" || fail "no work directory"
"$MMSIM" --size 1280x1400 --paused --exit-after 0.1 "${probe_args[@]}" --echo-input >"$WORK/out.txt" 2>"$WORK/err.txt" &
APP_PID=$!

# The centre of item KEY, from the last line the probe printed for it
# (waiting for the first: an item is reported once it is drawn).
where() {
  wait_for_line "$WORK/out.txt" "^mmsim: item $1 at " 20 >/dev/null || fail "mmsim did not report $1"
  item_centre "$(grep -E "^mmsim: item $1 at " "$WORK/out.txt" | tail -1)"
}
# Scrolls the panel (the wheel over it) until item KEY is inside the window:
# the section sits below the fold once opened.
into_view() { # KEY
  local x y i
  for i in $(seq 60); do
    read -r x y < <(where "$1")
    [ "$y" -gt 20 ] && [ "$y" -lt 1380 ] && return 0
    # Two points in turn, so that each move is an input.
    act "input motion $x $((700 + i % 2))" xdotool mousemove --window "$wid" "$x" $((700 + i % 2))
    act 'input wheel -1' xdotool click 5
  done
  fail "$1 is still outside the window at y = $y"
}
# Waits until item KEY stays where it is over two frames that each took an
# input: after Open the panel's content changes, and its layout takes a
# frame or more to settle, more under a sanitizer's slow frames; a place
# read before that is stale.
settle() { # KEY
  local before after i
  for i in $(seq 30); do
    before=$(where "$1")
    for _ in 1 2; do
      parked=$((1 - parked))
      act "input motion 300 $((400 + parked))" xdotool mousemove --window "$wid" 300 $((400 + parked))
    done
    after=$(where "$1")
    [ "$before" = "$after" ] && return 0
  done
  fail "$1 is still moving (last at $after)"
}
# Clicks item KEY and waits for ACK. A move off the panel first (to one of
# two points in turn, so that each move is an input) makes sure that the
# move onto the item is one too, even when the pointer is already there.
parked=0
click() { # KEY ACK
  local x y
  parked=$((1 - parked))
  act "input motion 300 $((400 + parked))" xdotool mousemove --window "$wid" 300 $((400 + parked))
  into_view "$1"
  settle "$1"
  read -r x y < <(where "$1")
  act "input motion $x $y" xdotool mousemove --window "$wid" "$x" "$y"
  act "$2" xdotool click 1
}

wait_for_line "$WORK/out.txt" '^mmsim: item files.section ' 20 >/dev/null || fail "mmsim did not report the section"
wid=$(find_window) || true
[ -n "$wid" ] || fail "no mmsim window appeared"
xdotool windowfocus --sync "$wid" 2>/dev/null || true

# First a refused edit (rho' = 10 breaks rho' < rho): its rule shows in red
# under the field. Opening another scenario must clear it.
read -r x y < <(where controller.rho_switch)
act "input motion $x $y" xdotool mousemove --window "$wid" "$x" "$y"
enter_text 10 "status controller\.rho_switch = 10 not applied: .*"
wait_for_line "$WORK/out.txt" '^mmsim: item rejected\.controller\.rho_switch at ' 20 >/dev/null ||
  fail "the refusal of rho' = 10 is not shown under its field"
click files.section 'input button 1 up'
click files.picker 'input button 1 up'
click scenarios.props_walls 'status opened .*/props_walls\.toml'
wait_for_line "$WORK/out.txt" '^mmsim: item rejected\.controller\.rho_switch gone$' 20 >/dev/null ||
  fail "the refusal of rho' = 10 in paper_3r still shows after opening props_walls"
settle files.path
into_view files.path
read -r x y < <(where files.path)
act "input motion $x $y" xdotool mousemove --window "$wid" "$x" "$y"
enter_text mine 'input key Return'
click files.save 'status saved mine\.toml'
[ -f "$WORK/mine.toml" ] || fail "Save did not write mine.toml: $(ls "$WORK")"
# The outcome is also beside the button, where the user looks: the note
# sits under Save, less than three lines below it (the status line is at
# the panel's top, scrolled out of view here).
act "input motion 300 420" xdotool mousemove --window "$wid" 300 420
read -r _ save_y < <(where files.save)
read -r _ note_y < <(where files.note)
[ "$note_y" -gt "$save_y" ] && [ $((note_y - save_y)) -lt 75 ] ||
  fail "the note 'saved mine.toml' is at y = $note_y, not just under Save at y = $save_y"
grep -q '^\[\[walls\]\]' "$WORK/mine.toml" || fail "mine.toml is not props_walls (no [[walls]]): $(head -5 "$WORK/mine.toml")"

echo "# mark" >>"$WORK/mine.toml"
click files.save 'status overwrite mine\.toml\?'
grep -q '^# mark$' "$WORK/mine.toml" || fail "mine.toml was overwritten before the answer"
act 'status saved mine\.toml' xdotool key Return
grep -q '^# mark$' "$WORK/mine.toml" && fail "Return (yes) did not write mine.toml again"
[ ! -e "$WORK/mine" ] || fail "Save wrote an extensionless file 'mine'"

act 'input motion 300 400' xdotool mousemove --window "$wid" 300 400
act 'input key Space' xdotool key space
wait_app 90
[ "$APP_RC" -eq 0 ] || fail "mmsim exited with $APP_RC: $(cat "$WORK/err.txt")"
grep '^mmsim: status' "$WORK/out.txt" | sed "s/^/$TEST_NAME: /"
echo "$TEST_NAME: PASS"
