#!/usr/bin/env bash
# cmake --install into a scratch prefix, then as a user of it would:
#   - the programs, the scenarios, the headers and the package are where
#     docs/library.md says, and only the public headers, each of whose
#     includes is installed too;
#   - the prefix copied elsewhere (the original removed), run from a
#     directory outside the trees: a bare name is read from the copy's
#     share/mmsim/scenarios, never from the source tree (a scenario removed
#     from the copy is unknown, though the source tree has it);
#   - tests/install/consumer, configured with find_package(mmsim) on the
#     copy, built and run: it loads paper_3r by name, runs 1000 steps and
#     prints the mode, the same mode the installed mmsim-headless traces
#     (and again at 1500 steps, where the mode is another).
#   install_test.sh CMAKE BUILD_DIR SOURCE_DIR CXX_COMPILER [LAUNCHER]
set -u
CMAKE=$1
BUILD=$2
SRC=$3
CXX=$4
LAUNCHER=${5:-}
work=$(mktemp -d "${TMPDIR:-/tmp}/mmsim-install-test.XXXXXX")
trap 'rm -rf "$work"' EXIT
failures=0
fail() { echo "install: FAIL: $1"; failures=$((failures + 1)); }
done_() {
  if [ "$failures" -eq 0 ]; then
    echo "install: PASS"
    exit 0
  fi
  exit 1
}
# Nothing below may come from the trees by accident.
case "$work" in "$SRC"/* | "$BUILD"/*)
  echo "install: FAIL: scratch directory $work lies inside the source or build tree"
  exit 1
  ;;
esac
unset MMSIM_SCENARIO_DIR

"$CMAKE" --install "$BUILD" --prefix "$work/prefix" >"$work/install.log" 2>&1 || {
  fail "cmake --install: $(tail -5 "$work/install.log")"
  done_
}
cp -a "$work/prefix" "$work/moved" && rm -rf "$work/prefix"
P=$work/moved
libdir=$(cd "$P" && dirname "$(ls -d lib*/cmake/mmsim)" | xargs dirname)

# What is installed where.
for f in bin/mmsim bin/mmsim-headless; do [ -x "$P/$f" ] || fail "no program $f"; done
for f in "$SRC"/assets/scenarios/*.toml; do
  [ -f "$P/share/mmsim/scenarios/$(basename "$f")" ] || fail "scenario $(basename "$f") not installed"
done
for f in mmsimConfig.cmake mmsimConfigVersion.cmake mmsimTargets.cmake; do
  [ -f "$P/$libdir/cmake/mmsim/$f" ] || fail "no $libdir/cmake/mmsim/$f"
done
for lib in util model path control spec sim io study; do
  [ -f "$P/$libdir/libmm_$lib.a" ] || fail "no $libdir/libmm_$lib.a"
done
inc=$P/include/mmsim
for h in core/io/scenario_loader.hpp core/io/run_loader.hpp core/sim/run.hpp core/sim/simulation.hpp \
  core/control/mode.hpp core/util/input_error.hpp; do
  [ -f "$inc/$h" ] || fail "public header $h not installed"
done
# The loader's internals and the sweeps are not public.
for h in core/io/toml_reader.hpp core/io/sections.hpp core/study/sweep_runner.hpp; do
  [ ! -e "$inc/$h" ] || fail "internal header $h installed"
done
# Every include of an installed header is installed (cmake/install.cmake's list is closed).
while IFS= read -r header; do
  while IFS= read -r included; do
    [ -f "$inc/$included" ] || fail "${header#"$inc"/} includes $included, which is not installed"
  done < <(sed -n 's/^[[:space:]]*#[[:space:]]*include[[:space:]]*"\([^"]*\)".*/\1/p' "$header")
done < <(find "$inc" -name '*.hpp')
# No installed file names the source or the build tree (the package must be relocatable).
if grep -rlF -e "$SRC/" -e "$BUILD/" "$P/$libdir/cmake" "$P/include" "$P/share" >"$work/leaks.txt"; then
  fail "installed files name the trees: $(tr '\n' ' ' <"$work/leaks.txt")"
