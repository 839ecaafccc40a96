#!/usr/bin/env bash
# The include graph keeps to the layers (scripts/check_layers.py): the tree
# as it is passes, and a copy of it with one include that runs up a layer
# (the controller including the simulation) fails, naming the file.
#   layers_test.sh SOURCE_DIR
set -u
src=$1
work=$(mktemp -d "${TMPDIR:-/tmp}/mmsim-layers.XXXXXX")
trap 'rm -rf "$work"' EXIT
fail() {
  echo "layers: FAIL: $*"
  exit 1
}
python3 "$src/scripts/check_layers.py" "$src" >"$work/out.txt" || fail "the tree breaks a layer: $(cat "$work/out.txt")"
mkdir "$work/tree"
cp -r "$src/src" "$src/headless" "$src/python" "$work/tree/"
printf '#include "core/sim/run.hpp"\n' >>"$work/tree/src/core/control/mode.hpp"
printf '#include "app/app_state.hpp"\n' >>"$work/tree/headless/main.cpp"
printf '#include "app/app_state.hpp"\n' >>"$work/tree/python/module.cpp"
python3 "$src/scripts/check_layers.py" "$work/tree" >"$work/bad.txt" && fail "an upward include passed"
grep -q '^src/core/control/mode.hpp:[0-9]*: #include "core/sim/run.hpp": core/control is below core/sim$' "$work/bad.txt" ||
  fail "the upward include in the core was not named: $(cat "$work/bad.txt")"
grep -q '^headless/main.cpp:[0-9]*: #include "app/app_state.hpp": headless may include only' "$work/bad.txt" ||
  fail "headless including the window was not named: $(cat "$work/bad.txt")"
grep -q '^python/module.cpp:[0-9]*: #include "app/app_state.hpp": python may include only' "$work/bad.txt" ||
  fail "the Python module including the window was not named: $(cat "$work/bad.txt")"
echo "layers: PASS"
