#!/usr/bin/env bash
# Packs what a bare GPU host lacks, so that a GPU call spends no time building: drape and the
# CUDA test and bench programs built here for sm_90 (configure with
# -DCMAKE_CUDA_ARCHITECTURES=90), Xvfb + xkbcomp + the xkb data and Mesa's swrast DRI driver
# for a real window (Xvfb's own GLX; the client side of GLX runs on the NVIDIA driver there,
# __GLX_VENDOR_LIBRARY_NAME=nvidia), and every shared library these need beyond glibc.
# gpu_check.sh uses the bundle when its `build` stage is not asked for.
#
#   scripts/gpu_bundle.sh [build-dir]             -> .gpuapp/bundle.tar.xz + programs.tar.gz
#   scripts/gpu_bundle.sh --programs [build-dir]  -> only .gpuapp/programs.tar.gz (the programs)
# (.gpuapp/ is ignored by git)
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
ONLY_PROGRAMS=0
if [ "${1:-}" = "--programs" ]; then ONLY_PROGRAMS=1; shift; fi
BUILD="${1:-$ROOT/build-gpuapp}"
DRAPE="$BUILD/app/drape"
[ -x "$DRAPE" ] || { echo "gpu_bundle: $DRAPE missing (build it with -DCMAKE_CUDA_ARCHITECTURES=90)"; exit 2; }
STAGE="$(mktemp -d)"
trap 'rm -rf "$STAGE"' EXIT
for t in tests/drape_cuda_tests bench/drape_cuda_bench; do
    [ -x "$BUILD/$t" ] || { echo "gpu_bundle: $BUILD/$t missing (configure with -DDRAPE_TESTS=ON)"; exit 2; }
done
mkdir -p "$STAGE/bin" "$STAGE/lib" "$STAGE/dri" "$STAGE/share" "$STAGE/build/app" "$STAGE/build/tests" \
    "$STAGE/build/bench"
cp "$DRAPE" "$STAGE/build/app/"
cp "$BUILD/tests/drape_cuda_tests" "$STAGE/build/tests/"
cp "$BUILD/bench/drape_cuda_bench" "$STAGE/build/bench/"
git -C "$ROOT" rev-parse HEAD >"$STAGE/build/REVISION"
git -C "$ROOT" status --short >>"$STAGE/build/REVISION"
# The tearing study (its cuda backend), where it was built.
[ -x "$BUILD/bench/drape_tearing_study" ] && cp "$BUILD/bench/drape_tearing_study" "$STAGE/build/bench/"
# Libraries beyond glibc and the C++ runtime (the host has newer ones of those).
skip='^(linux-vdso|ld-linux|libc\.|libm\.|libdl\.|libpthread\.|librt\.|libstdc\+\+|libgcc_s)'
copy_libs() {  # files... -> their libraries into $STAGE/lib
    for f in "$@"; do ldd "$f" | awk '$3 ~ /^\// {print $1, $3}'; done | sort -u | while read -r name path; do
        [[ "$name" =~ $skip ]] || cp -L "$path" "$STAGE/lib/$name"
    done
}
# The test and bench programs' own libraries (Highway, tinyobjloader, libgomp) go with them,
# so that `tests` and `bench` run without the bundle (drape itself needs the bundle's GL).
copy_libs "$STAGE"/build/tests/* "$STAGE"/build/bench/*
mkdir -p "$ROOT/.gpuapp"
tar -C "$STAGE" -czf "$ROOT/.gpuapp/programs.tar.gz" build lib
if [ "$ONLY_PROGRAMS" = 1 ]; then ls -la "$ROOT"/.gpuapp/; exit 0; fi
cp /usr/bin/Xvfb /usr/bin/xkbcomp "$STAGE/bin/"
cp /usr/lib/x86_64-linux-gnu/dri/swrast_dri.so "$STAGE/dri/"
cp -r /usr/share/X11/xkb "$STAGE/share/"
copy_libs "$STAGE"/bin/* "$STAGE"/dri/* "$STAGE"/build/app/*
# GLVND's Mesa vendor library for Xvfb's own GL, and its EGL/GLX dispatch.
for l in libGLX_mesa.so.0 libglapi.so.0; do
    [ -e "/usr/lib/x86_64-linux-gnu/$l" ] && cp -L "/usr/lib/x86_64-linux-gnu/$l" "$STAGE/lib/"
done
XZ_OPT="-9e -T2" tar -C "$STAGE" -cJf "$ROOT/.gpuapp/bundle.tar.xz" bin lib dri share
ls -la "$ROOT"/.gpuapp/
