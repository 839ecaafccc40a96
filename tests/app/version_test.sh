#!/usr/bin/env bash
# mmsim --version without a display: one line "mmsim VERSION (commit HASH)",
# the same version and commit as mmsim-headless --version, exit 0, nothing on
# stderr; --help lists the option.
#   version_test.sh MMSIM MMSIM_HEADLESS VERSION
set -u
MMSIM=$1
HEADLESS=$2
VERSION=$3
work=$(mktemp -d "${TMPDIR:-/tmp}/mmsim-app-test.XXXXXX")
trap 'rm -rf "$work"' EXIT
failures=0
fail() { echo "app.version: FAIL: $1"; failures=$((failures + 1)); }
nodisplay() { env -u DISPLAY -u WAYLAND_DISPLAY -u SDL_VIDEODRIVER HOME="$work" "$@"; }
nodisplay "$MMSIM" --version >"$work/out.txt" 2>"$work/err.txt"
rc=$?
[ "$rc" -eq 0 ] || fail "exit $rc: $(cat "$work/err.txt")"
[ ! -s "$work/err.txt" ] || fail "stderr: $(cat "$work/err.txt")"
[ "$(wc -l <"$work/out.txt")" -eq 1 ] || fail "not one line: $(cat "$work/out.txt")"
commit=$("$HEADLESS" --version | sed -n 's/^mmsim-headless [^ ]* (commit \(.*\))$/\1/p')
[ -n "$commit" ] || fail "mmsim-headless --version: $("$HEADLESS" --version)"
[ "$(cat "$work/out.txt")" = "mmsim $VERSION (commit $commit)" ] ||
  fail "'$(cat "$work/out.txt")', expected 'mmsim $VERSION (commit $commit)'"
nodisplay "$MMSIM" --help >"$work/help.txt" 2>&1 || fail "--help exited non-zero"
grep -q '^  --version ' "$work/help.txt" || fail "--help does not list --version"
if [ "$failures" -eq 0 ]; then
  echo "app.version: PASS ($(cat "$work/out.txt"))"
  exit 0
fi
exit 1
