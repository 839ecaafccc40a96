#!/usr/bin/env bash
# Dropping files on the window under Xvfb (XDND, as a file manager does:
# xdnd_drop): mmsim starts paused on paper_3r. A scenario with rho' = 4.5
# dropped on it is opened (the status line says so); then a .toml with an
# unknown key and a .csv are dropped and refused (the status line says
# why) and the running scenario stays the first one. Space runs to
# --exit-after, and the parameters in force (--dump-params-on-exit) are the
# dropped file's.
#   drop_file_test.sh MMSIM XDND_DROP
set -u
TEST_NAME=app.drop_file
MMSIM=$1
DROP=$2
# shellcheck source=xvfb_lib.sh
. "$(dirname "$0")/xvfb_lib.sh"

source_dir=$(cd "$(dirname "$0")/../.." && pwd)
sed -e 's/^name = .*/name = "dropped"/' -e 's/^rho_switch = .*/rho_switch = 4.5/' \
  "$source_dir/assets/scenarios/paper_3r.toml" >"$WORK/tuned scenario.toml"
grep -q '^rho_switch = 4.5$' "$WORK/tuned scenario.toml" || fail "could not write the scenario to drop"
sed -e 's/^rho_switch = .*/rho_swich = 4.5/' "$source_dir/assets/scenarios/paper_3r.toml" >"$WORK/bad.toml"
echo "t,mode" >"$WORK/trace.csv"

start_xvfb 1280x720
"$MMSIM" paper_3r --size 1280x720 --paused --echo-input --exit-after 0.2 \
  --dump-params-on-exit "$WORK/params.toml" >"$WORK/out.txt" 2>"$WORK/err.txt" &
APP_PID=$!
wid=$(find_window) || true
[ -n "$wid" ] || fail "no mmsim window appeared"

# The name has a space: it travels percent-encoded in the file:// URI.
act "status opened $WORK/tuned scenario.toml" "$DROP" "$wid" "$WORK/tuned scenario.toml"
act "status not opened: .*bad.toml.*unknown key 'controller.rho_swich'.*" "$DROP" "$wid" "$WORK/bad.toml"
act "status not opened: $WORK/trace.csv: not a .toml scenario file" "$DROP" "$wid" "$WORK/trace.csv"
grep '^mmsim: status ' "$WORK/out.txt" | sed "s/^/$TEST_NAME: /"
grep -c '^mmsim: input drop$' "$WORK/out.txt" | grep -qx 3 || fail "expected three 'input drop' lines"

xdotool windowfocus --sync "$wid" 2>/dev/null || true
act 'input motion 300 400' xdotool mousemove --window "$wid" 300 400
act 'input key Space' xdotool key space
wait_app 60
[ "$APP_RC" -eq 0 ] || fail "mmsim exited with $APP_RC"
grep -q '^name = "dropped"$' "$WORK/params.toml" || fail "the scenario in force is not the dropped one: $(grep '^name' "$WORK/params.toml")"
grep -q '^rho_switch = 4.5$' "$WORK/params.toml" || fail "rho' in force is not the dropped file's 4.5: $(grep rho_switch "$WORK/params.toml")"
echo "$TEST_NAME: PASS"
