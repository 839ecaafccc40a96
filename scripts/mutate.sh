#!/usr/bin/env bash
# make mutate: applies each semantic mutant of tests/mutants/mutants.txt to
# a copy of the tree, builds the core tests there and runs them; a mutant
# is killed when a test fails. Prints one line per mutant and the score;
# exits 1 if any mutant survives (or does not apply). The working tree is
# never touched.
#   scripts/mutate.sh [BUILD_DIR]   (default build-mutate)
#   MUTANTS="name1 name2" scripts/mutate.sh   only those mutants
set -uo pipefail
cd "$(dirname "$0")/.."
root=$PWD
work=${1:-build-mutate}
mkdir -p "$work"
work=$(cd "$work" && pwd)
src="$work/src-copy"
list="$root/tests/mutants/mutants.txt"
# The core tests: the controller, its conditions, the simulation, the monitor
# and the studies (the sweep's draws and samples).
tests='^(conditions_test|condition_fixes_test|result_fields_test|switching_test|e_guard_test|robot_monitor_test|parameter_edge_test|convergence_study_test|controller_test|mode_laws_test|simulation_test|kinematics_test|tree_kinematics_test|path_following_test|paper_robots_test|sample_draw_test|sweep_test|settle_detector_test)\.'
targets="conditions_test condition_fixes_test result_fields_test switching_test e_guard_test robot_monitor_test parameter_edge_test convergence_study_test controller_test mode_laws_test simulation_test kinematics_test tree_kinematics_test path_following_test paper_robots_test sample_draw_test sweep_test settle_detector_test"
jobs=$(nproc 2>/dev/null || echo 2)

# The tracked files as they are now (uncommitted edits included). Only the
# ones that differ from the copy are written, so that a second run
# rebuilds only what changed (and a file a mutant left is always rewritten).
mkdir -p "$src"
git ls-files -z | while IFS= read -r -d '' f; do
  cmp -s "$f" "$src/$f" 2>/dev/null || { mkdir -p "$src/$(dirname "$f")" && cp "$f" "$src/$f"; }
done
cmake -S "$src" -B "$work/build" -DCMAKE_BUILD_TYPE=Release -DMMSIM_BUILD_BENCH=OFF >"$work/cmake.log" 2>&1 ||
  { echo "mutate: cmake failed (see $work/cmake.log)"; exit 2; }

names=${MUTANTS:-$(grep '^== ' "$list" | cut -c4-)}
killed=0 total=0 survived=""
for name in $names; do
  total=$((total + 1))
  block=$(awk -v n="$name" '$0 == "== " n {on = 1; next} /^== / {on = 0} on' "$list")
  file=$(echo "$block" | sed -n 1p)
  minus=$(echo "$block" | sed -n 's/^-//p')
  plus=$(echo "$block" | sed -n 's/^+//p')
  cp "$root/$file" "$src/$file"
  if ! python3 - "$src/$file" "$minus" "$plus" <<'PY'
import sys
path, old, new = sys.argv[1:4]
text = open(path).read()
if text.count(old + "\n") != 1:
    sys.exit(1)
open(path, "w").write(text.replace(old + "\n", new + "\n"))
PY
  then
    echo "mutate: $name: does not apply to $file (the line changed?)"
    survived="$survived $name(stale)"
    continue
  fi
  if ! cmake --build "$work/build" -j "$jobs" --target $targets >"$work/$name.build.log" 2>&1; then
    echo "mutate: $name: KILLED (does not compile)"
    killed=$((killed + 1))
  elif (cd "$work/build" && ctest -j "$jobs" -R "$tests" >"$work/$name.test.log" 2>&1); then
    echo "mutate: $name: SURVIVED (every core test passed)"
    survived="$survived $name"
  else
    first=$(grep -m1 -E 'Failed|\*\*\*' "$work/$name.test.log" | sed 's/  */ /g' | cut -c1-100)
    echo "mutate: $name: killed by$first"
    killed=$((killed + 1))
  fi
  cp "$root/$file" "$src/$file"
done
echo "mutate: $killed of $total mutants killed${survived:+; survivors:$survived}"
[ "$killed" -eq "$total" ]
