#!/usr/bin/env bash
# Sets up a fresh Debian 12 machine, builds drape and starts it. With no arguments this opens
# the viewer on the default scene (the seed's 500x500 cloth with CUDA, a CPU-sized grid
# otherwise); any arguments are passed to drape (e.g. `scripts/run.sh run --grid 100 --json`).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
build=${DRAPE_BUILD_DIR:-build}
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DPython3_EXECUTABLE="$PWD/.venv/bin/python" \
      ${DRAPE_CMAKE_ARGS:-} >/dev/null
cmake --build "$build" -j"$(nproc)" --target drape
exec "$build/app/drape" "$@"
