#!/usr/bin/env bash
# One run on a GPU host: build the CUDA backend, run its tests, compute-sanitizer (memcheck,
# racecheck, synccheck) on them, then the benchmarks. Logs go to $OUT (default /tmp/drape-gpu).
#
#   scripts/gpu_check.sh [stage...]     stages: build tests bench ncu cli features omp viewer sanitize fmad tiled pair
#                                       (default: all but features, viewer, fmad, tiled and pair)
#
# `tiled` is the tiled mode's own run (`scripts/gpu_check.sh build tiled` fits one call): its
# CUDA tests, the tile-size sweep (TILED_SIZES, default 8,12,16,24,32, at 100x100, 500x500 and
# 2000x2000), the frame-time benches tiled vs hybrid (100, 500, 2000; graph and graph-pdl; the
# device median of >= 100 frames; 100 and 500 compared with omp bit for bit), and ncu of the tiled kernels,
# into $OUT/tiled*.
#
# `viewer` runs the viewer in a real window under Xvfb with GLX on the NVIDIA driver, once with
# CUDA-GL interop and once with the host upload; it needs .gpuapp/bundle.tar.xz
# (scripts/gpu_bundle.sh) and the GLVND packages in .gl/ unpacked into / first.
#
# The host needs nvcc, CMake and ninja. Debian packages it lacks (gtest, CLI11, nlohmann-json,
# tinyobjloader) are unpacked from .debs/ when present (fetch them with
# `cd .debs && apt-get download libgtest-dev libgmock-dev googletest libcli11-dev
#  nlohmann-json3-dev libtinyobjloader-dev libtinyobjloader2rc10`).
set -uo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
OUT="${OUT:-/tmp/drape-gpu}"
BUILD="${BUILD:-/tmp/drape-build-gpu}"
ARCH="${CUDA_ARCH:-90}"
JOBS="$(nproc)"
mkdir -p "$OUT"
export DRAPE_ASSETS_DIR="$ROOT/assets"  # the mesh tests of a build made elsewhere
STAGES="${*:-build tests bench ncu cli sanitize}"
DEADLINE="${DEADLINE:-570}"  # seconds: stages that would start later are skipped (one 600 s call)
has() {
    [[ " $STAGES " == *" $1 "* ]] || return 1
    if [ "$SECONDS" -ge "$DEADLINE" ]; then note "skipped $1: deadline"; return 1; fi
}
# Seconds a command may take: at most $1, at most what is left, at least 1 (timeout 0 would
# mean no limit at all).
left() { local l=$((DEADLINE - SECONDS)); [ "$l" -lt 1 ] && l=1; [ "$l" -lt "$1" ] && echo "$l" || echo "$1"; }
status=0
note() { echo "== $*" | tee -a "$OUT/summary.txt"; }

# Programs built elsewhere (scripts/gpu_bundle.sh): used when `build` is not asked for.
GPX=/tmp/drape-gpx
if [ -f "$ROOT/.gpuapp/bundle.tar.xz" ] && [ ! -d "$GPX/lib" ]; then
    mkdir -p "$GPX" && tar -C "$GPX" -xJf "$ROOT/.gpuapp/bundle.tar.xz"
fi
PROGRAMS="$ROOT/.gpuapp/${PROGRAMS:-programs.tar.gz}"  # viewer_programs.tar.gz: drape alone
if [ -f "$PROGRAMS" ]; then
    rm -rf "$GPX/build" && mkdir -p "$GPX" && tar -C "$GPX" -xzf "$PROGRAMS"
fi
[[ " $STAGES " == *" build "* ]] || { BUILD="$GPX/build"; export LD_LIBRARY_PATH="$GPX/lib:${LD_LIBRARY_PATH:-}"; }

