"""On a GPU host: the cuda backend's buffers reach torch and CuPy without a copy, writes from
them are seen by the solver, the GPU gives serial's bits, and an 8-run sweep runs on the GPU.
Skipped where no CUDA device is usable (and each part where torch, CuPy or Ray is missing)."""

import json

import numpy as np
import pytest

import drape

pytestmark = pytest.mark.skipif("cuda" not in drape.backends(), reason="no usable CUDA device")


def scene():
    return drape.Scene(cloth={"grid": [30, 30], "spacing": 0.08})


def test_the_gpu_gives_serials_bits():
    gpu = drape.Simulation(scene(), backend="cuda")
    cpu = drape.Simulation(scene(), backend="serial")
    gpu.step(20)
    cpu.step(20)
    assert gpu.report()["state_hash"] == cpu.report()["state_hash"]


def test_torch_shares_the_device_buffers():
    torch = pytest.importorskip("torch")
    sim = drape.Simulation(scene(), backend="cuda")
    a = sim.positions_device()
    t = torch.from_dlpack(a)
    assert t.is_cuda and t.shape == (sim.num_particles, 3) and t.stride() == (4, 1)
    assert t.data_ptr() == a.ptr == a.__cuda_array_interface__["data"][0]
    assert torch.as_tensor(a, device="cuda").data_ptr() == a.ptr
    assert torch.from_dlpack(sim.positions_device(padded=True)).shape == (sim.num_particles, 4)
    assert np.array_equal(t.cpu().numpy(), sim.positions)
    t[:, 1] += 0.5                      # written on the GPU, seen by the next step
    torch.cuda.synchronize()
    ref = drape.Simulation(scene(), backend="serial")
    x = ref.positions.copy()
    x[:, 1] += 0.5
    ref.positions = x
    sim.step(5)
    ref.step(5)
    assert sim.report()["state_hash"] == ref.report()["state_hash"]
    assert torch.equal(t.cpu(), torch.from_numpy(np.array(sim.positions)))  # still the solver's memory


def test_cupy_shares_the_device_buffers():
    cupy = pytest.importorskip("cupy")
    sim = drape.Simulation(scene(), backend="cuda")
    sim.step(3)
    a = sim.positions_device()
    c = cupy.asarray(a)                                # __cuda_array_interface__
    d = cupy.from_dlpack(sim.velocities_device())      # DLPack
    n = cupy.from_dlpack(sim.normals_device())
    assert c.data.ptr == a.ptr and c.strides == (16, 4)
    assert d.data.ptr == sim.velocities_device().ptr
    assert n.shape == (sim.num_particles, 3)
    assert np.array_equal(cupy.asnumpy(c), sim.positions)
    assert np.array_equal(cupy.asnumpy(n), sim.normals)


def test_a_sweep_of_8_runs_uses_the_gpu(tmp_path):
    ray = pytest.importorskip("ray")
    ray.init(num_cpus=4, num_gpus=1, include_dashboard=False, logging_level="warning", log_to_driver=False)
    try:
        assert ray.cluster_resources().get("GPU", 0) >= 1
        base = {"cloth": {"grid": [40, 40], "spacing": 0.06}, "solve": {"backend": "auto"}}
        grid = {"compliance.stretch": [0.0, 1e-6, 1e-5, 1e-4], "solve.mode": ["jacobi", "hybrid"]}
        rows = drape.sweep(base, grid, frames=30, out=tmp_path / "gpu", gpus_per_run=0.25)
    finally:
        ray.shutdown()
    assert [r["status"] for r in rows] == ["done"] * 8
    assert {r["backend"] for r in rows} == {"cuda"}
    for run in sorted((tmp_path / "gpu" / "runs").iterdir()):
        report = json.loads((run / "report.json").read_text())
        serial = drape.Simulation(drape.Scene.load(run / "scene.json"), backend="serial")
        serial.step(30)
        assert report["state_hash"] == serial.report()["state_hash"], run.name
