#!/usr/bin/env bash
# Undo and redo of a live edit, under Xvfb. mmsim starts paused on the
# built-in paper_3r; the test types rho' = 3 into its field (found by
# --print-item) and applies it, then presses Ctrl+Z (undone), Ctrl+Shift+Z
# (redone) and Ctrl+Z again, each acknowledged on the status line with what
# it changed ("undone: rho' 3 -> 4"), and runs.
# rho' must be back at the file's 4: the trace's first e -> t -> m comes at
# ||J+|| near 4 (3.86 at t = 1.219 s, as with no edit at all), not near 3,
# and the dump of the parameters in force says rho_switch = 4.
#   undo_test.sh MMSIM
set -u
TEST_NAME=app.undo
MMSIM=$1
# shellcheck source=xvfb_lib.sh
. "$(dirname "$0")/xvfb_lib.sh"

start_xvfb 1280x720
"$MMSIM" --size 1280x720 --paused --exit-after 2 --print-item controller.rho_switch --trace "$WORK/trace.csv" \
  --dump-params-on-exit "$WORK/params.toml" --echo-input >"$WORK/out.txt" 2>"$WORK/err.txt" &
APP_PID=$!

point_at_item controller.rho_switch "the rho' field"
enter_text 3.0 'status applied at t = 0\.000 s'
# Off the panel, so the keys go to the window.
act 'input motion 300 400' xdotool mousemove --window "$wid" 300 400
# Each says what it changed: rho' from 3 back to 4, and again.
act "status undone: (ρ'|rho') 3 -> 4 \(at t = 0\.000 s\)" xdotool key ctrl+z
act "status redone: (ρ'|rho') 4 -> 3 \(at t = 0\.000 s\)" xdotool key ctrl+shift+z
act "status undone: (ρ'|rho') 3 -> 4 \(at t = 0\.000 s\)" xdotool key ctrl+z
act 'input key Space' xdotool key space

wait_app 90
[ "$APP_RC" -eq 0 ] || fail "mmsim exited with $APP_RC: $(cat "$WORK/err.txt")"
grep -Eq '^rho_switch = 4(\.0)?$' "$WORK/params.toml" ||
  fail "the dump has $(grep rho_switch "$WORK/params.toml"), not rho_switch = 4"
python3 - "$WORK/trace.csv" <<'PY' || fail "trace check failed"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
first_t = next((r for r in rows if r["mode"] == "t"), None)
if first_t is None:
    print(f"app.undo: no t row in {len(rows)} rows")
    sys.exit(1)
t, j = float(first_t["t"]), float(first_t["jpinv"])
print(f"app.undo: first t ({first_t['from']} -> {first_t['to']}) at t = {t:.3f} s, ||J+|| = {j:.4f}")
sys.exit(0 if first_t["to"] == "m" and 3.5 <= j <= 4.01 and t > 1.1 else 1)
PY
echo "$TEST_NAME: PASS"
