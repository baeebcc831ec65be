"""drape.Simulation: the CLI's bits and report, state as views of the solver's arrays, the
viewer's actions as calls, live parameters, exports, errors."""

import filecmp
import json
import subprocess
import sys
import threading

import numpy as np
import pytest

import drape
from conftest import ROOT, cli, cli_report, simulation_fields

FLAG = ROOT / "assets" / "scenes" / "flag.json"


def small(**keys):
    """A 20x20 grid of 10 cm cells over the sphere: a few ms a frame."""
    return drape.Scene(cloth={"grid": [20, 20], "spacing": 0.1}, **keys)


@pytest.mark.parametrize("backend,threads", [("serial", None), ("omp", 2)])
def test_report_and_state_hash_equal_drape_run(backend, threads):
    sim = drape.Simulation(drape.Scene.load(FLAG), backend=backend, threads=threads)
    sim.step(10)
    sim.step(15)
    mine = sim.report()
    theirs = cli_report("--scene", FLAG, "--backend", backend, "--threads", threads or 0, "--frames", 25)
    assert mine["state_hash"] == theirs["state_hash"]
    assert simulation_fields(mine) == simulation_fields(theirs)
    assert mine["backend"] == backend and mine["frames"] == 25
    assert sim.stretch_error() == (mine["stretch_error_mean"], mine["stretch_error_max"])


def test_positions_and_velocities_are_views_of_the_solver_arrays():
    sim = drape.Simulation(small(), backend="omp", threads=2)
    x, v = sim.positions, sim.velocities
    assert x.dtype == np.float32 and x.shape == (sim.num_particles, 3) and x.flags.writeable
    address = x.__array_interface__["data"][0]
    sim.step(3)
    assert sim.positions.__array_interface__["data"][0] == address
    assert np.shares_memory(x, sim.positions) and np.shares_memory(v, sim.velocities)
    assert np.array_equal(x, sim.positions)  # the old view shows the new state
    sim.reset()
    assert np.shares_memory(x, sim.positions)  # reset keeps the arrays where they are
    assert not sim.normals.flags.writeable


def test_writes_through_the_views_are_seen_by_the_next_step():
    lifted = drape.Simulation(small(), backend="serial")
    lifted.positions[:, 1] += 0.5          # through the view
    lifted.velocities[:5] = (0.0, 2.0, 0.0)
    lifted.step(4)
    assigned = drape.Simulation(small(), backend="serial")
    x = assigned.positions.copy()
    x[:, 1] += 0.5
    v = np.zeros_like(x)
    v[:5] = (0.0, 2.0, 0.0)
    assigned.positions = x                # through the setter (Solver::set_state)
    assigned.velocities = v
    assigned.step(4)
    untouched = drape.Simulation(small(), backend="serial")
    untouched.step(4)
    assert lifted.report()["state_hash"] == assigned.report()["state_hash"]
    assert lifted.report()["state_hash"] != untouched.report()["state_hash"]
    assert lifted.report()["mean_y"] > untouched.report()["mean_y"] + 0.3


def test_setters_refuse_bad_arrays_and_nan_written_through_a_view_fails_the_step():
    sim = drape.Simulation(small(), backend="serial")
    with pytest.raises(ValueError, match=r"shape \(441, 3\)"):
        sim.positions = np.zeros((10, 3))
    bad = sim.positions.copy()
    bad[3, 0] = np.nan
    with pytest.raises(ValueError, match="finite"):
        sim.positions = bad
    sim.step(2)
    sim.positions[7, 1] = np.inf
    with pytest.raises(drape.SimulationError, match="non-finite .* at frame 3 .* the state of frame 2 is kept"):
        sim.step(1)
    assert sim.frame == 2


def test_pins_grab_and_drag_are_the_viewers_actions():
    sim = drape.Simulation(small(sphere={"on": False}), backend="serial")
    corner = 0
    start = sim.positions[corner].copy()
    sim.pin([corner, 20])
    assert set(np.flatnonzero(sim.inv_masses == 0)) == {0, 20}
    sim.step(10)
    assert np.array_equal(sim.positions[corner], start)
    sim.unpin(np.array([corner]))
    sim.step(5)
    assert sim.positions[corner][1] < start[1]
    sim.grab(220)
    assert sim.grabbed == 220
    target = (0.3, 2.5, -0.2)
    sim.drag(target)
    before = np.linalg.norm(sim.positions[220] - np.array(target))
    sim.step(60)  # pulled by the drag's attachment (compliant: the cloth hangs from it and sags)
    assert np.linalg.norm(sim.positions[220] - np.array(target)) < 0.25 * before  # free, it would fall away
    sim.release()
    assert sim.grabbed is None
    with pytest.raises(IndexError, match="out of range"):
        sim.pin(441)
    with pytest.raises(ValueError, match="3 finite numbers"):
        sim.grab(1)
        sim.drag((0.0, float("nan"), 0.0))


