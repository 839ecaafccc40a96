#!/usr/bin/env bash
# docs/sweeps-on-clusters.md shows scripts/sweep-array.sbatch in full: the
# code block after its marker line must be the file's text.
#   docs_script_test.sh SOURCE_DIR
set -u
doc=$1/docs/sweeps-on-clusters.md
script=$1/scripts/sweep-array.sbatch
shown=$(awk '/^<!-- the text of scripts\/sweep-array.sbatch/ { marked = 1; next }
  marked && /^```sh$/ { inside = 1; next }
  inside && /^```$/ { exit }
  inside { print }' "$doc")
if [ -z "$shown" ]; then
  echo "cluster.docs_script: FAIL: no code block after the marker line in $doc"
  exit 1
fi
if [ "$shown" != "$(cat "$script")" ]; then
  echo "cluster.docs_script: FAIL: the script in $doc differs from $script:"
  diff <(printf '%s\n' "$shown") "$script"
  exit 1
fi
echo "cluster.docs_script: PASS ($(printf '%s\n' "$shown" | wc -l) lines)"
