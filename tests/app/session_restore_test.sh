#!/usr/bin/env bash
# Nothing is lost when the window dies, under Xvfb. mmsim starts paused on
# the built-in paper_3r; two edits are applied (rho' = 3, eps^e' = 0.2),
# and the window is killed with SIGKILL. The state folder
# ($XDG_STATE_HOME/mmsim, here in the test's HOME) must hold its session
# file. The next window says that the last one did not exit cleanly; it
# offers Restore and exits cleanly. A third, started with --restore, opens
# the killed window's parameters: its --dump-params-on-exit has rho' = 3 and
# eps^e' = 0.2, and after its clean exit the state folder is empty.
#   session_restore_test.sh MMSIM
set -u
TEST_NAME=app.session_restore
MMSIM=$1
# shellcheck source=xvfb_lib.sh
. "$(dirname "$0")/xvfb_lib.sh"

start_xvfb 1280x720
state="$HOME/.local/state/mmsim"
"$MMSIM" --size 1280x720 --paused --print-item controller.rho_switch --print-item controller.eps_e_switch \
  --echo-input >"$WORK/out.txt" 2>"$WORK/err.txt" &
APP_PID=$!
point_at_item controller.rho_switch "the rho' field"
enter_text 3.0 'status applied at t = 0\.000 s'
act 'input motion 300 400' xdotool mousemove --window "$wid" 300 400
line=$(grep -E "^mmsim: item controller.eps_e_switch at " "$WORK/out.txt" | tail -1)
read -r fx fy < <(item_centre "$line")
act "input motion $fx $fy" xdotool mousemove --window "$wid" "$fx" "$fy"
# The same status as the first edit's, which the echo does not repeat: the
# Return is the acknowledgement, then the session file must catch up.
enter_text 0.2 'input key Return'
for _ in $(seq 100); do
  grep -qs '^eps_e_switch = 0.2' "$state"/session-*.toml && break
  sleep 0.1
done
kill -KILL "$APP_PID"
wait "$APP_PID" 2>/dev/null
session=$(ls "$state"/session-*.toml 2>/dev/null | head -1)
[ -n "$session" ] || fail "no session file in $state after the kill: $(ls -la "$state" 2>&1)"
grep -q '^rho_switch = 3' "$session" && grep -q '^eps_e_switch = 0.2' "$session" ||
  fail "the session file does not hold both edits: $(grep -E 'rho_switch|eps_e_switch' "$session")"

"$MMSIM" --size 1280x720 --paused --exit-after 0.1 --echo-input >"$WORK/out.txt" 2>"$WORK/err.txt" &
APP_PID=$!
wait_for_line "$WORK/out.txt" '^mmsim: status the last window did not exit cleanly; its parameters are in .*session-[0-9]+\.toml: Restore' 30 >/dev/null ||
  fail "the next window does not say that the last one did not exit cleanly: $(grep status "$WORK/out.txt" | head -3)"
wid=$(find_window) || true
act 'input key Space' xdotool key space
wait_app 60
[ "$APP_RC" -eq 0 ] || fail "the second window exited with $APP_RC: $(cat "$WORK/err.txt")"
[ -f "$session" ] || fail "the second window removed the killed one's file without restoring it"

"$MMSIM" --size 1280x720 --restore --exit-after 0.1 --dump-params-on-exit "$WORK/params.toml" \
  >"$WORK/out.txt" 2>"$WORK/err.txt"
rc=$?
[ "$rc" -eq 0 ] || fail "mmsim --restore exited with $rc: $(cat "$WORK/err.txt")"
grep -Eq '^rho_switch = 3(\.0)?$' "$WORK/params.toml" || fail "restored rho_switch: $(grep rho_switch "$WORK/params.toml")"
grep -Eq '^eps_e_switch = 0\.2$' "$WORK/params.toml" ||
  fail "restored eps_e_switch: $(grep eps_e_switch "$WORK/params.toml")"
left=$(ls "$state" 2>/dev/null)
[ -z "$left" ] || fail "the state folder still holds $left after clean exits"
"$MMSIM" --restore --exit-after 0.1 >/dev/null 2>"$WORK/err.txt"
rc=$?
[ "$rc" -eq 2 ] && grep -q "option '--restore': no window left its parameters in" "$WORK/err.txt" ||
  fail "--restore with nothing to restore: exit $rc, $(cat "$WORK/err.txt")"
echo "$TEST_NAME: PASS"
