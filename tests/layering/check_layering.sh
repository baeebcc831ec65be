#!/usr/bin/env bash
# The libraries' direction (io/CMakeLists.txt says what io may include): drape_io sits on top of
# drape_solver, never the reverse.
#   - No file under solver/ includes one of io's headers (io/include/drape/*.h).
#   - Every quoted include of a file under io/ is a public header of io or of the solver
#     (io/include/, solver/include/), or, for a source of io/src/, one of io's own private
#     headers there; none names the solver's private solver/src/ (quoted or in <>).
#   - No header name is in both include/drape/ folders (which one a file got would depend on
#     the include path's order).
# One line per breach on stderr and exit 1; exit 0 when the tree keeps to the rules.
#
# usage: check_layering.sh ROOT           check the tree at ROOT
#        check_layering.sh --self-test ROOT   plant each kind of breach in a copy of ROOT's
#                                             solver/ and io/ and check that every one is caught
set -u

# Every #include line of the files under $1 named like $2...: "path:line", one a line.
includes() {
    local dir=$1 args=() pat
    shift
    for pat in "$@"; do args+=(-o -name "$pat"); done
    find "$dir" -type f \( "${args[@]:1}" \) -print0 | sort -z |
        xargs -0 grep -HE '^[[:space:]]*#[[:space:]]*include' || true
}

# Splits one "path:line" of includes() into f (the file), quote (" or <) and inc (the name).
parse() {
    f=${1%%:*}
    local line=${1#*:}
    [[ $line =~ ^[[:space:]]*#[[:space:]]*include[[:space:]]*([\"\<])([^\"\>]+) ]] || return 1
    quote=${BASH_REMATCH[1]}
    inc=${BASH_REMATCH[2]}
}

check() {
    local root=$1 bad=0 hit f quote inc
    local io_inc=$root/io/include solver_inc=$root/solver/include
    if [[ ! -d $io_inc/drape || ! -d $solver_inc/drape || ! -d $root/solver/src || ! -d $root/io/src ]]; then
        echo "check_layering: $root has no solver/include, solver/src, io/include or io/src" >&2
        return 2
    fi
    for f in "$io_inc"/drape/*.h; do
        if [[ -e $solver_inc/drape/${f##*/} ]]; then
            echo "drape/${f##*/} is in both io/include and solver/include" >&2
            bad=1
        fi
    done
    # solver/: no io header.
    while IFS= read -r hit; do
        parse "$hit" || continue
        if [[ $inc == drape/* && -e $io_inc/$inc ]]; then
            echo "${f#"$root"/} includes $inc, an io header (io/include): the solver may not depend on io" >&2
            bad=1
        fi
    done < <(includes "$root/solver" '*.h' '*.cpp' '*.cu' '*.cuh')
    # io/: public headers and its own private ones only.
    while IFS= read -r hit; do
        parse "$hit" || continue
        if [[ $quote == '<' ]]; then
            if [[ -e $root/solver/src/$inc ]]; then
                echo "${f#"$root"/} includes <$inc>, the solver's private solver/src/$inc" >&2
                bad=1
            fi
            continue
        fi
        if [[ -e $io_inc/$inc || -e $solver_inc/$inc ]]; then continue; fi
        if [[ $f == "$root/io/src/"* && -e $root/io/src/$inc ]]; then continue; fi
        if [[ -e $root/solver/src/$inc ]]; then
            echo "${f#"$root"/} includes \"$inc\", the solver's private solver/src/$inc: give the solver a public declaration (solver/include/drape/)" >&2
        elif [[ -e $root/io/src/$inc ]]; then
            echo "${f#"$root"/} includes \"$inc\", a private header of io/src, from a public header" >&2
        else
            echo "${f#"$root"/} includes \"$inc\", neither a public header (io/include, solver/include) nor one of io/src" >&2
        fi
        bad=1
    done < <(includes "$root/io" '*.h' '*.cpp')
    if ((bad)); then return 1; fi
    echo "layering: ok"
}

# Each breach planted in a fresh copy must fail the check, with a line naming the file.
self_test() {
    local root=$1 failed=0
    tmp=$(mktemp -d) || exit 2
    trap 'rm -rf "$tmp"' EXIT
    fresh() {
        rm -rf "$tmp/t" && mkdir -p "$tmp/t" && cp -r "$root/solver" "$root/io" "$tmp/t/"
    }
    expect_fail() {  # what, the file that must be named
        local out rc
        out=$(check "$tmp/t" 2>&1 >/dev/null)
        rc=$?
        if [[ $rc -ne 1 || $out != *"$2"* ]]; then
            echo "self-test: $1 was not caught (exit $rc): $out" >&2
            failed=1
        fi
    }
    fresh
    if ! check "$tmp/t" >/dev/null; then
        echo "self-test: the unchanged copy fails" >&2
        exit 1
    fi
    local cu
    cu=$(find "$tmp/t/solver/src" -name '*.cu' | sort | head -n 1)

    fresh; echo '#include "drape/scene.h"' >>"$tmp/t/solver/src/grid.cpp"
    expect_fail "a solver source including io's scene.h" "solver/src/grid.cpp"
    fresh; echo '#include "drape/mesh.h"' >>"$tmp/t/solver/include/drape/model.h"
    expect_fail "a solver header including io's mesh.h" "solver/include/drape/model.h"
    if [[ -n $cu ]]; then
        fresh; cu=$(find "$tmp/t/solver/src" -name '*.cu' | sort | head -n 1)
        echo '#include <drape/export.h>' >>"$cu"
        expect_fail "a CUDA source including <drape/export.h>" "${cu#"$tmp/t"/}"
    fi
    fresh; echo '#include "common/tethers.h"' >>"$tmp/t/io/src/report.cpp"
    expect_fail "an io source including the solver's common/tethers.h" "io/src/report.cpp"
    fresh; echo '#include <tearing.h>' >>"$tmp/t/io/src/export.cpp"
    expect_fail "an io source including <tearing.h>" "io/src/export.cpp"
    fresh; echo '#include "obj_text.h"' >>"$tmp/t/io/include/drape/mesh.h"
    expect_fail "an io public header including a private io/src header" "io/include/drape/mesh.h"
    fresh; echo '#include "no_such_header.h"' >>"$tmp/t/io/src/scene.cpp"
    expect_fail "an io source including an unknown header" "io/src/scene.cpp"
    fresh; cp "$tmp/t/io/include/drape/printable.h" "$tmp/t/solver/include/drape/"
    expect_fail "a header name in both include folders" "drape/printable.h"
    if ((failed)); then exit 1; fi
    echo "layering self-test: every planted breach caught"
}

if [[ ${1:-} == --self-test ]]; then
    self_test "${2:?usage: check_layering.sh --self-test ROOT}"
else
    check "${1:?usage: check_layering.sh ROOT}"
fi
