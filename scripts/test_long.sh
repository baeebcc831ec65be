#!/usr/bin/env bash
# The second test command (CI runs it after scripts/test.sh: .ci/run): what the README's test
# command leaves out. Run it after scripts/test.sh, whose build ($DRAPE_BUILD_DIR, default
# build/) and .venv it uses.
#   scripts/test_long.sh [long] [cuda] [asan] [fuzz] [tsan]    (default: all, in that order)
#   long  what the first command leaves out of that build's suite: the labels `long` (soaks of
#         hundreds of frames: the viewer in every mode on both CPU backends, the default scene on
#         the sphere, the Ray sweep, with Ray put into .venv first: scripts/setup.sh --ray) and
#         `stability` (every mode on the hostile meshes), and tests/long_tests.txt (repeats over
#         more meshes or for longer)
#   cuda  where that build has no CUDA code and nvcc is found (test.sh compiles it only where a
#         GPU is usable, or where DRAPE_CMAKE_ARGS asks, as .ci/run does): build-cuda compiles every CUDA source (backend, CUDA-GL interop, the
#         CUDA tests and benchmark) and runs what a CUDA build does differently: the CUDA tests
#         (they skip without a GPU), the factory's refusals (Solver.*) and the CLI's messages
#   asan, fuzz, tsan  scripts/sanitize.sh's stages (ASan + UBSan suite, fuzz targets, TSan)
# Each stage prints its seconds.
set -euo pipefail
cd "$(dirname "$0")/.."
stages=("$@")
[ ${#stages[@]} -gt 0 ] || stages=(long cuda asan fuzz tsan)
for stage in "${stages[@]}"; do
  case $stage in
    long | cuda | asan | fuzz | tsan) ;;
    *) echo "test_long: unknown stage '$stage' (long, cuda, asan, fuzz, tsan)" >&2; exit 2 ;;
  esac
done
build=${DRAPE_BUILD_DIR:-build}
jobs=$(nproc)
export MESA_SHADER_CACHE_DISABLE=true OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive}
[ -f "$build/CTestTestfile.cmake" ] || { echo "test_long: no build in $build; run scripts/test.sh first" >&2; exit 2; }

for stage in "${stages[@]}"; do
  start=$SECONDS
  case $stage in
    long)
      echo "test_long: the long tests"
      scripts/setup.sh --ray
      cmake --build "$build" -j"$jobs"
      # A label or a list entry that matches nothing would pass silently: each must name a test.
      for label in long stability; do
        n=$(ctest --test-dir "$build" -N -L "^$label\$" | sed -n 's/^Total Tests: //p')
        [ "${n:-0}" -gt 0 ] || { echo "test_long: no test labelled $label in $build" >&2; exit 1; }
      done
      listed=$(scripts/long_tests.sh --check "$build")
      ctest --test-dir "$build" --output-on-failure -j"$jobs" --timeout 900 -L '^(long|stability)$'
      ctest --test-dir "$build" --output-on-failure -j"$jobs" --timeout 900 -R "$listed"
      ;;
    cuda)
      if grep -q '^DRAPE_CUDA:BOOL=ON' "$build/CMakeCache.txt"; then
        echo "test_long: $build has the CUDA code (scripts/test.sh ran its tests)"
      elif ! command -v nvcc >/dev/null; then
        echo "test_long: no nvcc; the CUDA code is not compiled"
      else
        echo "test_long: the CUDA code, compiled in build-cuda"
        cmake -S . -B build-cuda -G Ninja -DCMAKE_BUILD_TYPE=Release -DDRAPE_TESTS=ON -DDRAPE_CUDA=ON \
              -DDRAPE_PYTHON=OFF -DPython3_EXECUTABLE="$PWD/.venv/bin/python" ${DRAPE_CMAKE_ARGS:-} >/dev/null
        cmake --build build-cuda -j"$jobs" --target drape drape_list_modes drape_tests drape_cuda_tests drape_cuda_bench
        build-cuda/tests/drape_cuda_tests
        build-cuda/tests/drape_tests --gtest_filter='Solver.*'
        ctest --test-dir build-cuda --output-on-failure --timeout 900 -R '^cli_tests$'
      fi
      ;;
    asan | fuzz | tsan) scripts/sanitize.sh "$stage" ;;
  esac
  echo "test_long: $stage took $((SECONDS - start)) s"
done
echo "test_long: ok"
