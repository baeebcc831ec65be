"""drape.sweep on a local Ray of 2 CPUs: one report per run equal to the CLI's, a summary
table, and a resumed sweep that computes only the missing run."""

import csv
import json

import pytest

import drape
from conftest import cli_report, simulation_fields

ray = pytest.importorskip("ray")

BASE = {"cloth": {"grid": [12, 12], "spacing": 0.15}, "solve": {"backend": "omp"}}
GRID = {"compliance.stretch": [0.0, 1e-4], "solve.mode": ["jacobi", "hybrid"]}
FRAMES = 20


@pytest.fixture(scope="module")
def local_ray():
    ray.init(num_cpus=2, include_dashboard=False, object_store_memory=80 * 1024 * 1024,
             logging_level="warning", log_to_driver=False)
    yield
    ray.shutdown()


def test_a_sweep_writes_the_clis_reports_and_resumes(local_ray, tmp_path, capsys):
    out = tmp_path / "sweep"
    rows = drape.sweep(BASE, GRID, frames=FRAMES, out=out)
    assert [r["status"] for r in rows] == ["done"] * 4
    assert [(r["compliance.stretch"], r["solve.mode"]) for r in rows] == [
        (0.0, "jacobi"), (0.0, "hybrid"), (1e-4, "jacobi"), (1e-4, "hybrid")]
    assert len({r["state_hash"] for r in rows}) == 4
    runs = sorted((out / "runs").iterdir())
    assert len(runs) == 4
    for run, row in zip(runs, rows):
        report = json.loads((run / "report.json").read_text())
        assert report["state_hash"] == row["state_hash"]
        theirs = cli_report("--scene", run / "scene.json", "--frames", FRAMES)
        assert simulation_fields(report) == simulation_fields(theirs), run.name
    with open(out / "summary.csv") as f:
        table = list(csv.DictReader(f))
    assert [t["state_hash"] for t in table] == [r["state_hash"] for r in rows]
    assert "sweep: 4/4 runs" in capsys.readouterr().err

    # Interrupted: one report lost. The next sweep computes that run only.
    kept = {r: (r / "report.json").stat().st_mtime_ns for r in runs if r != runs[2]}
    (runs[2] / "report.json").unlink()
    again = drape.sweep(BASE, GRID, frames=FRAMES, out=out)
    assert [r["status"] for r in again] == ["skipped", "skipped", "done", "skipped"]
    assert [r["state_hash"] for r in again] == [r["state_hash"] for r in rows]
    assert {r: (r / "report.json").stat().st_mtime_ns for r in kept} == kept

    # From a shell: python -m drape.sweep SPEC.json (all runs finished: nothing to compute).
    spec = tmp_path / "spec.json"
    spec.write_text(json.dumps({"scene": BASE, "grid": GRID, "frames": FRAMES, "out": str(out)}))
    from drape.sweep import main
    assert main([str(spec)]) == 0
    assert "4 runs, 0 failed" in capsys.readouterr().out


def test_a_bad_sweep_is_refused_before_anything_runs(tmp_path, capsys):
    from drape.sweep import main
    with pytest.raises(ValueError, match=r"run 1 .*solve.mode: unknown mode 'fast'"):
        drape.sweep(BASE, {"solve.mode": ["jacobi", "fast"]}, out=tmp_path / "x")
    spec = tmp_path / "spec.json"
    spec.write_text(json.dumps({"scene": BASE, "grid": {"step.substeps": 3}}))
    assert main([str(spec), "--out", str(tmp_path / "y")]) == 2
    assert "must be a list" in capsys.readouterr().err