def test_live_params_and_mode_use_the_scene_files_keys():
    sim = drape.Simulation(small(), backend="serial")
    sim.params["gravity"] = [0.0, 0.0, 0.0]
    sim.step(5)
    assert np.allclose(sim.positions, sim.rest_positions)  # no gravity: nothing moves
    sim.params.update({"gravity": [0, -10, 0], "compliance.stretch": 1e-6})
    sim.set_mode("jacobi")
    assert sim.params["compliance.stretch"] == pytest.approx(1e-6)
    assert sim.report()["mode"] == "jacobi" and sim.scene["solve.mode"] == "jacobi"
    with pytest.raises(ValueError, match="cloth.grid cannot change"):
        sim.set(cloth={"grid": [5, 5]})
    with pytest.raises(ValueError, match="^step.substeps: "):
        sim.params["step.substeps"] = 0
    assert sim.params["step.substeps"] == 30  # nothing changed
    with pytest.raises(KeyError):
        sim.params["cloth.grid"]


def test_colliders_are_added_moved_and_removed_between_steps():
    sim = drape.Simulation(small(sphere={"on": False}), backend="serial")
    i = sim.add_collider(type="box", center=[0, 1.0, 0], half_extents=[0.3, 0.2, 0.3])
    assert i == 0 and sim.colliders[0]["type"] == "box"
    sim.step(40)
    assert sim.report()["inside_colliders"] == 0
    assert sim.report()["min_y"] < 1.2   # hangs over the box's sides
    sim.move_collider(0, center=[0, 0.5, 0])
    assert sim.colliders[0]["center"] == [0, 0.5, 0]
    sim.add_collider(type="mesh", file=str(ROOT / "assets" / "colliders" / "table.obj"), center=[0, 0, 2])
    sim.step(1)
    sim.remove_collider(0)
    assert [c["type"] for c in sim.colliders] == ["mesh"]
    with pytest.raises(ValueError, match="unknown field"):
        sim.add_collider(type="sphere", centre=[0, 0, 0])
    with pytest.raises(IndexError):
        sim.move_collider(5, center=[0, 0, 0])


def test_exports_equal_drape_runs(in_tmp):
    scene_file = in_tmp / "s.json"
    small(sphere={"radius": 0.4}).save(scene_file)
    cli("run", "--scene", scene_file, "--backend", "serial", "--frames", 4, "--every", 2,
        "--export-obj", in_tmp / "cli", "--export-usd", in_tmp / "cli.usda", "-q")
    with drape.Simulation(drape.Scene.load(scene_file), backend="serial") as sim:
        sim.export_obj(str(in_tmp / "py"), every=2)
        sim.export_usd(str(in_tmp / "py.usda"), every=2)
        sim.step(4)
        assert [e["frames"] for e in sim.report()["exports"]] == [2, 2]
    names = ["cloth_0002.obj", "cloth_0004.obj", "colliders.obj"]  # the sphere and the ground too
    assert sorted(p.name for p in (in_tmp / "py").iterdir()) == names
    for n in names:
        assert filecmp.cmp(in_tmp / "py" / n, in_tmp / "cli" / n, shallow=False)
    assert (in_tmp / "py.usda").read_text() == (in_tmp / "cli.usda").read_text()


def test_step_releases_the_gil():
    sim = drape.Simulation(drape.Scene(cloth={"grid": [60, 60], "spacing": 0.05}), backend="serial")
    t = threading.Thread(target=sim.step, args=(40,))
    t.start()
    refused = False
    while t.is_alive() and not refused:
        try:
            sim.report()
        except RuntimeError as e:
            refused = "another thread" in str(e)
    t.join()
    assert refused, "the main thread never ran while the other stepped"
    assert sim.frame == 40


def test_bad_backend_and_threads_raise_the_scene_messages():
    with pytest.raises(ValueError, match=r"^solve.backend: unknown backend 'tpu'"):
        drape.Simulation(small(), backend="tpu")
    with pytest.raises(ValueError, match="threads must be in"):
        drape.Simulation(small(), threads=-1)
    with pytest.raises(ValueError, match="frames must be >= 0"):
        drape.Simulation(small(), backend="serial").step(-1)


def test_a_cloth_too_large_for_memory_raises_memoryerror():
    code = ("import resource, drape\n"
            "resource.setrlimit(resource.RLIMIT_AS, (1 << 30, 1 << 30))\n"
            "try:\n"
            "    drape.Simulation(drape.Scene(cloth={'grid': [2000, 2000]}), backend='serial')\n"
            "except MemoryError as e:\n"
            "    print('MemoryError:', e)\n")
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert p.returncode == 0, p.stderr
    assert p.stdout.startswith("MemoryError: out of memory: a cloth of 4004001 particles"), p.stdout
