"""Shared helpers of the Python module's tests: the repository, the drape CLI and its reports.

CTest runs them from the repository root with PYTHONPATH at build/python and DRAPE_BIN at the
CLI (python/CMakeLists.txt); by hand: ``PYTHONPATH=build/python DRAPE_BIN=build/app/drape
.venv/bin/python -m pytest python/tests``.
"""

import json
import os
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]

# Report fields that measure the machine rather than the simulation (times, CPU name, the omp
# thread count picked): everything else must be equal between the module and the CLI.
MACHINE_FIELDS = {"ms_per_frame", "wall_ms_per_frame", "constraint_solves_per_s", "last_frame_stage_ms", "device", "threads", "note"}


def drape_bin() -> str:
    """The drape executable (DRAPE_BIN, else build/app/drape)."""
    return os.environ.get("DRAPE_BIN", str(ROOT / "build" / "app" / "drape"))


def cli(*args, check=True) -> subprocess.CompletedProcess:
    """Runs the drape CLI from the repository root; returns the finished process."""
    p = subprocess.run([drape_bin(), *map(str, args)], cwd=ROOT, capture_output=True, text=True)
    if check and p.returncode != 0:
        raise AssertionError(f"drape {' '.join(map(str, args))} exited {p.returncode}: {p.stderr}")
    return p


def cli_report(*args) -> dict:
    """`drape run ARGS --json -q`'s report."""
    return json.loads(cli("run", *args, "--json", "-q").stdout)


def simulation_fields(report: dict) -> dict:
    """The report without the machine's fields."""
    return {k: v for k, v in report.items() if k not in MACHINE_FIELDS}


@pytest.fixture
def in_tmp(tmp_path, monkeypatch):
    """Runs the test in a fresh folder."""
    monkeypatch.chdir(tmp_path)
    return tmp_path
