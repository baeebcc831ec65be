"""drape.render: the pictures `drape shot` writes, within the goldens' tolerance."""

import os
import subprocess

import numpy as np
import pytest

import drape
from conftest import ROOT, cli

IMAGE_TOOL = os.environ.get("IMAGE_TOOL")
pytestmark = pytest.mark.skipif(not IMAGE_TOOL, reason="built without the viewer (no drape_image_tool)")

# tests/shots/cases.txt's seed_g40s10_serial_hybrid082_f060: the seed's scene on a 40x40 grid.
CASE = "seed_g40s10_serial_hybrid082_f060"
SHOT = ["--grid", 40, "--spacing", 0.1, "--backend", "serial", "--mode", "hybrid", "--hybrid-fraction", 0.082,
        "--frames", 60]


def compare(golden, actual, diff) -> subprocess.CompletedProcess:
    """The screenshot tests' comparison (tests/shots/image_compare.cpp's tolerance)."""
    return subprocess.run([IMAGE_TOOL, "compare", str(golden), str(actual), str(diff)], capture_output=True, text=True)


@pytest.fixture(scope="module")
def stepped():
    scene = drape.Scene(cloth={"grid": [40, 40], "spacing": 0.1}, solve={"mode": "hybrid", "hybrid_fraction": 0.082})
    sim = drape.Simulation(scene, backend="serial")
    sim.step(60)
    return sim


def test_render_equals_drape_shot_and_the_golden(stepped, tmp_path):
    image = drape.render(stepped, 320, 240)
    assert image.shape == (240, 320, 3) and image.dtype == np.uint8
    mine = tmp_path / "mine.png"
    drape.write_image(str(mine), image)
    shot = tmp_path / "shot.png"
    cli("shot", *SHOT, "--out", shot, "-q")
    for reference in (shot, ROOT / "tests" / "shots" / "golden" / f"{CASE}.png"):
        p = compare(reference, mine, tmp_path / "diff.png")
        assert p.returncode == 0, f"{reference}: {p.stdout}{p.stderr}"
    assert stepped.frame == 60  # rendering steps nothing


def test_the_camera_and_the_toggles_change_the_picture(stepped, tmp_path):
    base = drape.render(stepped, 160, 120)
    turned = drape.render(stepped, 160, 120, camera={"yaw": 2.0, "distance": 6.0})
    wire = drape.render(stepped, 160, 120, wireframe=True)
    assert not np.array_equal(base, turned) and not np.array_equal(base, wire)
    assert np.array_equal(base, drape.render(stepped, 160, 120))  # reproducible
    with pytest.raises(ValueError, match="unknown camera field"):
        drape.render(stepped, 160, 120, camera={"zoom": 2})
    with pytest.raises(ValueError, match="1..8192"):
        drape.render(stepped, 0, 120)
    with pytest.raises(ValueError, match=r"\.png"):
        drape.write_image(str(tmp_path / "x.bmp"), base)
