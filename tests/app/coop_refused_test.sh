#!/usr/bin/env bash
# mmsim on a cooperative scenario: refused before any window opens, with
# one message naming the file, the key and what takes the file; exit 2.
#   coop_refused_test.sh MMSIM
set -u
MMSIM=$1
work=$(mktemp -d "${TMPDIR:-/tmp}/mmsim-app-test.XXXXXX")
trap 'rm -rf "$work"' EXIT
env -u DISPLAY -u WAYLAND_DISPLAY -u SDL_VIDEODRIVER HOME="$work" \
  "$MMSIM" coop_bar --exit-after 1 --trace "$work/trace.csv" >"$work/out.txt" 2>"$work/err.txt"
rc=$?
msg=$(cat "$work/err.txt")
if [ "$rc" -eq 2 ] && grep -q "^mmsim: error: .*coop_bar.toml: key 'robots': a cooperative scenario" "$work/err.txt" &&
  grep -q 'mmsim-headless run and render take it' "$work/err.txt" && [ ! -e "$work/trace.csv" ]; then
  echo "app.coop_refused: PASS ($msg)"
  exit 0
fi
echo "app.coop_refused: FAIL: exit $rc: $msg"
exit 1
