#!/usr/bin/env bash
# mmsim on a cooperative scenario without a display, where nothing needs a
# window: --print-target-pixel, the one option that needs a draggable
# target, is refused with one message naming the option and the file
# (exit 2, nothing written); --record, --print-item and
# --dump-params-on-exit are taken as for one robot, so without a display
# they exit 3 with the fallback line and no trace left behind.
#   coop_options_test.sh MMSIM
set -u
MMSIM=$1
work=$(mktemp -d "${TMPDIR:-/tmp}/mmsim-app-test.XXXXXX")
trap 'rm -rf "$work"' EXIT
fail() {
  echo "app.coop_options: FAIL: $*"
  exit 1
}
run() {
  env -u DISPLAY -u WAYLAND_DISPLAY -u SDL_VIDEODRIVER HOME="$work" \
    "$MMSIM" coop_bar --exit-after 1 --trace "$work/trace.csv" "$@" >"$work/out.txt" 2>"$work/err.txt"
}
for option in --print-target-pixel; do
  # shellcheck disable=SC2086  # the option and its value are two words
  run $option
  rc=$?
  name=${option%% *}
  [ "$rc" -eq 2 ] || fail "$name: exit $rc, expected 2: $(cat "$work/err.txt")"
  [ "$(wc -l <"$work/err.txt")" -eq 1 ] || fail "$name: more than one line on stderr: $(cat "$work/err.txt")"
  grep -q "^mmsim: error: option '$name': a cooperative run (.*coop_bar.toml) has no draggable target$" "$work/err.txt" ||
    fail "$name: unexpected message: $(cat "$work/err.txt")"
  [ ! -e "$work/trace.csv" ] && [ ! -e "$work/frames" ] && [ ! -e "$work/params.toml" ] ||
    fail "$name: an output was left behind"
done
for option in "" "--record $work/frames" "--print-item controller.rho" "--dump-params-on-exit $work/params.toml"; do
  # shellcheck disable=SC2086  # the option and its value are two words
  run $option
  rc=$?
  [ "$rc" -eq 3 ] || fail "no display ($option): exit $rc, expected 3: $(cat "$work/err.txt")"
done
grep -q '^mmsim: no display available (SDL: .*); use mmsim-headless render' "$work/err.txt" ||
  fail "no display: unexpected message: $(cat "$work/err.txt")"
[ ! -e "$work/trace.csv" ] || fail "no display: a trace was left behind"
echo "app.coop_options: PASS"
