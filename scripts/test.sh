#!/usr/bin/env bash
# Sets up a fresh Debian 12 machine (packages, .venv with glad2), builds drape with its tests
# and runs the suite. Safe to run again. CUDA code is compiled where nvcc exists; its tests
# skip with a message when no GPU is present. The sanitizer and fuzz stages are a second
# command, scripts/sanitize.sh (CI runs both: .ci/run).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
build=${DRAPE_BUILD_DIR:-build}
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DDRAPE_TESTS=ON \
      -DPython3_EXECUTABLE="$PWD/.venv/bin/python" ${DRAPE_CMAKE_ARGS:-}
cmake --build "$build" -j"$(nproc)"
export MESA_SHADER_CACHE_DISABLE=true
# ctest runs tests side by side on few cores: spinning OpenMP barriers then starve each other
# (docs/BENCHMARKS.md, Screenshots: 43 s vs 0.9 s for one shot). Sleep-waiting costs nothing here.
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive}
rc=0
ctest --test-dir "$build" --output-on-failure -j"$(nproc)" --timeout 900 --output-junit Testing/junit.xml || rc=$?
# How many tests skipped and why (the CUDA ones without a GPU, say), failed or not.
python3 scripts/skipped_tests.py "$build/Testing/junit.xml" | sed 's/^/test: /'
[ "$rc" -eq 0 ] || { echo "test: suite FAILED (ctest exit $rc)"; exit "$rc"; }
echo "test: suite passed"
