#!/usr/bin/env python3
"""Functions that fit on a screen and files small enough to read whole (CONTRIBUTING.md, "Style").

Under solver/, app/, io/, python/ and bench/: no function longer than MAX_FUNCTION_LINES lines (as lizard measures
a function: from the line of its name to its closing brace), no source file longer than
MAX_FILE_LINES lines. Lizard picks a reader by a file's name and knows no CUDA name (its command
line skips them), so a .cu or .cuh file is read as C++, which CUDA's code is to a function counter.
One line per breach on stderr and exit 1; exit 0 when the tree keeps to both.

usage: check_function_length.py ROOT              check the tree at ROOT
       check_function_length.py --self-test ROOT  plant a function and a file one line too long
                                                  (and ones exactly at the limits) in copies of
                                                  ROOT's folders and check only the long ones
                                                  are caught
"""
import hashlib
import os
import shutil
import sys
import tempfile

MAX_FUNCTION_LINES = 60
MAX_FILE_LINES = 400
FOLDERS = ("solver", "app", "io", "python", "bench")
SOURCE_SUFFIXES = (".h", ".hpp", ".cpp", ".cc", ".cu", ".cuh")
CUDA_SUFFIXES = (".cu", ".cuh")

try:
    import lizard
except ImportError:
    print(f"function_length: the Python module lizard (PyPI) is missing from {sys.executable}; install it "
          f"with `{sys.executable} -m pip install lizard==1.26.2`", file=sys.stderr)
    sys.exit(2)

_analyzer = lizard.FileAnalyzer(lizard.get_extensions([]))
_functions_of = {}  # sha256 of (reader's name, text) -> [(name, start line, length)]


def sources(root):
    """The source files under FOLDERS of root, in a fixed order."""
    for folder in FOLDERS:
        for dirpath, dirnames, filenames in os.walk(os.path.join(root, folder)):
            dirnames.sort()
            for name in sorted(filenames):
                if name.endswith(SOURCE_SUFFIXES):
                    yield os.path.join(dirpath, name)


def functions(path, text):
    """(name, start line, length in lines) of every function lizard finds in text."""
    reader_name = path + ".cpp" if path.endswith(CUDA_SUFFIXES) else path
    key = hashlib.sha256((os.path.basename(reader_name) + "\0" + text).encode()).hexdigest()
    if key not in _functions_of:  # the self-test's copies repeat every unchanged file
        info = _analyzer.analyze_source_code(reader_name, text)
        _functions_of[key] = [(f.name, f.start_line, f.length) for f in info.function_list]
    return _functions_of[key]


def breaches(root):
    """One line per function or file over its limit, and the numbers of files and functions read."""
    out, files, count = [], 0, 0
    for path in sources(root):
        rel = os.path.relpath(path, root)
        with open(path, encoding="utf-8", errors="replace") as f:
            text = f.read()
        files += 1
        lines = len(text.splitlines())
        if lines > MAX_FILE_LINES:
            out.append(f"{rel}: {lines} lines, over {MAX_FILE_LINES}: split it by what its parts do")
        for name, start, length in functions(path, text):
            count += 1
            if length > MAX_FUNCTION_LINES:
                out.append(f"{rel}:{start}: {name} has {length} lines, over {MAX_FUNCTION_LINES}: "
                           "split it into functions that each do one thing")
    return out, files, count


def check(root):
    missing = [d for d in FOLDERS if not os.path.isdir(os.path.join(root, d))]
    if missing:
        print(f"function_length: {root} has no {', '.join(missing)}", file=sys.stderr)
        return 2
    out, files, count = breaches(root)
    for line in out:
        print(line, file=sys.stderr)
    if out:
        return 1
    print(f"function_length: ok ({files} files, {count} functions; at most {MAX_FUNCTION_LINES} lines a "
          f"function, {MAX_FILE_LINES} a file)")
    return 0


def files_named(root, suffix):
    """Every file under FOLDERS of root whose name ends in suffix, sorted (not through sources())."""
    return sorted(os.path.join(d, n) for folder in FOLDERS for d, _, names in os.walk(os.path.join(root, folder))
                  for n in names if n.endswith(suffix))


