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
#                                                    and viewer_programs.tar.gz (drape alone)
# A call of the viewer carries bundle.tar.xz and viewer_programs.tar.gz with
# PROGRAMS=viewer_programs.tar.gz (all of them together are over the 64 MiB a call carries).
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
# A drape built without the viewer (CLI_BUILD, e.g. build-gpucli configured with
# -DDRAPE_VIEWER=OFF) needs no GL library: the programs' `cli` and `features` stages then run
# without the bundle. Else the viewer's drape, which needs the bundle's libraries.
CLI_DRAPE="${CLI_BUILD:-$ROOT/build-gpucli}/app/drape"
if [ -x "$CLI_DRAPE" ]; then cp "$CLI_DRAPE" "$STAGE/build/app/"; else cp "$DRAPE" "$STAGE/build/app/"; fi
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
# so that `tests` and `bench` run without the bundle (and the headless drape: the viewer's
# needs the bundle's GL).
copy_libs "$STAGE"/build/tests/* "$STAGE"/build/bench/*
[ -x "$CLI_DRAPE" ] && copy_libs "$STAGE"/build/app/drape
mkdir -p "$ROOT/.gpuapp"
tar -C "$STAGE" -czf "$ROOT/.gpuapp/programs.tar.gz" build lib
# drape alone, stripped, for a call that carries the bundle too (the viewer: the bundle, the
# tree and all the programs together are over the device tool's 64 MiB).
mkdir -p "$STAGE/view/build/app" && cp "$STAGE/build/REVISION" "$STAGE/view/build/"
strip -o "$STAGE/view/build/app/drape" "$DRAPE"
tar -C "$STAGE/view" -czf "$ROOT/.gpuapp/viewer_programs.tar.gz" build
if [ "$ONLY_PROGRAMS" = 1 ]; then ls -la "$ROOT"/.gpuapp/; exit 0; fi
cp /usr/bin/Xvfb /usr/bin/xkbcomp "$STAGE/bin/"
# strace: where a window cannot open, the client's library opens that failed (gpu_check viewer).
[ -x /usr/bin/strace ] && cp /usr/bin/strace "$STAGE/bin/"
cp /usr/lib/x86_64-linux-gnu/dri/swrast_dri.so "$STAGE/dri/"
cp -r /usr/share/X11/xkb "$STAGE/share/"
copy_libs "$STAGE"/bin/* "$STAGE"/dri/* "$DRAPE"
# GLVND's Mesa vendor library for Xvfb's own GL, and its EGL/GLX dispatch.
for l in libGLX_mesa.so.0 libglapi.so.0; do
    [ -e "/usr/lib/x86_64-linux-gnu/$l" ] && cp -L "/usr/lib/x86_64-linux-gnu/$l" "$STAGE/lib/"
done
# and what they load (libxcb-glx and the other xcb/X11 pieces: without them the client's GLX
# finds no vendor and GLFW reports no GLXFBConfig; seen on an H100 host, 2026-12-21).
copy_libs "$STAGE"/lib/libGLX_mesa.so.0 "$STAGE"/lib/libglapi.so.0
XZ_OPT="-9e -T2" tar -C "$STAGE" -cJf "$ROOT/.gpuapp/bundle.tar.xz" bin lib dri share
ls -la "$ROOT"/.gpuapp/
