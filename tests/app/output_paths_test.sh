#!/usr/bin/env bash
# mmsim checks its output paths before it opens the window: a path that
# cannot be written is refused with exit 2 and one line naming the option,
# the value and why, and nothing is left behind. Run without a display: a
# check that came after SDL's start would exit 3 (no display) instead.
# Also: --help prints the usage on stdout and exits 0.
#   output_paths_test.sh MMSIM
set -u
MMSIM=$1
TEST_NAME=app.output_paths
work=$(mktemp -d "${TMPDIR:-/tmp}/mmsim-app-test.XXXXXX")
trap 'chmod -R u+w "$work" 2>/dev/null; rm -rf "$work"' EXIT
mkdir -p "$work/home" "$work/out"
failures=0

run() {
  env -u DISPLAY -u WAYLAND_DISPLAY -u SDL_VIDEODRIVER HOME="$work/home" \
    "$MMSIM" "$@" >"$work/stdout.txt" 2>"$work/stderr.txt"
  rc=$?
}

# refused OPTION VALUE REGEX: exit 2, one stderr line
# "mmsim: error: option 'OPTION VALUE': ..." matching REGEX, and nothing new in $work/out.
refused() {
  local option=$1 value=$2 regex=$3 line
  run --exit-after 0.1 "$option" "$value"
  line=$(cat "$work/stderr.txt")
  if [ "$rc" -eq 2 ] && [ "$(wc -l <"$work/stderr.txt")" -eq 1 ] &&
    [[ "$line" == "mmsim: error: option '$option $value': "* ]] && grep -Eq "$regex" "$work/stderr.txt" &&
    [ -z "$(find "$work/out" -newer "$work/stamp" ! -path "$work/out" -print -quit)" ]; then
    echo "$TEST_NAME: ok: $option $value: $line"
  else
    echo "$TEST_NAME: FAIL: $option $value: exit $rc, expected 2 and /$regex/: $line"
    find "$work/out" -newer "$work/stamp" | sed 's/^/  left behind: /'
    failures=$((failures + 1))
  fi
}

touch "$work/out/afile"
mkdir -p "$work/out/ro"
chmod 555 "$work/out/ro"
sleep 0.01
touch "$work/stamp"

refused --screenshot-on-exit "$work/out/missing/shot.png" "cannot write '$work/out/missing/shot.png': No such file or directory"
refused --record "$work/out/afile" "'$work/out/afile': it is not a directory"
refused --record "$work/out/missing/frames" "cannot create directory '$work/out/missing/frames': No such file or directory"
refused --trace "$work/out/missing/trace.csv" "No such file or directory"
refused --trace "$work/out" "it exists and is not a regular file"
refused --dump-params-on-exit "$work/out/missing/params.toml" "No such file or directory"
# An unwritable directory: /proc takes no new files, whoever runs this.
refused --trace /proc/mmsim-trace.csv "cannot write '/proc/mmsim-trace.csv'"
refused --record /proc/mmsim-frames "cannot create directory '/proc/mmsim-frames'"
if [ "$(id -u)" -ne 0 ]; then  # root writes through the permission bits
  refused --screenshot-on-exit "$work/out/ro/shot.png" "Permission denied"
  refused --record "$work/out/ro" "Permission denied"
fi

# Writable paths pass the check; the run then stops at the missing display
# (exit 3), leaving neither the directory the check made nor a temporary.
run --exit-after 0.1 --record "$work/out/frames" --trace "$work/out/t.csv" \
  --screenshot-on-exit "$work/out/s.png" --dump-params-on-exit "$work/out/p.toml"
left=$(find "$work/out" -newer "$work/stamp" ! -path "$work/out")
if [ "$rc" -eq 3 ] && [ -z "$left" ]; then
  echo "$TEST_NAME: ok: writable paths pass, nothing left behind"
else
  echo "$TEST_NAME: FAIL: writable paths: exit $rc (expected 3), left: $left; $(cat "$work/stderr.txt")"
  failures=$((failures + 1))
fi

run --help
if [ "$rc" -eq 0 ] && head -1 "$work/stdout.txt" | grep -q '^usage: mmsim ' && [ ! -s "$work/stderr.txt" ] &&
  grep -q -- '--dump-params-on-exit' "$work/stdout.txt" && grep -q 'F1 ' "$work/stdout.txt"; then
  echo "$TEST_NAME: ok: --help"
else
  echo "$TEST_NAME: FAIL: --help: exit $rc; $(head -3 "$work/stdout.txt") $(cat "$work/stderr.txt")"
  failures=$((failures + 1))
fi

[ "$failures" -eq 0 ] && { echo "$TEST_NAME: PASS"; exit 0; }
echo "$TEST_NAME: FAIL ($failures cases)"
exit 1
