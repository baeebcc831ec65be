// drape._core: the extension behind the `drape` Python package (python/drape/__init__.py
// re-exports it): scenes, simulations, their state as arrays, rendering.
#include "py_common.h"

NB_MODULE(_core, m) {
    m.doc() = "drape's C++ core: Scene, Simulation, render (use the `drape` package).";
    drape::py::bind_scene(m);
    drape::py::bind_simulation(m);
    drape::py::bind_render(m);
}
