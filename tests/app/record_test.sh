#!/usr/bin/env bash
# mmsim --record DIR: a PNG sequence in the format of mmsim-headless render,
# 30 frames per simulated second from t = 0, and DIR/frames.json listing them.
#   record_test.sh MMSIM
set -u
MMSIM=$1
TEST_NAME=app.record
. "$(dirname "$0")/xvfb_lib.sh"
start_xvfb 1280x720
timeout 120 "$MMSIM" --size 1280x720 --exit-after 1 --record "$WORK/rec" >"$WORK/out.txt" 2>"$WORK/err.txt" ||
  fail "mmsim exited with $?"
manifest="$WORK/rec/frames.json"
[ -f "$manifest" ] || fail "no frames.json"
pngs=$(find "$WORK/rec" -name 'frame_*.png' | wc -l)
count=$(python3 -c "import json,sys; m=json.load(open(sys.argv[1])); print(m['count'])" "$manifest")
check=$(python3 - "$manifest" <<'PY'
import json, sys, os
m = json.load(open(sys.argv[1]))
d = os.path.dirname(sys.argv[1])
bad = []
for k, f in enumerate(m["frames"]):
    if f["index"] != k or abs(f["t"] - k / m["fps"]) > 1e-9:
        bad.append(f"frame {k}: index/t {f['index']} {f['t']}")
    if f["step"] * m["dt"] < f["t"] - 1e-9:
        bad.append(f"frame {k} shows step {f['step']} before its time {f['t']}")
    if f["mode"] not in "empt" or not os.path.exists(os.path.join(d, f["file"])):
        bad.append(f"frame {k}: {f}")
    with open(os.path.join(d, f["file"]), "rb") as png:
        if png.read(8) != b"\x89PNG\r\n\x1a\n":
            bad.append(f"{f['file']} is not a PNG")
print("; ".join(bad[:3]) if bad else "ok")
PY
)
[ "$count" -eq 31 ] || fail "frames.json counts $count frames, want 31 (t = 0 .. 1 s at 30 fps)"
[ "$pngs" -eq "$count" ] || fail "$pngs PNG files, frames.json counts $count"
[ "$check" = ok ] || fail "$check"
echo "$TEST_NAME: PASS ($count frames, times and files as in frames.json)"
