#!/usr/bin/env bash
# Installs the Debian 12 packages coopdyn needs, and only those that are missing.
set -euo pipefail
packages=(build-essential cmake ninja-build git libeigen3-dev libsundials-dev catch2 libbenchmark-dev
          libcli11-dev python3-matplotlib python3-venv python3-dev)
# Doxygen only for CI's API reference (the `docs` target): it pulls in LLVM.
[ "${COOPDYN_WITH_DOCS:-0}" != 1 ] || packages+=(doxygen)
# Clang only for CI's Release build (scripts/test.sh), with its OpenMP, which
# SUNDIALS' CMake configuration asks for.
[ "${COOPDYN_WITH_CLANG:-0}" != 1 ] || packages+=(clang libomp-dev)
missing=()
for pkg in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" || missing+=("$pkg")
done
if ((${#missing[@]})); then
  echo "installing: ${missing[*]}"
  SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO=sudo
  $SUDO apt-get update
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y "${missing[@]}"
fi

# Pinocchio, the peer of bench/ and tests/pinocchio/: pip's `pin` ships its C++
# headers and CMake configs (with its Boost, coal, urdfdom) under
# site-packages/cmeel.prefix. Debian 12's python is externally managed, so it
# goes into a venv, build/pyvenv, where CMake's COOPDYN_PINOCCHIO_PREFIX
# looks by default (pass -DCOOPDYN_PINOCCHIO_PREFIX=... for another place).
# pin's CMake config requires urdfdom_headers, which its wheel does not pull
# in. COOPDYN_SKIP_PINOCCHIO=1 skips this; CMake then skips what needs it.
if [ "${COOPDYN_SKIP_PINOCCHIO:-0}" != 1 ]; then
  venv="${COOPDYN_PINOCCHIO_PREFIX:-$(cd "$(dirname "$0")/.." && pwd)/build/pyvenv}"
  pin_packages=(pin==4.1.0 cmeel-urdfdom-headers==3.0.0)
  if ! "$venv/bin/python" -c "import importlib.metadata as m; [m.version(p) for p in ('pin', 'cmeel-urdfdom-headers')]" \
       >/dev/null 2>&1; then
    echo "installing Pinocchio into $venv"
    python=/usr/bin/python3; [ -x "$python" ] || python=python3
    "$python" -m venv "$venv"
    "$venv/bin/python" -m pip install --quiet --disable-pip-version-check "${pin_packages[@]}"
  fi
fi

# CasADi, for the symbolic models and `coopdyn export` (coopdyn/casadi.hpp,
# docs/casadi.md): pip's `casadi` wheel ships CasADi's C++ headers, libcasadi
# and casadi-config.cmake under site-packages/casadi. It goes into the same
# venv, build/pyvenv, where CMake's COOPDYN_CASADI_PREFIX looks by default.
# COOPDYN_SKIP_CASADI=1 skips this; CMake then skips what needs it.
if [ "${COOPDYN_SKIP_CASADI:-0}" != 1 ]; then
  venv="${COOPDYN_CASADI_PREFIX:-$(cd "$(dirname "$0")/.." && pwd)/build/pyvenv}"
  if ! "$venv/bin/python" -c "import importlib.metadata as m; assert m.version('casadi') == '3.8.2'" >/dev/null 2>&1; then
    echo "installing CasADi into $venv"
    python=/usr/bin/python3; [ -x "$python" ] || python=python3
    [ -x "$venv/bin/python" ] || "$python" -m venv "$venv"
    "$venv/bin/python" -m pip install --quiet --disable-pip-version-check casadi==3.8.2
  fi
fi
