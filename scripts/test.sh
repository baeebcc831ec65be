#!/usr/bin/env bash
# The README's test command: sets up a fresh Debian 12 machine (packages, .venv with glad2),
# builds drape with its tests and runs the suite less its long tests (ctest label `long`: soaks
# of hundreds of frames). Safe to run again. The CUDA code is compiled here where a GPU is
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
ctest --test-dir "$build" --output-on-failure -j"$(nproc)" --timeout 900 -LE '^long$'
suite_s=$((SECONDS - start))
# Which tests skipped and why (CUDA ones without a GPU, say): gtest prints the reason.
skipped=$(grep -h -A1 -E '^\[ +SKIPPED +\]' "$build"/Testing/Temporary/LastTest.log 2>/dev/null |
          grep -cE '^\[ +SKIPPED +\] [A-Za-z]' || true)
echo "test: suite passed ($skipped gtest cases skipped; see $build/Testing/Temporary/LastTest.log)"
echo "test: set-up ${setup_s} s, configure ${configure_s} s, build ${build_s} s, suite ${suite_s} s" \
     "(the long tests: scripts/test_long.sh)"
