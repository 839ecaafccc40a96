#!/usr/bin/env bash
# Your own robot in the window (docs/scenarios.md, "Your own robot"), under
# Xvfb, at 1280x1400, paused at first:
#   1. a file with q2 held to 1.5 +- 0.3 rad, which an earlier interval
#      budget refused with a far target, opens;
#   2. dtau^t = 0.2 typed into its field is refused (the dwell time in e),
#      with "Apply the suggested fix" under it; one click puts the fix in
#      force: dtau^t = 0.2 with the plan's other change;
#   3. six wheel notches out about the target, and the target dragged 6 m
#      up (the camera's scale from --print-target-pixel, 1.15 a notch:
#      src/app/input.hpp); then Space runs the sim for 8 s.
# The dump holds dtau^t = 0.2 and the fix's change; the trace ends at 8 s
# with the reference at the drop point, and the run went on in e-m cycles.
#   own_robot_test.sh MMSIM
set -u
TEST_NAME=app.own_robot
MMSIM=$1
# shellcheck source=xvfb_lib.sh
. "$(dirname "$0")/xvfb_lib.sh"

start_xvfb 1280x1400
cat >"$WORK/tight.toml" <<'TOML'
name = "q2 held to 1.5 +- 0.3 rad"
[platform]
x = 0.976995
y = 2.972106
theta = -2.8
[[joints]]
type = "revolute"
length = 0.7
q0 = 0.8
q_star = 0.8
[[joints]]
type = "revolute"
length = 0.7
min = 1.2
max = 1.8
q0 = 1.5
q_star = 1.5
[[joints]]
type = "revolute"
length = 0.7
min = -2.0944
max = 2.0944
q0 = 0.5
q_star = 0.5
[target]
x = 0.0
y = 0.0
[sim]
duration = 60.0
TOML
"$MMSIM" "$WORK/tight.toml" --size 1280x1400 --paused --exit-after 8 --print-target-pixel \
  --print-item controller.dtau_t --print-item fix.controller.dtau_t --trace "$WORK/trace.csv" \
  --dump-params-on-exit "$WORK/params.toml" --echo-input >"$WORK/out.txt" 2>"$WORK/err.txt" &
APP_PID=$!

camera=$(wait_for_line "$WORK/out.txt" '^mmsim: camera ' 20) || fail "mmsim printed no camera line: $(cat "$WORK/err.txt")"
target=$(wait_for_line "$WORK/out.txt" '^mmsim: target at pixel ' 5) || fail "mmsim printed no target pixel"
wid=$(find_window) || true
[ -n "$wid" ] || fail "no mmsim window appeared"
xdotool windowfocus --sync "$wid" 2>/dev/null || true
read -r ppm < <(echo "$camera" | awk '{print $7}')
read -r tx ty < <(echo "$target" | awk '{printf "%d %d\n", $5 + 0.5, $6 + 0.5}')

# The centre of item KEY, from the last line the probe printed for it.
where() {
  wait_for_line "$WORK/out.txt" "^mmsim: item $1 at " 20 >/dev/null || fail "mmsim did not draw $1"
  item_centre "$(grep -E "^mmsim: item $1 at " "$WORK/out.txt" | tail -1)"
}
# A move off the panel first (one of two points in turn, so that each is an
# input), then onto item KEY.
parked=0
point_at() {
  local x y
  parked=$((1 - parked))
  act "input motion 300 $((400 + parked))" xdotool mousemove --window "$wid" 300 $((400 + parked))
  read -r x y < <(where "$1")
  act "input motion $x $y" xdotool mousemove --window "$wid" "$x" "$y"
}

# 2. The refused edit, and its suggested fix.
point_at controller.dtau_t
enter_text 0.2 "status controller\.dtau_t = 0\.2 not applied: .*dwell time in e.*"
point_at fix.controller.dtau_t
act 'status applied the suggested fix: controller\.u_q_max = .*' xdotool click 1

# 3. Zoom out about the target, then drag it 6 m up.
act "input motion $tx $ty" xdotool mousemove --window "$wid" "$tx" "$ty"
act_all 6 'input wheel -1' xdotool click --repeat 6 --delay 20 5
up=$(awk -v p="$ppm" 'BEGIN { printf "%d\n", 6 * p / 1.15 ^ 6 + 0.5 }')
act 'input button 1 down' xdotool mousedown 1
for i in $(seq 1 20); do
  act "input motion $tx $((ty - up * i / 20))" xdotool mousemove --window "$wid" "$tx" $((ty - up * i / 20))
done
act 'input button 1 up' xdotool mouseup 1
act 'input motion 310 410' xdotool mousemove --window "$wid" 310 410
act 'input key Space' xdotool key space

wait_app 180
[ "$APP_RC" -eq 0 ] || fail "mmsim exited with $APP_RC: $(cat "$WORK/err.txt")"
grep '^mmsim: status' "$WORK/out.txt" | sed "s/^/$TEST_NAME: /"
python3 - "$WORK/params.toml" "$WORK/trace.csv" <<'PY' || fail "the dump or the trace is wrong"
import csv, math, sys, tomllib
p = tomllib.load(open(sys.argv[1], "rb"))
c = p["controller"]
bad = []
if c["dtau_t"] != 0.2: bad.append(f"dtau_t = {c['dtau_t']}, not the typed 0.2")
# The fix keeps the typed dtau^t and changes another controller key (the
# joint rates, written per joint, are the plan's smallest change here).
rates = [j["u_q_max"] for j in p["joints"]]
changed = [k for k, v in (("delta_m_switch", 0.05), ("eps_e_switch", 0.15)) if c[k] != v]
if max(rates) >= 2.0 and not changed and c.get("predictive_switch", True):
    bad.append(f"no change of the fix in force: {c}, rates {rates}")
rows = list(csv.DictReader(open(sys.argv[2])))
last = rows[-1]
if float(last["t"]) < 7.99: bad.append(f"the trace ends at t = {last['t']} s, not 8")
ref = (float(last["ref_x"]), float(last["ref_y"]))
if math.hypot(ref[0], ref[1] - 6.0) > 0.1: bad.append(f"the reference ends at {ref}, not 6 m up at (0, 6)")
modes = [r["mode"] for r in rows]
runs = [m for i, m in enumerate(modes) if i == 0 or m != modes[i - 1]]
cycles = sum(1 for a, b, c2 in zip(runs, runs[1:], runs[2:]) if (a, b, c2) == ("e", "t", "m"))
print(f"app.own_robot: dtau_t {c['dtau_t']}, u_q_max {rates}; {len(rows)} rows to t = {last['t']} s; "
      f"reference {ref}; {cycles} e-m cycles")
if cycles < 2: bad.append(f"{cycles} e-m cycles: the run did not go on after the drag")
for b in bad:
    print("app.own_robot:", b)
sys.exit(1 if bad else 0)
PY
echo "$TEST_NAME: PASS"
