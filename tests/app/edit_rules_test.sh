#!/usr/bin/env bash
# The panel's rules under Xvfb, on the built-in paper_3r, paused, in a window
# tall enough for the Joints section (1280x1400), each
# field found by --print-item (the last line for a key is where it is now:
# a rejected edit's rule, in red under its field, moves the fields below):
#   1. rho' = 10 breaks rho' < rho and is refused at its field; eps^e' = 0.2,
#      typed next, applies although the last edit was bad;
#   2. q3's max = -3, below its min -2.0944, is refused: an inverted limit is
#      never in force; so is q3's min = 2.5, above its max, and the message
#      names the min, the field typed into;
#   3. q3* = -0.5 applies and moves the rest pose that m drives the arm to.
# Then the sim runs 4 s. The dump of the parameters in force must hold
# rho' = 4, eps^e' = 0.2, q3's limits as in the file and q3* = -0.5; in the
# trace the first m stretch must end with q3 near -0.5's side (below -0.2;
# with the file's q3* = 0.5 it ends at q3 = 0.157).
#   edit_rules_test.sh MMSIM
set -u
TEST_NAME=app.edit_rules
MMSIM=$1
# shellcheck source=xvfb_lib.sh
. "$(dirname "$0")/xvfb_lib.sh"

start_xvfb 1280x1400
keys="controller.rho_switch controller.eps_e_switch joints.3.max joints.3.min joints.3.q_star"
probe_args=()
for k in $keys; do probe_args+=(--print-item "$k"); done
"$MMSIM" --size 1280x1400 --paused --exit-after 4 "${probe_args[@]}" --trace "$WORK/trace.csv" \
  --dump-params-on-exit "$WORK/params.toml" --echo-input >"$WORK/out.txt" 2>"$WORK/err.txt" &
APP_PID=$!

for k in $keys; do
  line=$(wait_for_line "$WORK/out.txt" "^mmsim: item $k " 20) || fail "mmsim did not report the field $k"
  case "$line" in *"not found"*) fail "$line" ;; esac
done
wid=$(find_window) || true
[ -n "$wid" ] || fail "no mmsim window appeared"
xdotool windowfocus --sync "$wid" 2>/dev/null || true

# The field KEY's centre, from the last line the probe printed for it.
field() {
  local line
  line=$(grep -E "^mmsim: item $1 at " "$WORK/out.txt" | tail -1)
  [ -n "$line" ] || fail "no position for $1"
  item_centre "$line"
}
# type_into KEY TEXT ACK: points at the field KEY, types TEXT and Return.
# First a move off the panel, acknowledged: the frame that takes it comes
# after the one that applied or refused the last edit, so the probe has
# printed any field that edit moved (the move alternates between two
# points, so that each one is an input).
parked=0
type_into() {
  local x y
  parked=$((1 - parked))
  act "input motion $((300 + parked)) 400" xdotool mousemove --window "$wid" $((300 + parked)) 400
  read -r x y < <(field "$1")
  act "input motion $x $y" xdotool mousemove --window "$wid" "$x" "$y"
  enter_text "$2" "$3"
}

type_into controller.rho_switch 10 "status controller\.rho_switch = 10 not applied: 0 < rho' < rho .*"
type_into controller.eps_e_switch 0.2 'status applied at t = 0\.000 s'
type_into joints.3.max -3 "status joints\.3\.max = -3 not applied: .*"
# The refused field is the one named, min here, not its partner.
type_into joints.3.min 2.5 "status joints\.3\.min = 2\.5 not applied: min must be < max .*"
type_into joints.3.q_star -0.5 'status applied at t = 0\.000 s.*'
act 'input motion 310 410' xdotool mousemove --window "$wid" 310 410
act 'input key Space' xdotool key space

wait_app 120
[ "$APP_RC" -eq 0 ] || fail "mmsim exited with $APP_RC: $(cat "$WORK/err.txt")"
grep '^mmsim: status' "$WORK/out.txt" | sed "s/^/$TEST_NAME: /"
python3 - "$WORK/params.toml" "$WORK/trace.csv" <<'PY' || fail "the dump or the trace is wrong"
import csv, sys, tomllib
p = tomllib.load(open(sys.argv[1], "rb"))
c, j3 = p["controller"], p["joints"][2]
bad = []
if c["rho_switch"] != 4: bad.append(f"rho_switch = {c['rho_switch']}, not the file's 4")
if c["eps_e_switch"] != 0.2: bad.append(f"eps_e_switch = {c['eps_e_switch']}, not 0.2")
if (j3["min"], j3["max"]) != (-2.0944, 2.0944): bad.append(f"q3 limits [{j3['min']}, {j3['max']}]")
if j3["q_star"] != -0.5: bad.append(f"q3 q_star = {j3['q_star']}, not -0.5")
rows = list(csv.DictReader(open(sys.argv[2])))
end = next((a for a, b in zip(rows, rows[1:]) if a["mode"] == "m" and b["mode"] != "m"), None)
if end is None:
    bad.append(f"no end of an m stretch in {len(rows)} rows")
else:
    print(f"app.edit_rules: the first m stretch ends at t = {end['t']} s with q3 = {end['q3']}")
    if not float(end["q3"]) < -0.2: bad.append(f"q3 = {end['q3']} at the end of m: not moved towards q3* = -0.5")
print("\n".join("app.edit_rules: " + b for b in bad))
sys.exit(1 if bad else 0)
PY
echo "$TEST_NAME: PASS"
