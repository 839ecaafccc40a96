#!/bin/sh
# Installs the Debian 12 packages mmsim needs, skipping those already there.
# Usage: scripts/install-deps.sh [build|test]   (test adds what the suite needs)
set -eu
need="make cmake g++ pkg-config libeigen3-dev libtomlplusplus-dev libgtest-dev libbenchmark-dev libbox2d-dev libosmesa6-dev libpng-dev libimgui-dev libsdl2-dev fonts-dejavu-core"
if [ "${1:-build}" = test ]; then
  # slurmctld, slurmd and slurm-client are what slurm-wlm pulls in; munge and
  # parallel for the cluster tests (tests/cluster/); clang-format for CI's
  # make format-check. python3-*, pybind11-dev:
  # the Python module and its tests (docs/python.md); python3-venv,
  # -setuptools, -wheel and -build: pip install and python3 -m build.
  need="$need git clang-format python3 xvfb xdotool imagemagick ffmpeg clang libclang-rt-14-dev slurmctld slurmd slurm-client munge parallel python3-dev pybind11-dev python3-numpy python3-pytest python3-matplotlib python3-pandas python3-pil python3-venv python3-setuptools python3-wheel python3-build"
fi
missing=""
for p in $need; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
if [ -n "$missing" ]; then
  if [ "$(id -u)" -ne 0 ]; then
    echo "mmsim: missing Debian packages:$missing (run as root, or: sudo apt-get install$missing)" >&2
    exit 1
  fi
  echo "mmsim: installing$missing"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends $missing
fi
