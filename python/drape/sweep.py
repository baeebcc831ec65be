"""Batches of drape runs on Ray: the cartesian product of scene keys, one Ray task a run.

``drape.sweep(base_scene, {"compliance.stretch": [0, 1e-6, 1e-4], "solve.mode": ["jacobi",
"hybrid"]}, frames=120, out="sweep")`` runs the 6 scenes as Ray tasks (a GPU each where CUDA
is in use, else a CPU core each) and writes, under ``out``:

- ``runs/<run>/scene.json``: the run's scene (a scene file: ``drape run --scene`` replays it),
- ``runs/<run>/report.json``: its report, the dict ``drape run --json`` prints,
- ``runs/<run>/obj/``, ``runs/<run>/drape.usda``: its frames, when asked (``obj``, ``usd``),
- ``summary.csv`` (and ``summary.parquet`` with ``table=("csv", "parquet")`` where pyarrow is
  installed): one row a run, the swept keys and the report's main numbers,
- ``sweep.json``: what was asked.

Run again with the same ``out`` and it resumes: a run whose report is there (for the same
scene and frames) is skipped, only the missing ones are computed. Without a cluster it starts
a local Ray (stopped again at the end); ``address=`` or ``RAY_ADDRESS`` sends the tasks to a
cluster, whose workers must have drape installed. Ray is an optional extra (``pip install
.[ray]``): the rest of drape works without it.

From a shell: ``python -m drape.sweep SPEC.json`` with a spec such as
``{"scene": "flag.json", "grid": {"solve.mode": ["jacobi", "hybrid"]}, "frames": 60,
"out": "sweep"}`` (``scene`` a scene file, relative to the spec, or a scene dict; the other
keys are sweep()'s arguments).
"""

from __future__ import annotations

import csv
import itertools
import json
import os
import re
import sys
import time
import types
from pathlib import Path
from typing import Any, Iterable, Mapping

__all__ = ["plan", "sweep", "main"]

# The report's numbers the summary table keeps, besides the swept keys.
SUMMARY_FIELDS = (
    "backend", "frames", "state_hash", "finite", "stretch_error_mean", "stretch_error_max",
    "min_y", "mean_y", "max_sphere_depth", "close_pairs", "inside_colliders", "ms_per_frame",
)


def _as_scene(base):
    import drape

    if isinstance(base, drape.Scene):
        return base
    if isinstance(base, Mapping):
        return drape.Scene.from_dict(dict(base))
    return drape.Scene.load(os.fspath(base))


def _run_name(index: int, changes: Mapping[str, Any]) -> str:
    parts = [f"{index:04d}"] + [f"{k}={json.dumps(v, separators=(',', ':'))}" for k, v in changes.items()]
    name = re.sub(r"[^A-Za-z0-9._=+-]+", "-", "_".join(parts)).strip("-")
    return name[:120]


def plan(base_scene, grid: Mapping[str, Iterable[Any]]) -> list[dict]:
    """The runs of a sweep, in order: dicts of ``index``, ``name``, ``changes`` (key: value) and
    ``scene`` (the run's scene-file dict). Every scene is checked here: a bad key or value
    raises ValueError naming the run before anything starts."""
    base = _as_scene(base_scene)
    keys = list(grid)
    values = []
    for k in keys:
        v = grid[k]
        if isinstance(v, (str, bytes)) or not isinstance(v, Iterable):
            raise ValueError(f"the values of {k} must be a list")
        values.append(list(v))
        if not values[-1]:
            raise ValueError(f"{k} has no values")
    runs = []
    for index, combo in enumerate(itertools.product(*values)):
        changes = dict(zip(keys, combo))
        try:
            scene = base.replace(**changes)
        except ValueError as e:
            raise ValueError(f"run {index} ({changes}): {e}") from None
        runs.append({"index": index, "name": _run_name(index, changes), "changes": changes, "scene": scene.to_dict()})
    return runs


def _write_json(path: Path, value) -> None:
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(json.dumps(value, indent=1) + "\n")
    os.replace(tmp, path)  # a report is there whole or not at all: resuming trusts it


def _finished(run_dir: Path, scene: dict, frames: int) -> dict | None:
    """The run's report if it was finished for this scene and frame count, else None."""
    try:
        report = json.loads((run_dir / "report.json").read_text())
        asked = json.loads((run_dir / "scene.json").read_text())
    except (OSError, ValueError):
        return None
    if asked != scene or report.get("frames_requested") != frames or report.get("interrupted"):
        return None
    return report