fi

# The copied programs, run from elsewhere.
mkdir "$work/cwd" && cd "$work/cwd" || exit 1
# run_named NAME: the source the summary names ("scenario   NAME (SOURCE)").
run_named() {
  "$P/bin/mmsim-headless" run "$1" --duration 0.05 >"$work/run.out" 2>"$work/run.err"
  echo "rc=$? $(sed -n 's/^scenario .*(\(.*\))$/\1/p' "$work/run.out")"
}
for name in paper_3r prismatic_4; do
  got=$(run_named "$name")
  [ "$got" = "rc=0 $P/share/mmsim/scenarios/$name.toml" ] || fail "run $name: $got; $(cat "$work/run.err")"
done
rm "$P/share/mmsim/scenarios/pr_arm.toml"
got=$(run_named pr_arm)
if [ "${got%% *}" != rc=2 ] || ! grep -q "no built-in scenario of that name" "$work/run.err"; then
  fail "pr_arm, removed from the copy, was still found ($got): the source tree was read"
fi
"$P/bin/mmsim-headless" --version >"$work/version.txt" 2>&1 || fail "mmsim-headless --version: $(cat "$work/version.txt")"
grep -qx "mmsim-headless [0-9.]* (commit [0-9a-z]*)" "$work/version.txt" || fail "version: $(cat "$work/version.txt")"

# A program on the package.
launcher=()
[ -n "$LAUNCHER" ] && launcher=("-DCMAKE_CXX_COMPILER_LAUNCHER=$LAUNCHER")
if ! "$CMAKE" -S "$SRC/tests/install/consumer" -B "$work/consumer" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_CXX_COMPILER="$CXX" "${launcher[@]}" -DCMAKE_PREFIX_PATH="$P" >"$work/configure.log" 2>&1; then
  fail "consumer configure: $(tail -20 "$work/configure.log")"
  done_
fi
grep -qF "scenarios in $P/share/mmsim/scenarios" "$work/configure.log" ||
  fail "mmsim_SCENARIO_DIR is not the copy's: $(grep 'scenarios in' "$work/configure.log")"
if ! "$CMAKE" --build "$work/consumer" >"$work/build.log" 2>&1; then
  fail "consumer build: $(tail -30 "$work/build.log")"
  done_
fi
# The mode of the same scenario at the same step, from the installed
# program's trace: at step 1000 (t = 1 s) and at 1500, where paper_3r is in
# another mode (paper_3r's dt is 1 ms).
"$P/bin/mmsim-headless" run paper_3r --duration 1.5 --trace "$work/trace.csv" >/dev/null 2>&1 ||
  fail "mmsim-headless run --trace"
modes=""
for steps in 1000 1500; do
  t=$(awk "BEGIN { printf \"%.3f\", $steps / 1000 }")
  MMSIM_SCENARIO_DIR=$P/share/mmsim/scenarios "$work/consumer/consumer" paper_3r $steps >"$work/consumer.out" 2>&1 ||
    fail "consumer run: $(cat "$work/consumer.out")"
  grep -qx "source $P/share/mmsim/scenarios/paper_3r.toml" "$work/consumer.out" ||
    fail "consumer read another file: $(cat "$work/consumer.out")"
  mode=$(sed -n "s/^steps $steps t $t mode \([emtp]\)\$/\1/p" "$work/consumer.out")
  traced=$(awk -F, -v t="$t" 'NR > 1 && $1 + 0 == t + 0 { m = $2 } END { print m }' "$work/trace.csv")
  [ -n "$mode" ] && [ "$mode" = "$traced" ] ||
    fail "consumer: mode '$mode' at step $steps, the trace says '$traced': $(cat "$work/consumer.out")"
  echo "consumer: $(tail -1 "$work/consumer.out"), trace: $traced"
  modes="$modes$mode"
done
[ "${modes:0:1}" != "${modes:1:1}" ] || fail "the same mode at both steps ($modes): the check cannot tell them apart"
done_
