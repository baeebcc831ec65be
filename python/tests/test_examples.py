"""The examples run (small sizes; the sweep example's code is test_sweep's)."""

import os
import subprocess
import sys

import numpy as np
import pytest

from conftest import ROOT


def run(script, *args, cwd):
    p = subprocess.run([sys.executable, str(ROOT / "examples" / script), *map(str, args)], cwd=cwd,
                       capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr
    return p.stdout


def test_stretch_per_mode(tmp_path):
    out = run("stretch_per_mode.py", "--frames", 3, "--backend", "omp", cwd=tmp_path)
    for mode in ("jacobi", "coloring", "hybrid", "seed"):
        assert mode in out


@pytest.mark.skipif(not os.environ.get("IMAGE_TOOL"), reason="built without the viewer (render)")
def test_render_dataset(tmp_path):
    out = run("render_dataset.py", "--count", 2, "--frames", 5, "--size", 64, "--out", "ds", cwd=tmp_path)
    assert "wrote 2 images" in out
    labels = np.load(tmp_path / "ds" / "labels.npz")
    assert labels["params"].shape == (2, 5) and labels["positions"].shape == (2, 33 * 33, 3)
    assert (tmp_path / "ds" / "0001.png").stat().st_size > 0
