#!/usr/bin/env bash
# mmsim without a display: one line on stderr naming the fallback, exit 3,
# and no trace file left behind.
#   no_display_test.sh MMSIM
set -u
MMSIM=$1
work=$(mktemp -d "${TMPDIR:-/tmp}/mmsim-app-test.XXXXXX")
trap 'rm -rf "$work"' EXIT
env -u DISPLAY -u WAYLAND_DISPLAY -u SDL_VIDEODRIVER HOME="$work" \
  "$MMSIM" --exit-after 1 --trace "$work/trace.csv" >"$work/out.txt" 2>"$work/err.txt"
rc=$?
lines=$(wc -l <"$work/err.txt")
msg=$(cat "$work/err.txt")
if [ "$rc" -eq 3 ] && [ "$lines" -eq 1 ] && grep -q '^mmsim: no display available (SDL: .*); use mmsim-headless render' "$work/err.txt" &&
  [ ! -e "$work/trace.csv" ]; then
  echo "app.no_display: PASS ($msg)"
  exit 0
fi
echo "app.no_display: FAIL: exit $rc, $lines stderr lines: $msg"
ls "$work"
exit 1
