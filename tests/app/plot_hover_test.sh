#!/usr/bin/env bash
# The panel plots' hover read-out, under Xvfb, on the built-in paper_3r:
# the sim runs about 2 s of wall time at x10 (T = 60 s, so that it does not
# pause itself at T) and is paused; the pointer then
# rests on the ||J+|| plot (found by --print-item plot.jpinv) at 90 % and at
# 60 % of its width, and --echo-input prints each read-out ("mmsim: readout t = T s;
# ||J+|| = V"). Each must name a sample of the run: the trace's jpinv at
# that t equals V to the read-out's 4 digits, and the left point is earlier.
#   plot_hover_test.sh MMSIM
set -u
TEST_NAME=app.plot_hover
MMSIM=$1
# shellcheck source=xvfb_lib.sh
. "$(dirname "$0")/xvfb_lib.sh"

start_xvfb 1280x1900
"$MMSIM" --size 1280x1900 --paused --set sim.duration=60 --print-item plot.jpinv --trace "$WORK/trace.csv" --echo-input \
  >"$WORK/out.txt" 2>"$WORK/err.txt" &
APP_PID=$!

point_at_item plot.jpinv "the ||J+|| plot"
act 'input motion 300 400' xdotool mousemove --window "$wid" 300 400
# x10 (the most), so that the samples fill more of the 10 s plot window.
for _ in $(seq 11); do act 'input key =' xdotool key equal; done
act 'input key Space' xdotool key space
sleep 2
act 'input key Space' xdotool key space
line=$(grep -E "^mmsim: item plot.jpinv at " "$WORK/out.txt" | tail -1)
read -r x0 y0 x1 y1 < <(echo "$line" | awk '{print int($5), int($6), int($7), int($8)}')
y=$(((y0 + y1) / 2))
for frac in 90 60; do
  x=$((x0 + (x1 - x0) * frac / 100))
  act "readout t = .*" xdotool mousemove --window "$wid" "$x" "$y"
done
act 'input motion 300 401' xdotool mousemove --window "$wid" 300 401
xdotool key q  # quits: no frame follows to acknowledge it
wait_app 60
[ "$APP_RC" -eq 0 ] || fail "mmsim exited with $APP_RC: $(cat "$WORK/err.txt")"
grep '^mmsim: readout' "$WORK/out.txt" | sed "s/^/$TEST_NAME: /"
python3 - "$WORK/out.txt" "$WORK/trace.csv" <<'PY' || fail "the read-outs do not match the run"
import csv, re, sys
reads = [(float(m[0]), float(m[1])) for m in re.findall(r"^mmsim: readout t = ([0-9.]+) s; \S+ = ([-0-9.e+]+)$",
                                                       open(sys.argv[1]).read(), re.M)]
rows = {round(float(r["t"]), 6): float(r["jpinv"]) for r in csv.DictReader(open(sys.argv[2]))}
bad = []
if len(reads) < 2: bad.append(f"{len(reads)} read-outs, not 2")
for t, v in reads:
    want = rows.get(round(t, 6))
    if want is None: bad.append(f"t = {t}: no trace row")
    elif abs(v - want) > 1e-3 * abs(want): bad.append(f"t = {t}: read-out {v}, trace {want}")
if len(reads) >= 2 and not reads[-1][0] < reads[-2][0]: bad.append(f"the left point ({reads[-1][0]}) is not earlier")
if len(reads) >= 2 and not reads[-2][0] > 0.5: bad.append(f"the right point is at t = {reads[-2][0]}")
print("\n".join("app.plot_hover: " + b for b in bad))
sys.exit(1 if bad else 0)
PY
echo "$TEST_NAME: PASS"