def run_one(scene: dict, frames: int, run_dir: str, threads: int, obj: bool, usd: bool, every: int) -> dict:
    """One run (what each Ray task does): simulates the scene, writes its exports and then its
    report (atomically: a report on disk means a finished run). Returns the report, or
    ``{"error": message}`` for a run that failed (non-finite, say), with error.txt written."""
    import drape

    out = Path(run_dir)
    out.mkdir(parents=True, exist_ok=True)
    (out / "error.txt").unlink(missing_ok=True)
    _write_json(out / "scene.json", scene)
    try:
        with drape.Simulation(drape.Scene.from_dict(scene), threads=threads) as sim:
            if obj:
                sim.export_obj(str(out / "obj"), every=every)
            if usd:
                sim.export_usd(str(out / "drape.usda"), every=every)
            sim.step(frames)
            sim.finish_exports()
            report = sim.report()
            report.pop("exports", None)
    except (drape.SimulationError, ValueError, MemoryError, OSError) as e:
        (out / "error.txt").write_text(f"{type(e).__name__}: {e}\n")
        return {"error": f"{type(e).__name__}: {e}"}
    _write_json(out / "report.json", report)
    return report


def _summary_row(run: dict, report: dict, status: str) -> dict:
    row = {"run": run["name"], "status": status}
    row.update(run["changes"])
    for f in SUMMARY_FIELDS:
        row[f] = report.get(f, "")
    if "error" in report:
        row["error"] = report["error"]
    return row


def _write_tables(out: Path, rows: list[dict], table: Iterable[str]) -> None:
    fields: list[str] = []
    for r in rows:
        fields += [k for k in r if k not in fields]
    table = set(table)
    if "csv" in table:
        tmp = out / "summary.csv.tmp"
        with open(tmp, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=fields, restval="")
            w.writeheader()
            for r in rows:
                w.writerow({k: json.dumps(v) if isinstance(v, (list, dict)) else v for k, v in r.items()})
        os.replace(tmp, out / "summary.csv")
    if "parquet" in table:
        try:
            import pyarrow as pa
            import pyarrow.parquet as pq
        except ImportError:
            print("sweep: summary.parquet needs pyarrow (pip install pyarrow); wrote summary.csv", file=sys.stderr)
            return
        cols = {k: [json.dumps(r.get(k)) if isinstance(r.get(k), (list, dict)) else r.get(k) for r in rows]
                for k in fields}
        pq.write_table(pa.table(cols), out / "summary.parquet")


def _resources(ray, scene: dict, cpus_per_run: int, gpus_per_run: float | None) -> tuple[dict, bool]:
    """Ray resources of one run: a GPU where the scene runs on cuda (or auto, on a cluster that
    has GPUs), else `cpus_per_run` cores."""
    backend = scene.get("solve", {}).get("backend", "auto")
    gpus = ray.cluster_resources().get("GPU", 0)
    use_gpu = backend == "cuda" or (backend == "auto" and gpus > 0)
    if use_gpu:
        return {"num_cpus": 1, "num_gpus": 1 if gpus_per_run is None else gpus_per_run}, True
    return {"num_cpus": cpus_per_run}, False


def sweep(base_scene, grid: Mapping[str, Iterable[Any]], frames: int = 60, out: str | os.PathLike = "sweep", *,
          obj: bool = False, usd: bool = False, every: int = 1, address: str | None = None,
          num_cpus: int | None = None, cpus_per_run: int = 1, gpus_per_run: float | None = None,
          resume: bool = True, table: Iterable[str] = ("csv",), progress: bool = True) -> list[dict]:
    """Runs every combination of `grid`'s values over `base_scene` for `frames` frames as Ray
    tasks, writing one report per run and a summary table under `out` (see the module).

    base_scene: a Scene, a scene dict or a scene file's path. grid: dotted scene keys, each a
    list of values. obj / usd / every: export each run's frames (every `every`-th) as OBJ files
    or a USD stage. address: a Ray cluster (default: RAY_ADDRESS, else a local Ray of
    `num_cpus` cores, started and stopped here; an already started Ray is used as it is).
    cpus_per_run: cores (and omp threads) per CPU run; gpus_per_run: GPUs per cuda run
    (default 1; 0.5 packs two on a GPU). resume=False recomputes finished runs. table: "csv"
    and / or "parquet". Returns the summary rows, in run order; each has ``status``: "done"
    (computed now), "skipped" (finished before) or "failed".
    """
    if frames < 0:
        raise ValueError("frames must be >= 0")
    if every < 1:
        raise ValueError("every must be >= 1")
    runs = plan(base_scene, grid)
    out = Path(out)
    (out / "runs").mkdir(parents=True, exist_ok=True)
    _write_json(out / "sweep.json", {"base_scene": _as_scene(base_scene).to_dict(), "grid": {k: list(v) for k, v in grid.items()},
                                     "frames": frames, "obj": obj, "usd": usd, "every": every})
    rows: list[dict | None] = [None] * len(runs)
    todo = []
    for run in runs:
        report = _finished(out / "runs" / run["name"], run["scene"], frames) if resume else None
        if report is not None:
            rows[run["index"]] = _summary_row(run, report, "skipped")
        else:
            todo.append(run)
    if todo:
        _compute(todo, rows, out, frames, obj, usd, every, address, num_cpus, cpus_per_run, gpus_per_run,
                 progress, len(runs))
    elif progress:
        print(f"sweep: all {len(runs)} runs were finished before ({out})", file=sys.stderr)
    done = [r for r in rows if r is not None]
    _write_tables(out, done, table)
    return done


