#!/usr/bin/env bash
# Sanitizer and fuzzing stages of CI (scripts/test_long.sh runs them after the long tests, and
# .ci/run that after scripts/test.sh; see docs/SANITIZERS.md). Builds with Debian's clang; any
# sanitizer report fails the stage.
#   scripts/sanitize.sh [asan] [fuzz] [tsan]    (default: all three, in that order)
#   asan  build-asan: AddressSanitizer + UndefinedBehaviorSanitizer, the suite minus the
#         labels and tests listed below (ASAN_ALL=1: the whole suite)
#   fuzz  build-fuzz: the same with libFuzzer coverage (solver, io and the fuzz targets
#         only), each target for FUZZ_RUNS inputs from its seed corpus
#   tsan  build-tsan: ThreadSanitizer with Archer over the OpenMP tests (TSAN_TESTS)
# DRAPE_SAN_CMAKE_ARGS adds cmake arguments (e.g. a compiler launcher).
set -euo pipefail
cd "$(dirname "$0")/.."
stages=("$@")
[ ${#stages[@]} -gt 0 ] || stages=(asan fuzz tsan)

# The ASan suite runs every module's tests at the smallest scale the suite has (the solver runs
# ~5x slower under ASan + UBSan; docs/SANITIZERS.md): what the README's test command runs.
# Out, as there: the labels `long` (soaks) and `stability` (every mode
# on the hostile meshes, for hundreds of frames: fuzz_obj and the mesh tests run the same loader
# and plans on the same kinds of mesh), and tests/long_tests.txt (each entry says what kept test
# runs its code). cli_memory_limit, one of them, runs under `ulimit -v`, which ASan's terabytes of
# shadow memory cannot start in.
ASAN_SKIP=$(scripts/long_tests.sh)
ASAN_LABELS=(-LE '^(long|stability)$')
# ASAN_ALL=1: every test but cli_memory_limit (about 45 minutes on 2 cores).
if [ "${ASAN_ALL:-0}" = 1 ]; then ASAN_SKIP='^cli_memory_limit$'; ASAN_LABELS=(); fi
# TSan: the core tests that step the omp backend and its contact stage (with 2+ threads; under TSan a step is ~20x
# slower, so the larger determinism and convergence runs are left to the plain suite).
TSAN_TESTS='^(Interaction\..*|DragBadInput\..*|Determinism\.(NormalsAgreeBitwiseAcrossBackends|HashChangesWhenTheStateDoes)|SelfCollision\.(SameBitsForAnyThreadCountAndRun|CrowdedListsOverflowTheSameWayOnEveryThreadCount)|Colliders\.NoParticle.*|sanitizer\..*)$'
# Inputs per fuzz target in CI (fuzz_obj, the slowest, ~5 ms an input under ASan + UBSan +
# coverage: ~100 s); longer runs by hand: docs/SANITIZERS.md.
FUZZ_RUNS=${FUZZ_RUNS:-20000}

jobs=$(nproc)
sup=$PWD/tests/sanitizers
export MESA_SHADER_CACHE_DISABLE=true OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive}
export ASAN_OPTIONS=detect_leaks=1:strict_string_checks=1
export LSAN_OPTIONS=suppressions=$sup/lsan.supp:print_suppressions=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export TSAN_OPTIONS="suppressions=$sup/tsan.supp halt_on_error=1 second_deadlock_stack=1"
symbolizer=$(command -v llvm-symbolizer || command -v llvm-symbolizer-14 || echo /usr/lib/llvm-14/bin/llvm-symbolizer)
[ -x "$symbolizer" ] && export ASAN_SYMBOLIZER_PATH=$symbolizer TSAN_SYMBOLIZER_PATH=$symbolizer

configure() {  # configure DIR ARGS...
  local dir=$1; shift
  # -O2 without -g: CMake adds line tables only (-gline-tables-only), enough for every report's
  # file and line. No bench/: nothing here runs it.
  CC=clang CXX=clang++ cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DDRAPE_TESTS=ON \
    -DCMAKE_C_FLAGS_RELWITHDEBINFO='-O2 -DNDEBUG' -DCMAKE_CXX_FLAGS_RELWITHDEBINFO='-O2 -DNDEBUG' -DDRAPE_BENCH=OFF \
    -DDRAPE_CUDA=OFF -DPython3_EXECUTABLE="$PWD/.venv/bin/python" "$@" ${DRAPE_SAN_CMAKE_ARGS:-} >/dev/null
}

for stage in "${stages[@]}"; do
  case $stage in
    asan)
      echo "sanitize: ASan + UBSan suite"
      configure build-asan -DDRAPE_SANITIZE=address,undefined
      cmake --build build-asan -j"$jobs"
      ctest --test-dir build-asan --output-on-failure -j"$jobs" --timeout 900 "${ASAN_LABELS[@]}" -E "$ASAN_SKIP" \
        --output-junit Testing/junit.xml || { python3 scripts/skipped_tests.py build-asan/Testing/junit.xml; exit 1; }
      python3 scripts/skipped_tests.py build-asan/Testing/junit.xml | sed 's/^/sanitize: /'
      ;;
    fuzz)
      echo "sanitize: fuzz targets, $FUZZ_RUNS inputs each"
      # Coverage instrumentation slows code by half again: kept out of the suite's build.
      configure build-fuzz -DDRAPE_SANITIZE=address,undefined -DDRAPE_FUZZ=ON -DDRAPE_VIEWER=OFF
      targets=()
      for corpus in tests/fuzz/corpus/*/; do targets+=("$(basename "$corpus")"); done
      cmake --build build-fuzz -j"$jobs" --target "${targets[@]}"
      for name in "${targets[@]}"; do
        corpus=tests/fuzz/corpus/$name
        work=$(mktemp -d)
        dict=(); [ -f tests/fuzz/"$name".dict ] && dict=(-dict=tests/fuzz/"$name".dict)
        # A fixed seed: CI explores the same inputs on the same code (a failure reproduces).
        build-fuzz/tests/"$name" -runs="$FUZZ_RUNS" -seed=1 -max_len=4096 -rss_limit_mb=2048 \
          "${dict[@]}" -artifact_prefix="$work/" "$work" "$corpus" 2>"$work/log" ||
          { tail -n 60 "$work/log"; echo "sanitize: $name failed; the input is in $work"; exit 1; }
        grep -E '^Done [0-9]+ runs' "$work/log"
        rm -rf "$work"
      done
      ;;
    tsan)
      echo "sanitize: TSan over the OpenMP tests"
      configure build-tsan -DDRAPE_SANITIZE=thread -DDRAPE_VIEWER=OFF
      cmake --build build-tsan -j"$jobs" --target drape_tests drape_collision_tests sanitizer_canaries
      ctest --test-dir build-tsan --output-on-failure -j"$jobs" --timeout 900 -R "$TSAN_TESTS" \
        --output-junit Testing/junit.xml || { python3 scripts/skipped_tests.py build-tsan/Testing/junit.xml; exit 1; }
      python3 scripts/skipped_tests.py build-tsan/Testing/junit.xml | sed 's/^/sanitize: /'
      ;;
    *) echo "sanitize: unknown stage '$stage' (asan, tsan, fuzz)" >&2; exit 2 ;;
  esac
done
echo "sanitize: ok"