PFX=/tmp/drape-pfx
if compgen -G "$ROOT/.debs/*.deb" >/dev/null; then
    mkdir -p "$PFX"
    for f in "$ROOT"/.debs/*.deb; do dpkg -x "$f" "$PFX"; done
    export LD_LIBRARY_PATH="$PFX/usr/lib/x86_64-linux-gnu:${LD_LIBRARY_PATH:-}"
    PREFIX_ARG="-DCMAKE_PREFIX_PATH=$PFX/usr"
else
    PREFIX_ARG=""
fi

{ date -u; nvidia-smi; nvcc --version; } >"$OUT/device.txt" 2>&1
note "device: $(nvidia-smi --query-gpu=name,driver_version,memory.total --format=csv,noheader 2>/dev/null | head -1), $(date -u +%F)"

configure_build() {  # dir, extra cmake args...
    local dir="$1"; shift
    cmake -S "$ROOT" -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Release -DDRAPE_CUDA=ON -DDRAPE_VIEWER=OFF \
        -DCMAKE_CUDA_ARCHITECTURES="$ARCH" $PREFIX_ARG "$@" >>"$OUT/build.log" 2>&1 &&
        ninja -C "$dir" -j "$JOBS" drape_cuda_tests drape_cuda_bench drape >>"$OUT/build.log" 2>&1
}

if [ -f "$BUILD/REVISION" ]; then note "prebuilt: $(head -1 "$BUILD/REVISION")"; fi
if has build; then
    start=$SECONDS
    if configure_build "$BUILD"; then
        note "build ok ($((SECONDS - start)) s)"
    else
        note "BUILD FAILED"; tail -40 "$OUT/build.log"; exit 1
    fi
fi
TESTS="$BUILD/tests/drape_cuda_tests"
# Resource report of the kernels (registers, spills) for the notes.
cuobjdump --dump-resource-usage "$TESTS" 2>/dev/null | grep -E "Function|REG" |
    sed 's/_ZN5drape4cuda[^ ]*k_/k_/' >"$OUT/resources.txt"
BENCH="$BUILD/bench/drape_cuda_bench"

if has tests; then
    start=$SECONDS
    timeout "$(left 300)" "$TESTS" >"$OUT/tests.log" 2>&1
    rc=$?
    note "tests rc=$rc ($((SECONDS - start)) s): $(grep -E '^\[ +(PASSED|FAILED|SKIPPED) +\] [0-9]+ test' "$OUT/tests.log" | tr '\n' ' ')"
    grep -E '^\[  FAILED' "$OUT/tests.log" | head -20
    grep -E '^\[cuda vs serial\]' "$OUT/tests.log" | sort -u | awk '$7 != "max|dx|=0"' | head -5
    [ $rc -eq 0 ] || status=1
fi

if has bench; then
    J="$OUT/bench.jsonl"
    timeout "$(left 120)" "$BENCH" --grids 100,500 --modes tiled,hybrid,coloring,jacobi,seed --variants launch,graph,graph-pdl \
        --frames 200 --warmup 20 --compare >>"$J" 2>>"$OUT/bench.err"
    # The tiled mode's tile side (tunables.h kDefaultTileSize), every size and both graphs.
    [ "${BENCH_QUICK:-0}" = 1 ] || timeout "$(left 90)" "$BENCH" --grids 100,500 --modes tiled --tile-sizes ${TILE_SIZES:-8,12,16,24,32} \
        --variants graph,graph-pdl --frames 200 --warmup 20 >>"$J" 2>>"$OUT/bench.err"
    # Where overlapped launches stop paying (auto's kAutoPdlMaxParticles); BENCH_QUICK=1 skips
    # this and the 2000x2000 cloth.
    [ "${BENCH_QUICK:-0}" = 1 ] || timeout "$(left 60)" "$BENCH" --grids 150,200,250,300,400 --modes hybrid --variants graph,graph-pdl \
        --frames 200 --warmup 20 >>"$J" 2>>"$OUT/bench.err"
    [ "${BENCH_QUICK:-0}" = 1 ] || timeout "$(left 90)" "$BENCH" --grids 2000 --modes tiled,hybrid,jacobi --variants graph,graph-pdl \
        --tile-sizes ${TILE_SIZES_2000:-16,32} --frames 100 --warmup 3 >>"$J" 2>>"$OUT/bench.err"
    # Self-collision (hash build, query and contacts in every substep), where the build has it.
    timeout "$(left 90)" "$BENCH" --grids 100,500 --modes hybrid,tiled --variants launch,graph,graph-pdl \
        --frames 100 --warmup 10 --self-collision --compare >>"$J" 2>>"$OUT/bench.err"
    note "bench: $(wc -l <"$J") lines"
    python3 - "$J" <<'EOF' | tee -a "$OUT/summary.txt"
import json, sys
for line in open(sys.argv[1]):
    r = json.loads(line)
    if "compare" in r:
        print(f"  cmp {r['grid']:>5} {r['mode']:<9} t={r.get('tile_size', 0):<2} dx10={r['max_abs_dx_10']:.3g} dx60={r['max_abs_dx_60']:.3g} equal={r['hash_equal_60']}")
    else:
        print(f"  {r['grid']:>5} {r['mode']:<9} t={r.get('tile_size', 0):<2} {r['variant']:<11} b={r.get('blocks_requested', '-'):<3} "
              f"{r['ms_per_frame']:.4f} ms/f (dev med {r.get('device_ms_median', 0):.4f}, step1 {r['ms_per_frame_step1']:.4f}) {r['gsolves_per_s']:.1f} G/s "
              f"sc={r.get('self_collision', False)} passes={r['passes']} stretch={r['stretch_mean']:.2e} {r['hash']}")
EOF
fi

if has tiled; then
    # The tiled mode: same bits as serial, the tile side by measurement, frame times against hybrid.
    timeout "$(left 150)" "$TESTS" --gtest_filter='*Tiled*:*tiled*' >"$OUT/tiled_tests.log" 2>&1
    note "tiled tests rc=$?: $(grep -E '^\[ +(PASSED|FAILED) +\] [0-9]+ test' "$OUT/tiled_tests.log" | tr '\n' ' ')"
    grep -E '^\[  FAILED' "$OUT/tiled_tests.log" | head -10
    T="$OUT/tiled.jsonl"
    sizes="${TILED_SIZES:-8,12,16,24,32}"
    timeout "$(left 120)" "$BENCH" --grids 100,500 --modes tiled --tile-sizes "$sizes" --variants graph,graph-pdl \
        --frames 200 --warmup 20 --compare >>"$T" 2>>"$OUT/tiled.err"
    timeout "$(left 120)" "$BENCH" --grids 2000 --modes tiled --tile-sizes "$sizes" --variants graph,graph-pdl \
        --frames 100 --warmup 3 >>"$T" 2>>"$OUT/tiled.err"
    timeout "$(left 90)" "$BENCH" --grids 100,500 --modes tiled,hybrid --variants graph,graph-pdl \
        --frames 200 --warmup 20 --compare >>"$T" 2>>"$OUT/tiled.err"
    timeout "$(left 90)" "$BENCH" --grids 2000 --modes tiled,hybrid --variants graph,graph-pdl \
        --frames 100 --warmup 3 >>"$T" 2>>"$OUT/tiled.err"
    timeout "$(left 60)" ncu --clock-control none --kernel-name regex:k_tiled --launch-skip 90 --launch-count 3 \
        --section SpeedOfLight --section MemoryWorkloadAnalysis --section LaunchStats --section Occupancy \
        --section WarpStateStats "$BENCH" --grids 500 --modes tiled --variants launch --frames 2 --warmup 1 \
        >"$OUT/tiled_ncu.txt" 2>&1
    note "tiled bench: $(wc -l <"$T") lines"
    python3 - "$T" <<'EOF' | tee -a "$OUT/summary.txt"
import json, sys
for line in open(sys.argv[1]):
    r = json.loads(line)
    if "compare" in r:
        print(f"  cmp {r['grid']:>5} {r['mode']:<8} t={r.get('tile_size', 0):<2} {r['variant']:<10} "
              f"equal={r['hash_equal_60']} dx10={r['max_abs_dx_10']:.3g} dx60={r['max_abs_dx_60']:.3g}")
    else:
        dev = r.get('device_ms_median', 0)
        print(f"  {r['grid']:>5} {r['mode']:<8} t={r.get('tile_size', 0):<2} {r['variant']:<10} dev med {dev:.4f} ms/f "
              f"{1000.0 / dev if dev > 0 else 0:.0f} f/s {r['gsolves_per_s']:.1f} G/s passes={r['passes']} "
              f"stretch={r['stretch_mean']:.2e}")
EOF
    grep -E '^  (void drape::cuda::)?k_|Duration|DRAM Throughput|L2 Cache Throughput|Achieved Occupancy' \
        "$OUT/tiled_ncu.txt" | tee -a "$OUT/summary.txt"
fi

if has ncu; then
    # Where the time of a 500x500 frame goes: one colored pass, one integrate, one Jacobi pair,
    # and the tiled mode's passes (the first tiling integrating, the shifted one, the clusters).
    for k in k_independent k_integrate k_jacobi_correction k_jacobi_gather regex:k_tiled; do
        mode=hybrid skip=400 count=1
        case $k in k_jacobi*) mode=jacobi skip=60 ;; k_integrate) skip=60 ;; regex:k_tiled) mode=tiled skip=90 count=3 ;; esac
        timeout "$(left 60)" ncu --clock-control none --kernel-name "$k" --launch-skip $skip --launch-count $count \
            --section SpeedOfLight --section MemoryWorkloadAnalysis --section LaunchStats --section Occupancy \
            --section WarpStateStats "$BENCH" --grids 500 --modes $mode --variants launch --frames 2 --warmup 1 \
            >>"$OUT/ncu.txt" 2>&1
    done
    note "ncu: $(grep -cE 'Duration' "$OUT/ncu.txt") kernels profiled"
    grep -E '^  (void drape::cuda::)?k_|Duration|Memory Throughput|DRAM Throughput|L2 Cache Throughput|Compute \(SM\) Throughput|Achieved Occupancy' \
        "$OUT/ncu.txt" | tee -a "$OUT/summary.txt"
fi

if has cli; then
    timeout "$(left 120)" "$BUILD/app/drape" bench --backends cuda --modes tiled,hybrid,coloring,jacobi,seed --grids 100,500 --frames 50 \
        >"$OUT/cli_bench.jsonl" 2>&1
    note "drape bench rc=$? ($(wc -l <"$OUT/cli_bench.jsonl") lines)"
    # A contact scene as users run it: the table cloth (two cloths, self-collision, a mesh collider).
    timeout "$(left 60)" "$BUILD/app/drape" run --scene "$ROOT/assets/scenes/table_cloth.json" --backend cuda \
        --frames 200 --json --quiet >"$OUT/table_cloth_cuda.json" 2>&1
    note "table_cloth cuda rc=$?: $(python3 -c 'import json,sys; r=json.load(open(sys.argv[1])); print(r["ms_per_frame"], "ms/frame,", r["particles"], "particles, finite", r["finite"], r["state_hash"])' "$OUT/table_cloth_cuda.json" 2>&1 | tail -1)"
fi

if has features; then
    # What each feature costs a frame on the GPU (docs/BENCHMARKS.md, issue 21): the seed grid with
    # one feature at a time, then the feature scenes as users run them; `drape run` wall ms a frame.
    J="$OUT/features.jsonl"
    for grid in 100 500; do
        for f in "" "--air --wind 3,0,0" "--pins corners" "--pins corners --tethers off" "--self-collision" \
                 "--pins corners --tear 0.05"; do
            echo "{\"features\": \"--grid $grid $f\"}" >>"$J"
            timeout "$(left 60)" "$BUILD/app/drape" run --grid $grid $f --backend cuda --frames 200 --json --quiet \
                >>"$J" 2>>"$OUT/features.err"
        done
    done
    for scene in wind_flag flag box_carry lift_cloth torn_curtain rocks table_cloth; do
        echo "{\"features\": \"$scene\"}" >>"$J"
        timeout "$(left 60)" "$BUILD/app/drape" run --scene "$ROOT/assets/scenes/$scene.json" --backend cuda --frames 200 \
            --json --quiet >>"$J" 2>>"$OUT/features.err"
    done
    # A tear's cost on the GPU: the split, the event (the cuda load_torn) and the frame after it.
    [ -x "$BUILD/bench/drape_tearing_study" ] && timeout "$(left 90)" "$BUILD/bench/drape_tearing_study" 100 200 \
        --backend cuda >"$OUT/tearing_cuda.txt" 2>&1 && sed 's/^/  /' "$OUT/tearing_cuda.txt" | tee -a "$OUT/summary.txt"
    python3 - "$J" <<'PY' | tee -a "$OUT/summary.txt"
import json, sys
what = None
for line in open(sys.argv[1]):
    r = json.loads(line)
    if "features" in r:
        what = r["features"]
        continue
    print(f"  {what:<40} {r['ms_per_frame']:.3f} ms/f {r['particles']} particles finite={r['finite']} {r['mode']} {r['state_hash']}")
PY
fi

if has omp; then
    # The CPU backends on this host's cores: serial and omp at 1..16 threads, every mode, one run
    # (docs/BENCHMARKS.md, CPU scaling). OMP_WAIT_POLICY stays the default (spinning barriers).
    J="$OUT/omp_scaling.jsonl"
    for grid in 100 500 2000; do
        frames=20; [ $grid = 500 ] && frames=8; [ $grid = 2000 ] && frames=2
        for t in serial 1 2 4 8 16; do
            b="--backends omp --threads $t"; [ $t = serial ] && b="--backends serial"
            timeout "$(left 120)" "$BUILD/app/drape" bench $b --modes jacobi,coloring,hybrid,seed,tiled --grids $grid \
                --frames $frames --warmup 1 --json >>"$J" 2>>"$OUT/omp_scaling.err"
        done
    done
    note "omp scaling: $(wc -l <"$J") runs"
    python3 - "$J" <<'PY' | tee -a "$OUT/summary.txt"
import json, sys
for l in open(sys.argv[1]):
    if not l.startswith("{"):
        continue
    r = json.loads(l)
    print(f"  cpu {r['scene']:<12} {r['mode']:<9} {r['backend']:<6} t={r['threads']:<3} {r['ms_per_frame']:.3f} ms/f")
PY
fi

if has viewer; then
    if [ -d "$GPX/bin" ]; then
        cp "$GPX/bin/xkbcomp" /usr/bin/xkbcomp 2>/dev/null || true    # Xvfb calls it by this path
        mkdir -p /usr/share/X11 && { [ -d /usr/share/X11/xkb ] || cp -r "$GPX/share/xkb" /usr/share/X11/; }
        # Xvfb's GLX loads Mesa's swrast from its compiled-in DRI path (it ignores
        # LIBGL_DRIVERS_PATH); without it the server offers no GLXFBConfig at all.
        DRI=/usr/lib/x86_64-linux-gnu/dri
        mkdir -p "$DRI" && { [ -e "$DRI/swrast_dri.so" ] || cp "$GPX/dri/swrast_dri.so" "$DRI/"; }
        NVLIB=$(ls -d /usr/local/nvidia/lib64 /usr/local/nvidia/lib 2>/dev/null | tr '\n' ':')
        { ldconfig -p | grep -iE 'nvidia|libGLX|libGL\.' ; echo "NVLIB=$NVLIB"; } >"$OUT/viewer_env.txt" 2>&1
        LIBGL_DRIVERS_PATH="$GPX/dri" LD_LIBRARY_PATH="$GPX/lib:${LD_LIBRARY_PATH:-}" \
            "$GPX/bin/Xvfb" :7 -screen 0 1280x720x24 -nolisten tcp +extension GLX >"$OUT/xvfb.log" 2>&1 &
        XPID=$!
        sleep 2
        for mode in ${VIEW_MODES:-interop host mesa}; do
            vendor=nvidia iv=on
            [ "$mode" = host ] && iv=off
            [ "$mode" = mesa ] && vendor=mesa
            start=$SECONDS
            DISPLAY=:7 __GLX_VENDOR_LIBRARY_NAME=$vendor DRAPE_GL_INTEROP=$iv LIBGL_DRIVERS_PATH="$GPX/dri" \
                LD_LIBRARY_PATH="${NVLIB}$GPX/lib:${LD_LIBRARY_PATH:-}" \
                timeout "$(left 45)" "$GPX/build/app/drape" view --frames 200 --screenshot "$OUT/view_$mode.png" \
                >"$OUT/view_$mode.log" 2>&1
            rc=$?
            note "viewer $mode rc=$rc ($((SECONDS - start)) s): $(grep -E 'fps|error|GL|interop' "$OUT/view_$mode.log" | head -3 | tr '\n' ' ')"
            if [ $rc -ne 0 ] && [ -x "$GPX/bin/strace" ]; then  # the libraries the client could not open
                DISPLAY=:7 __GLX_VENDOR_LIBRARY_NAME=$vendor LIBGL_DRIVERS_PATH="$GPX/dri" LIBGL_DEBUG=verbose \
                    LD_LIBRARY_PATH="${NVLIB}$GPX/lib:${LD_LIBRARY_PATH:-}" timeout 30 "$GPX/bin/strace" -f -e trace=openat \
                    -o "$OUT/view_$mode.strace" "$GPX/build/app/drape" view --frames 2 >/dev/null 2>&1
                grep -E 'ENOENT' "$OUT/view_$mode.strace" | grep -oE '"[^"]*\.so[^"]*"' | xargs -rn1 basename |
                    sort | uniq -c | sort -rn | head -8 >"$OUT/view_$mode.missing"
                note "  not found: $(awk '{print $2}' "$OUT/view_$mode.missing" | tr '\n' ' ')"
            fi
        done
        kill "$XPID" 2>/dev/null
    else
        note "skipped viewer: no .gpuapp/bundle.tar.xz"
    fi
fi

if has sanitize; then
    # A subset covering every kernel and variant (the full suite is ~3M launches).
    FILTER="${SAN_FILTER:-*hybrid_launch:*seed_graph:*jacobi_graph_pdl:*coloring_launch:*tiled_graph_pdl:CudaSolver.TiledMatches*:CudaSolverApi.*:CudaSolver.LargerCloths*:CudaContactLists.*:*CudaContactVariants*/launch:*CudaContactsSwitch.*/graph_pdl}"
    # racecheck is slow: kernels of every kind, on small cloths.
    RFILTER="${SAN_RFILTER:-*MatchesSerial*/seed_launch:*MatchesSerial*/jacobi_graph_pdl:*MatchesSerial*/tiled_launch:CudaSolverApi.WriteVertices*:CudaSolverApi.Finite*:CudaContactLists.*:*CudaContactVariants*/graph_pdl}"
    for tool in ${SAN_TOOLS:-racecheck:150 memcheck:100 initcheck:60 synccheck:60}; do
        limit=$(left "${tool#*:}"); tool=${tool%:*}
        [ "$limit" -gt 10 ] || { note "skipped $tool: deadline"; continue; }
        start=$SECONDS
        f="$FILTER"; [ "$tool" = racecheck ] && f="$RFILTER"
        timeout "$limit" compute-sanitizer --tool "$tool" --error-exitcode 99 "$TESTS" --gtest_filter="$f" \
            >>"$OUT/sanitizer.log" 2>&1
        rc=$?
        note "compute-sanitizer $tool rc=$rc ($((SECONDS - start)) s): $(grep -E 'ERROR SUMMARY|RACECHECK SUMMARY' "$OUT/sanitizer.log" | tail -1)"
        [ $rc -eq 0 ] || status=1
    done
