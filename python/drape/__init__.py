"""drape: XPBD cloth simulation (serial, OpenMP and CUDA backends) from Python.

A scene is the scene files' keys; a simulation steps it on a backend and shares its state with
NumPy (on the CPU backends: views of the solver's own arrays, no copy) or, on CUDA, with torch,
CuPy and JAX through DLPack::

    import drape
    scene = drape.Scene(cloth={"grid": [40, 40], "spacing": 0.1})
    sim = drape.Simulation(scene, backend="omp")
    sim.step(60)
    print(sim.report()["state_hash"], sim.positions.shape)

``drape.render(sim)`` draws the state as ``drape shot`` does; ``drape.sweep`` runs a grid of
parameters as Ray tasks (``pip install .[ray]``).
"""

from collections.abc import MutableMapping

from ._core import (
    DeviceArray,
    Scene,
    Simulation,
    SimulationError,
    auto_backend,
    backends,
    live_keys,
    render,
    scene_keys,
    write_image,
)

__all__ = [
    "DeviceArray",
    "Params",
    "Scene",
    "Simulation",
    "SimulationError",
    "auto_backend",
    "backends",
    "live_keys",
    "render",
    "scene_keys",
    "sweep",
    "write_image",
]


class Params(MutableMapping):
    """A running Simulation's live scene keys as a dict: ``sim.params["gravity"] = [0, -5, 0]``.

    Reading gives the value now; setting one key, or several at once with ``update()``, changes
    the simulation between steps as :meth:`Simulation.set` does (ValueError with the scene
    file's message, nothing changed). The keys are :func:`live_keys` (every scene key but
    ``cloth.*`` and ``solve.backend``); none can be deleted.
    """

    def __init__(self, sim: Simulation) -> None:
        """The live keys of `sim` (what ``sim.params`` returns)."""
        self._sim = sim
        self._keys = tuple(live_keys())

    def __getitem__(self, key: str):
        """The value of a live key now (KeyError for another key)."""
        if key not in self._keys:
            raise KeyError(key)
        return self._sim.scene[key]

    def __setitem__(self, key: str, value) -> None:
        """Sets one live key (see Simulation.set)."""
        self._sim.set(**{key: value})

    def __delitem__(self, key: str) -> None:
        """Refused: every key always has a value."""
        raise TypeError("scene keys cannot be deleted; set them instead")

    def __iter__(self):
        """The live keys, in scene-file order."""
        return iter(self._keys)

    def __len__(self) -> int:
        """Number of live keys."""
        return len(self._keys)

    def update(self, other=(), /, **keys) -> None:
        """Sets several live keys at once (all or none change)."""
        changes = dict(other, **keys)
        if changes:
            self._sim.set(**changes)

    def __repr__(self) -> str:
        """The live keys and their values."""
        return "drape.Params(" + repr(dict(self.items())) + ")"


def __getattr__(name: str):
    """drape.sweep, imported when first used (it needs Ray only when it runs)."""
    if name == "sweep":
        import importlib

        return importlib.import_module(".sweep", __name__)  # callable: drape.sweep(...) runs a sweep
    raise AttributeError(f"module 'drape' has no attribute {name!r}")
