#!/usr/bin/env bash
# The run length T under Xvfb: the window pauses when t reaches T, says so
# on the status line ("T = 1 s reached: paused; Space runs on"), and Space
# runs on past it. mmsim runs paper_3r with T = 1 s, twice, with a trace:
#   1. after the note, 1.5 s of wall time and Q: the trace ends at t = 1 s;
#   2. after the note, Space, 1.5 s and Q: the trace goes past t = 1.3 s.
#   end_pause_test.sh MMSIM
set -u
TEST_NAME=app.end_pause
MMSIM=$1
# shellcheck source=xvfb_lib.sh
. "$(dirname "$0")/xvfb_lib.sh"

start_xvfb 1000x600

# last_t TRACE: the t of the trace's last row.
last_t() { tail -1 "$1" | cut -d, -f1; }

run_once() { # NAME X KEYS_AFTER_THE_NOTE...: X, where the pointer goes (a new place each run, so that the move is an input)
  local name=$1 x=$2
  shift 2
  "$MMSIM" --size 1000x600 --set sim.duration=1 --trace "$WORK/$name.csv" --echo-input \
    >"$WORK/out.txt" 2>"$WORK/err.txt" &
  APP_PID=$!
  wait_for_line "$WORK/out.txt" '^mmsim: status T = 1 s reached: paused; Space runs on$' 60 >/dev/null ||
    fail "no note at T: $(grep '^mmsim: status' "$WORK/out.txt" | tail -3)"
  wid=$(find_window) || true
  [ -n "$wid" ] || fail "no mmsim window appeared"
  xdotool windowfocus --sync "$wid" 2>/dev/null || true
  act "input motion $x 300" xdotool mousemove --window "$wid" "$x" 300
  for key in "$@"; do act "input key ${key^}" xdotool key "$key"; done
  sleep 1.5
  act 'input key Q' xdotool key q
  wait_app 30
  [ "$APP_RC" -eq 0 ] || fail "mmsim exited with $APP_RC: $(cat "$WORK/err.txt")"
}

run_once paused 200
t=$(last_t "$WORK/paused.csv")
python3 -c "import sys; sys.exit(0 if abs(float('$t') - 1.0) < 1e-9 else 1)" ||
  fail "paused at T, the trace should end at t = 1 s; it ends at t = $t"
echo "$TEST_NAME: paused at T: the trace ends at t = $t s"

run_once runs_on 210 space
t=$(last_t "$WORK/runs_on.csv")
python3 -c "import sys; sys.exit(0 if float('$t') > 1.3 else 1)" ||
  fail "Space should run on past T; the trace ends at t = $t"
echo "$TEST_NAME: Space ran on to t = $t s"
echo "$TEST_NAME: PASS"