def long_function(name, lines):
    """A C++ function of exactly `lines` lines (as lizard counts them), named `name`."""
    body = ["    int x = 0;"] + ["    ++x;"] * (lines - 4) + ["    return x;"]
    return "\n".join([f"int {name}() {{"] + body + ["}"]) + "\n"


def self_test(root):
    tmp = tempfile.mkdtemp(prefix="function_length_")
    copy = os.path.join(tmp, "t")
    try:
        def fresh():
            shutil.rmtree(copy, ignore_errors=True)
            for d in FOLDERS:
                shutil.copytree(os.path.join(root, d), os.path.join(copy, d))

        def append(rel, text):
            with open(os.path.join(copy, rel), "a", encoding="utf-8") as f:
                f.write(text)

        def lines_of(rel):
            with open(os.path.join(copy, rel), encoding="utf-8") as f:
                return len(f.read().splitlines())

        def pad_to(rel, lines):
            have = lines_of(rel)
            assert have < lines, f"{rel} already has {have} lines"
            append(rel, "// padding\n" * (lines - have))

        fresh()
        baseline = set(breaches(copy)[0])  # the tree's own breaches, if any, are function_length's to report
        failed = False

        def expect(what, caught, needle):
            """After a plant: a new breach line naming `needle` when `caught`, else no new line."""
            nonlocal failed
            new = sorted(set(breaches(copy)[0]) - baseline)
            hit = any(needle in line for line in new)
            if caught and not hit:
                print(f"self-test: {what} was not caught (new breaches: {new})", file=sys.stderr)
                failed = True
            if not caught and new:
                print(f"self-test: {what} was reported: {new}", file=sys.stderr)
                failed = True

        limit = MAX_FUNCTION_LINES
        fresh(); start = lines_of("solver/src/plan.cpp") + 1
        append("solver/src/plan.cpp", long_function("planted_long", limit + 1))
        expect(f"a {limit + 1}-line function in solver/src/plan.cpp", True,
               f"solver/src/plan.cpp:{start}: planted_long has {limit + 1} lines")
        fresh(); append("solver/src/plan.cpp", long_function("planted_at_limit", limit))
        expect(f"a {limit}-line function", False, "planted_at_limit")
        cu = files_named(copy, ".cu")
        if cu:
            rel = os.path.relpath(cu[0], copy)
            fresh(); append(rel, long_function("planted_cuda", limit + 1))
            expect(f"a {limit + 1}-line function in {rel}", True, f"planted_cuda has {limit + 1} lines")
        fresh(); append("app/cli/commands.h", "inline " + long_function("planted_header", limit + 1))
        expect(f"a {limit + 1}-line function in a header", True, "app/cli/commands.h:")
        fresh(); pad_to("io/src/scene.cpp", MAX_FILE_LINES + 1)
        expect(f"a {MAX_FILE_LINES + 1}-line file", True, f"io/src/scene.cpp: {MAX_FILE_LINES + 1} lines")
        fresh(); pad_to("io/src/scene.cpp", MAX_FILE_LINES)
        expect(f"a {MAX_FILE_LINES}-line file", False, "io/src/scene.cpp")
        cuh = files_named(copy, ".cuh")
        if cuh:
            rel = os.path.relpath(cuh[0], copy)
            fresh(); pad_to(rel, MAX_FILE_LINES + 1)
            expect(f"a {MAX_FILE_LINES + 1}-line {rel}", True, f"{rel}: {MAX_FILE_LINES + 1} lines")
        if failed:
            return 1
        print("function_length self-test: every planted long function and file caught, none at the limits")
        return 0
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


def main(argv):
    if len(argv) == 3 and argv[1] == "--self-test":
        return self_test(argv[2])
    if len(argv) == 2 and not argv[1].startswith("-"):
        return check(argv[1])
    print("usage: check_function_length.py [--self-test] ROOT", file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv))
