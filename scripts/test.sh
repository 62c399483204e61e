#!/usr/bin/env bash
# Builds coopdyn with -Wall -Wextra -Wpedantic -Werror and runs the whole test
# suite, builds the API reference (Doxygen, warnings as errors), installs the
# Python package from that same build into build/pyvenv-python and runs its
# tests (tests/python), and builds and runs the C++ suite again under
# AddressSanitizer and UndefinedBehaviorSanitizer. `.ci/run` calls this script.
#
# Two compilers: the Release build with Clang, the sanitizer build with GCC
# (Debian's default, which the main job and bench/run.sh use), so that both
# compile the project warning-free. Clang compiles the Release build's sources
# in 0.9 of GCC's time (Eigen's and Pinocchio's templates in 0.6 to 0.7:
# bench/pinocchio/pinocchio_peer.cpp 122 s against 193 s); with the
# sanitizers the two take the same time.
set -euo pipefail
cd "$(dirname "$0")/.."
# The Python venv comes first: the Release build compiles the Python extension
# beside the C++ suite, with that venv's nanobind and casadi (so install-deps.sh
# need not install a second casadi). It sees Debian's numpy and matplotlib; the
# build tools are pinned to the versions the package is tested with, toppra to
# the one the planner is checked against (tests/python/test_plan_toppra.py).
pyvenv=build/pyvenv-python
COOPDYN_WITH_DOCS=1 COOPDYN_WITH_CLANG=1 COOPDYN_SKIP_CASADI=1 bash scripts/install-deps.sh
[ -x "$pyvenv/bin/python" ] || /usr/bin/python3 -m venv --system-site-packages "$pyvenv"
"$pyvenv/bin/python" -m pip install --quiet --disable-pip-version-check nanobind==3.1.0 scikit-build-core==1.2.0 \
  pytest==9.2.0 mypy==2.4.1 mujoco==4.1.0 toppra==0.6.10 casadi==3.8.2
jobs=$(nproc)
# ccache, where installed, makes a rebuild of unchanged sources a cache hit.
compiler_launcher=()
command -v ccache >/dev/null && compiler_launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)

echo "== build (Release, warnings as errors)"
# The same options as pyproject.toml's, but with the tests, the benchmarks and
# the command line (the pip step below reuses this build, and compiles nothing).
# The compilers by their full paths: the pip step passes the same values, and
# CMake would start the build afresh if they read differently.
release_options=(-DCMAKE_BUILD_TYPE=Release -DCOOPDYN_WERROR=ON -DCOOPDYN_BUILD_PYTHON=ON
                 -DCOOPDYN_BUILD_TESTS=ON -DCOOPDYN_BUILD_BENCHMARKS=ON -DCOOPDYN_BUILD_APPS=ON
                 -DCMAKE_CXX_COMPILER="$(command -v clang++)" -DCMAKE_C_COMPILER="$(command -v clang)")
cmake -S . -B build/ci -G Ninja "${release_options[@]}" -DPython_EXECUTABLE="$PWD/$pyvenv/bin/python" \
      "${compiler_launcher[@]}"
cmake --build build/ci -j "$jobs"

echo "== build (AddressSanitizer + UndefinedBehaviorSanitizer), in the background"
# Without CasADi: libcasadi is not instrumented, and its process-lifetime
# allocations would read as leaks; the Release build runs its tests.
# It compiles at the lowest priority beside the three steps that follow, which
# leave a core idle much of the time (Doxygen, pip and pytest run on one
# core): so the sanitizer build takes the idle core, and the steps in front
# keep theirs. In its own process group, so that a failure in front stops it.
cmake -S . -B build/sanitize -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCOOPDYN_WERROR=ON "${compiler_launcher[@]}" \
      -DCMAKE_CXX_COMPILER="$(command -v g++)" -DCMAKE_C_COMPILER="$(command -v gcc)" \
      -DCOOPDYN_SANITIZE=ON -DCOOPDYN_BUILD_BENCHMARKS=OFF -DCOOPDYN_WITH_CASADI=OFF
sanitize_log=build/sanitize/build.log
setsid nice -n 19 cmake --build build/sanitize -j "$jobs" >"$sanitize_log" 2>&1 &
sanitize_build=$!
trap 'kill -TERM -- "-$sanitize_build" 2>/dev/null || true' EXIT

echo "== Release tests"
ctest --test-dir build/ci --output-on-failure -j "$jobs"

echo "== API reference (Doxygen; any warning fails)"
cmake --build build/ci --target docs

echo "== Python package (pip install . from build/ci, pytest tests/python)"
# pip builds the wheel in build/ci, where the extension is already built: its
# CMake options are those of build/ci, so nothing is reconfigured away or
# compiled again. pytest's exit 5 ("no tests collected") is not a failure.
pip_settings=()
for option in "${release_options[@]:1}"; do pip_settings+=(--config-settings=cmake.define."${option#-D}"); done
"$pyvenv/bin/python" -m pip install --quiet --disable-pip-version-check --no-build-isolation \
  --config-settings=build-dir=build/ci "${pip_settings[@]}" .
status=0
"$pyvenv/bin/python" -m pytest -q tests/python || status=$?
if [ "$status" -ne 0 ] && [ "$status" -ne 5 ]; then exit "$status"; fi

echo "== sanitizer build: its output ($sanitize_log)"
status=0
wait "$sanitize_build" || status=$?
trap - EXIT
cat "$sanitize_log"
if [ "$status" -ne 0 ]; then exit "$status"; fi
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build/sanitize --output-on-failure -j "$jobs" -LE no_sanitize
