#!/bin/sh
# The two Quick start commands of README.md, for a fresh Debian 12 machine:
#   ./quickstart.sh run    install what is missing, build, run the default scenario
#   ./quickstart.sh test   install what is missing, build, run the whole test suite
set -eu
cd "$(dirname "$0")"
case "${1:-}" in
  run)  scripts/install-deps.sh build && make run ;;
  test) scripts/install-deps.sh test && make test ;;
  *) echo "usage: ./quickstart.sh run|test" >&2; exit 2 ;;
esac