fi

if has pair; then
    # Builds side by side: PAIR="name=path ..." (bench binaries; the path "main" is this bundle's
    # drape_cuda_bench), run in turn for PAIR_ROUNDS rounds with the same PAIR_ARGS; per row the
    # device median of each build and whether their state hashes agree (a change meant to keep
    # the bits must keep them).
    P="$OUT/pair.jsonl"
    args="${PAIR_ARGS:---grids 100,500 --modes tiled --tile-sizes 8,16 --variants graph,graph-pdl --frames 200 --warmup 20}"
    for r in $(seq "${PAIR_ROUNDS:-2}"); do
        for entry in ${PAIR:-main=main}; do
            name=${entry%%=*} path=${entry#*=}
            [ "$path" = main ] && path=$BENCH
            timeout "$(left 90)" "$path" $args 2>>"$OUT/pair.err" | sed "s/^{/{\"build\": \"$name\", /" >>"$P"
        done
    done
    note "pair: $(wc -l <"$P") lines"
    python3 - "$P" <<'PY' | tee -a "$OUT/summary.txt"
import collections, json, sys
rows = collections.OrderedDict()
for line in open(sys.argv[1]):
    r = json.loads(line)
    key = (r["grid"], r["mode"], r.get("tile_size", 0), r["variant"])
    rows.setdefault(key, collections.OrderedDict()).setdefault(r["build"], []).append((r.get("device_ms_median", 0), r["hash"]))
for (grid, mode, tile, variant), builds in rows.items():
    hashes = {h for runs in builds.values() for _, h in runs}
    cells = "  ".join(f"{b} " + "/".join(f"{ms:.4f}" for ms, _ in runs) for b, runs in builds.items())
    print(f"  {grid:>5} {mode:<8} t={tile:<2} {variant:<10} {cells}  same bits={len(hashes) == 1}")
PY
fi

if has fmad; then
    # The same backend with FMA contraction allowed: how far it drifts from serial.
    if configure_build "$BUILD-fmad" -DDRAPE_CUDA_FMAD=ON; then
        timeout "$(left 200)" "$BUILD-fmad/tests/drape_cuda_tests" --gtest_filter='*MatchesSerial*' >"$OUT/fmad.log" 2>&1
        note "fmad tests rc=$?"
        "$BUILD-fmad/bench/drape_cuda_bench" --grids 100,500 --modes hybrid,coloring,jacobi,seed,tiled --variants auto \
            --frames 20 --warmup 2 --compare 2>&1 | grep compare >>"$OUT/fmad.log"
        grep compare "$OUT/fmad.log" | tee -a "$OUT/summary.txt"
    else
        note "fmad build failed"
    fi
fi
# The device tool returns at most 8 files: everything but the summary, the bench lines and the
# screenshots goes into one archive.
( cd "$OUT" && ls | grep -vE '^(summary\.txt|bench\.jsonl|view_.*\.png|logs.*\.tgz)$' >/tmp/drape-logs.lst &&
  tar czf "logs_$(echo $STAGES | tr ' ' '_').tgz" -T /tmp/drape-logs.lst && xargs rm -f </tmp/drape-logs.lst ) 2>/dev/null
exit $status
