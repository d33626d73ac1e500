#!/usr/bin/env bash
# All set-up on a fresh Debian 12 machine, idempotent: Debian packages (when missing),
# the virtual environment, and the build of hapf into it.
set -euo pipefail
cd "$(dirname "$0")/.."

VENV=${VENV:-.venv}
PYTHON=${PYTHON:-python3}

need=()
# clang and its runtime are for the libFuzzer targets; gcc's ASan/UBSan come with g++.
# chromium and its driver are for the playground's real-browser test (selenium).
for pkg in g++ make libeigen3-dev libgtest-dev libbenchmark-dev clang libclang-rt-14-dev \
           chromium chromium-driver; do
  dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" || need+=("$pkg")
done
# Debian ships venv/ensurepip and the C headers apart from the interpreter.
"$PYTHON" -c 'import ensurepip, venv' 2>/dev/null || need+=(python3-venv)
"$PYTHON" -c 'import os, sysconfig, sys; sys.exit(not os.path.exists(os.path.join(sysconfig.get_paths()["include"], "Python.h")))' \
  || need+=(python3-dev)
if ((${#need[@]})); then
  echo "bootstrap: installing Debian packages: ${need[*]}"
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo=sudo
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${need[@]}"
fi

if [ ! -x "$VENV/bin/python" ]; then
  echo "bootstrap: creating $VENV"
  "$PYTHON" -m venv "$VENV"
fi
# Build tools in the venv (CMake and Ninja from PyPI: Debian 12 may have neither), then
# hapf itself without build isolation so that rebuilds reuse build/ and need no download.
"$VENV/bin/python" -m pip install -q "scikit-build-core>=0.10" "pybind11>=2.12" "cmake>=3.25" ninja
"$VENV/bin/python" -m pip install -q --no-build-isolation ".[test,gym,crowds,docs]"
