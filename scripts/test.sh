#!/usr/bin/env bash
# The README's test command: sets up a fresh Debian 12 machine (packages, .venv with glad2),
# builds drape with its tests and runs the suite less its long tests (ctest labels `long` and
# `stability`, and the tests in tests/long_tests.txt: soaks and repeats of hundreds of frames or
# over more meshes). Safe to run again. The CUDA code is compiled here where a GPU is
# usable (its tests then run); without one its tests would only skip, so its compile is left to
# the second command, scripts/test_long.sh, with the long tests and the sanitizer and fuzz
# stages (CI runs both: .ci/run). Prints the seconds of each phase at the end.
set -euo pipefail
cd "$(dirname "$0")/.."
start=$SECONDS
scripts/setup.sh
setup_s=$((SECONDS - start))
build=${DRAPE_BUILD_DIR:-build}
cuda=()
nvidia-smi -L 2>/dev/null | grep -q '^GPU' || cuda=(-DDRAPE_CUDA=OFF)
start=$SECONDS
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DDRAPE_TESTS=ON \
      -DPython3_EXECUTABLE="$PWD/.venv/bin/python" "${cuda[@]}" ${DRAPE_CMAKE_ARGS:-}
configure_s=$((SECONDS - start))
start=$SECONDS
cmake --build "$build" -j"$(nproc)"
build_s=$((SECONDS - start))
export MESA_SHADER_CACHE_DISABLE=true
# ctest runs tests side by side on few cores: spinning OpenMP barriers then starve each other
# (docs/BENCHMARKS.md, Screenshots: 43 s vs 0.9 s for one shot). Sleep-waiting costs nothing here.
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive}
start=$SECONDS
rc=0
ctest --test-dir "$build" --output-on-failure -j"$(nproc)" --timeout 900 -LE '^(long|stability)$' \
      -E "$(scripts/long_tests.sh)" --output-junit Testing/junit.xml || rc=$?
suite_s=$((SECONDS - start))
# How many tests skipped and why (the CUDA ones without a GPU, say), failed or not.
python3 scripts/skipped_tests.py "$build/Testing/junit.xml" | sed 's/^/test: /'
echo "test: set-up ${setup_s} s, configure ${configure_s} s, build ${build_s} s, suite ${suite_s} s" \
     "(the long tests: scripts/test_long.sh)"
[ "$rc" -eq 0 ] || { echo "test: suite FAILED (ctest exit $rc)"; exit "$rc"; }
echo "test: suite passed"
