#!/usr/bin/env bash
# cmake/git_commit_script.cmake on scratch directories: the HEAD of a git
# checkout, a new commit once there is one, "unknown" for a directory that is
# no checkout, one inside another checkout, or no git at all; an unchanged
# commit leaves the file as it was (so nothing recompiles).
#   git_commit_test.sh CMAKE SCRIPT
set -u
CMAKE=$1
SCRIPT=$2
work=$(mktemp -d "${TMPDIR:-/tmp}/mmsim-git-commit-test.XXXXXX")
trap 'rm -rf "$work"' EXIT
export HOME=$work GIT_CONFIG_NOSYSTEM=1
GIT=$(command -v git) || { echo "git_commit_script: FAIL: git is not installed (scripts/install-deps.sh test)"; exit 1; }
failures=0
fail() { echo "git_commit_script: FAIL: $1"; failures=$((failures + 1)); }
# gen DIR OUT [GIT]: runs the script; prints the commit it wrote.
gen() {
  "$CMAKE" -DSOURCE_DIR="$1" -DOUTPUT="$2" -DVERSION=1.2.3 -DGIT="${3-$GIT}" -P "$SCRIPT" || fail "script failed on $1"
  sed -n 's/^const char kGitCommit\[\] = "\(.*\)";$/\1/p' "$2"
}
commit() { "$GIT" -C "$work/repo" -c user.name=test -c user.email=test@example.invalid commit -q --allow-empty -m "$1"; }

mkdir -p "$work/plain" "$work/repo/sub"
[ "$(gen "$work/plain" "$work/plain.cpp")" = unknown ] || fail "a directory that is no checkout: $(cat "$work/plain.cpp")"
grep -q '^const char kVersion\[\] = "1.2.3";$' "$work/plain.cpp" || fail "no version line: $(cat "$work/plain.cpp")"

"$GIT" init -q "$work/repo"
commit first
head=$("$GIT" -C "$work/repo" rev-parse --short=12 HEAD)
[ "$(gen "$work/repo" "$work/repo.cpp")" = "$head" ] || fail "checkout: expected $head: $(cat "$work/repo.cpp")"
[ "$(gen "$work/repo" "$work/nogit.cpp" "")" = unknown ] || fail "without git: $(cat "$work/nogit.cpp")"
[ "$(gen "$work/repo/sub" "$work/sub.cpp")" = unknown ] || fail "inside another checkout: $(cat "$work/sub.cpp")"

# The same commit again: the file keeps its old time stamp.
touch -d '2001-02-03 04:05:06' "$work/repo.cpp"
gen "$work/repo" "$work/repo.cpp" >/dev/null
[ "$(date -r "$work/repo.cpp" +%Y)" = 2001 ] || fail "an unchanged commit rewrote the file"

commit second
head2=$("$GIT" -C "$work/repo" rev-parse --short=12 HEAD)
[ "$head2" != "$head" ] || fail "the scratch repository did not move"
[ "$(gen "$work/repo" "$work/repo.cpp")" = "$head2" ] || fail "new commit: expected $head2: $(cat "$work/repo.cpp")"

if [ "$failures" -eq 0 ]; then
  echo "git_commit_script: PASS"
  exit 0
fi
exit 1