def _compute(todo, rows, out, frames, obj, usd, every, address, num_cpus, cpus_per_run, gpus_per_run, progress,
             total):
    try:
        import ray
    except ImportError:
        raise ImportError("drape.sweep needs Ray: pip install 'ray>=2.9' (or pip install .[ray])") from None
    started = not ray.is_initialized()
    if started:
        ray.init(address=address, num_cpus=num_cpus if address is None else None, include_dashboard=False,
                 logging_level="warning", log_to_driver=False)
    try:
        task = ray.remote(run_one)
        pending = {}
        for run in todo:
            res, gpu = _resources(ray, run["scene"], cpus_per_run, gpus_per_run)
            threads = 0 if gpu else cpus_per_run
            ref = task.options(**res).remote(run["scene"], frames, str((out / "runs" / run["name"]).resolve()),
                                             threads, obj, usd, every)
            pending[ref] = run
        start, finished = time.monotonic(), total - len(todo)
        while pending:
            ready, _ = ray.wait(list(pending), num_returns=1)
            for ref in ready:
                run = pending.pop(ref)
                report = ray.get(ref)
                rows[run["index"]] = _summary_row(run, report, "failed" if "error" in report else "done")
                finished += 1
                if progress:
                    print(f"sweep: {finished}/{total} runs ({total - len(todo)} skipped), {run['name']}"
                          f"{' failed: ' + report['error'] if 'error' in report else ''}, "
                          f"{time.monotonic() - start:.1f} s", file=sys.stderr, flush=True)
    finally:
        if started:
            ray.shutdown()


def main(argv: list[str] | None = None) -> int:
    """``python -m drape.sweep SPEC.json [--out DIR] [--address ADDR] [--no-resume]``."""
    import argparse

    p = argparse.ArgumentParser(prog="python -m drape.sweep", description="Run a drape sweep on Ray from a JSON spec.")
    p.add_argument("spec", help="JSON: scene (a scene file or dict), grid, frames, out, and sweep()'s other arguments")
    p.add_argument("--out", help="output folder (overrides the spec's)")
    p.add_argument("--address", help="Ray cluster address (default: RAY_ADDRESS, else a local Ray)")
    p.add_argument("--no-resume", action="store_true", help="recompute runs that were finished before")
    a = p.parse_args(argv)
    try:
        spec = json.loads(Path(a.spec).read_text())
        if not isinstance(spec, dict) or "scene" not in spec or "grid" not in spec:
            raise ValueError("the spec is a JSON object with at least \"scene\" and \"grid\"")
        scene = spec.pop("scene")
        if isinstance(scene, str):
            scene = Path(a.spec).parent / scene
        grid = spec.pop("grid")
        if a.out:
            spec["out"] = a.out
        if a.address:
            spec["address"] = a.address
        if a.no_resume:
            spec["resume"] = False
        rows = sweep(scene, grid, **spec)
    except (OSError, ValueError, TypeError, ImportError) as e:
        print(f"drape sweep: {e}", file=sys.stderr)
        return 2
    failed = sum(r["status"] == "failed" for r in rows)
    print(f"drape sweep: {len(rows)} runs, {failed} failed; summary in {Path(spec.get('out', 'sweep')) / 'summary.csv'}")
    return 1 if failed else 0


class _CallableModule(types.ModuleType):
    """drape.sweep is this module and, called, its sweep() function."""

    def __call__(self, *args, **kwargs):
        """sweep(*args, **kwargs)."""
        return sweep(*args, **kwargs)


sys.modules[__name__].__class__ = _CallableModule

if __name__ == "__main__":
    sys.exit(main())
