"""drape.Scene: the scene files' keys, checks and messages, from dicts, keywords and files."""

import json

import numpy as np
import pytest

import drape
from conftest import ROOT, cli, cli_report


def cli_message(tmp_path, doc) -> str:
    """What `drape run --scene FILE` says about a scene file holding `doc` (its one stderr line,
    without the command's and the file's prefix)."""
    path = tmp_path / "scene.json"
    path.write_text(json.dumps(doc))
    p = cli("run", "--scene", path, "--frames", "1", check=False)
    assert p.returncode == 2, p.stderr
    lines = p.stderr.strip().splitlines()
    assert len(lines) == 1, p.stderr
    prefix = f"drape run: --scene {path}: "
    assert lines[0].startswith(prefix), lines[0]
    return lines[0][len(prefix):]


BAD = [
    {"sphere": {"radias": 1.0}},
    {"sphere": {"radius": -1.0}},
    {"step": {"substeps": 0}},
    {"step": {"substeps": 2.5}},
    {"solve": {"mode": "fast"}},
    {"solve": {"backend": "tpu"}},
    {"cloth": {"grid": [0, 4]}},
    {"cloth": {"grid": [4, 4], "mesh": "x.obj"}},
    {"compliance": {"stretch": "soft"}},
    {"gravity": [0, -10]},
    {"colliders": [{"type": "cone"}]},
    {"colliders": [{"type": "box", "half_extent": [1, 1, 1]}]},
    {"contact": {"collision_radius": 0}},
    {"cloth": 3},
    {"cloth": {"grid": [3, 3], "pins": "top"}},
    {"cloth": {"grid": [3, 3], "pins": [0, 0]}},
    {"cloth": {"grid": [3, 3], "pins": [-1]}},
    {"cloth": {"grid": [3, 3], "pins": [16]}},
    {"cloth": {"grid": [3, 3], "pins": [1.5]}},
]


@pytest.mark.parametrize("doc", BAD, ids=[json.dumps(d) for d in BAD])
def test_bad_keys_and_values_raise_the_cli_message(tmp_path, doc):
    expected = cli_message(tmp_path, doc)
    with pytest.raises(ValueError) as dict_err:
        drape.Scene.from_dict(doc)
    assert str(dict_err.value) == expected
    with pytest.raises(ValueError) as kw_err:
        drape.Scene(**doc)
    assert str(kw_err.value) == expected


def test_no_cloth_is_the_commands_default_scene():
    s = drape.Scene()
    if drape.auto_backend() == "cuda":
        assert s["cloth.grid"] == [500, 500] and s["cloth.spacing"] == pytest.approx(0.01)
    else:
        assert s["cloth.grid"] == [100, 100] and s["cloth.spacing"] == pytest.approx(0.05)
        assert "CPU-sized 100x100" in s.note
    assert drape.Scene(cloth={"grid": [10, 10]}).note == ""


def test_dotted_and_grouped_keys_are_the_same_scene():
    a = drape.Scene(**{"cloth.grid": [12, 8], "cloth.spacing": 0.05, "solve.mode": "jacobi", "gravity": [0, -5, 0]})
    b = drape.Scene(cloth={"grid": [12, 8], "spacing": 0.05}, solve={"mode": "jacobi"}, gravity=(0, -5, 0))
    c = drape.Scene.from_dict({"cloth": {"grid": np.array([12, 8])}, "cloth.spacing": np.float32(0.05),
                               "solve.mode": "jacobi", "gravity": np.array([0.0, -5.0, 0.0])})
    assert a == b == c
    assert a["cloth.grid"] == [12, 8] and a["solve.mode"] == "jacobi" and a["gravity"] == [0, -5, 0]
    assert a != drape.Scene(cloth={"grid": [12, 9]})
    with pytest.raises(KeyError):
        a["cloth.colour"]


def test_a_key_given_twice_or_not_a_scene_value_is_refused():
    with pytest.raises(ValueError, match="appears twice"):
        drape.Scene(**{"cloth.grid": [4, 4]}, cloth={"grid": [5, 5]})
    with pytest.raises(ValueError, match="not a scene value"):
        drape.Scene(gravity={1, 2, 3})
    with pytest.raises(ValueError, match="nested deeper"):
        deep = [0]
        for _ in range(40):
            deep = [deep]
        drape.Scene(gravity=deep)


def test_to_dict_save_and_load_give_the_scene_back(tmp_path):
    scene = drape.Scene.load(ROOT / "assets" / "scenes" / "table_cloth.json")
    assert drape.Scene.from_dict(scene.to_dict()) == scene
    path = tmp_path / "again.json"
    scene.save(path)
    assert drape.Scene.load(path) == scene
    assert scene["colliders"][0]["file"].endswith("assets/colliders/table.obj")
    assert json.loads(path.read_text())["colliders"][0]["file"].endswith("table.obj")
    with pytest.raises(ValueError, match="no such file"):
        drape.Scene.load(tmp_path / "none.json")


def test_replace_changes_only_the_given_keys():
    base = drape.Scene(cloth={"grid": [10, 10]}, compliance={"bending": 1e-3})
    changed = base.replace(**{"compliance.stretch": 1e-6}, solve={"mode": "coloring"})
    assert changed["compliance.stretch"] == pytest.approx(1e-6)
    assert changed["compliance.bending"] == pytest.approx(1e-3)
    assert changed["solve.mode"] == "coloring" and base["solve.mode"] == "auto"
    assert changed["cloth.grid"] == [10, 10]
    with pytest.raises(ValueError, match="substeps"):
        base.replace(step={"substeps": -3})


def test_scene_keys_are_the_files():
    keys = drape.scene_keys()
    assert keys[0] == "cloth.grid" and "colliders" in keys and "solve.hybrid_fraction" in keys
    assert "cloth.grid" not in drape.live_keys() and "gravity" in drape.live_keys()


def test_pins_as_a_list_of_indices_are_the_clis_and_the_files():
    scene = drape.Scene(cloth={"grid": [10, 10], "spacing": 0.1, "pins": [0, 5, 120]}, sphere={"on": False})
    assert scene["cloth.pins"] == [0, 5, 120]
    assert drape.Scene.from_dict(scene.to_dict()) == scene
    assert drape.Scene(**{"cloth.grid": [10, 10], "cloth.spacing": 0.1, "cloth.pins": [0, 5, 120],
                          "sphere.on": False}) == scene
    assert scene.replace(**{"cloth.pins": "none"})["cloth.pins"] == "none"
    sim = drape.Simulation(scene, backend="serial")
    assert list(np.flatnonzero(sim.inv_masses == 0)) == [0, 5, 120]
    sim.step(20)
    report = cli_report("--grid", 10, "--spacing", 0.1, "--pin", "0,5,120", "--no-sphere", "--backend", "serial",
                        "--frames", 20)
    assert sim.report()["state_hash"] == report["state_hash"]
    assert report["scene_file"]["cloth"]["pins"] == [0, 5, 120]
