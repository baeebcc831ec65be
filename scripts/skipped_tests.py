#!/usr/bin/env python3
"""Prints how many tests CTest skipped and why, from its JUnit report (ctest --output-junit).

A GoogleTest case skipped with GTEST_SKIP() << reason gives its reason (the lines between
"file:line: Skipped" and "[  SKIPPED ]"); a script that exits with its SKIP_RETURN_CODE gives its
last line of output. Tests with the same reason are counted together.
    scripts/skipped_tests.py build/Testing/junit.xml
"""
import re
import sys
import xml.etree.ElementTree as ET
from collections import OrderedDict


def reason(out: str) -> str:
    lines = [l.strip() for l in out.splitlines()]
    for i, l in enumerate(lines):
        if re.search(r":\d+: Skipped$", l):
            why = []
            for w in lines[i + 1:]:
                if w.startswith("[  SKIPPED ]"):
                    break
                if w:
                    why.append(w)
            return " ".join(why) or "GTEST_SKIP() without a reason"
    rest = [l for l in lines if l]
    return rest[-1] if rest else "no output"


def main() -> int:
    if len(sys.argv) != 2:
        print("usage: skipped_tests.py JUNIT_XML", file=sys.stderr)
        return 2
    try:
        cases = ET.parse(sys.argv[1]).getroot().iter("testcase")
    except (OSError, ET.ParseError) as e:
        print(f"skipped_tests: cannot read {sys.argv[1]}: {e}", file=sys.stderr)
        return 2
    total = 0
    by_reason: "OrderedDict[str, list]" = OrderedDict()
    for case in cases:
        total += 1
        if case.find("skipped") is None:
            continue
        why = reason(case.findtext("system-out") or "")
        by_reason.setdefault(why, []).append(case.get("name"))
    skipped = sum(len(v) for v in by_reason.values())
    print(f"{skipped} of {total} tests skipped" + (":" if skipped else ""))
    for why, names in by_reason.items():
        shown = ", ".join(names[:3]) + (f", ... ({len(names) - 3} more)" if len(names) > 3 else "")
        print(f"  {len(names):4d}  {why}  [{shown}]")
    return 0


if __name__ == "__main__":
    sys.exit(main())
