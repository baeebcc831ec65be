// What the extension's files share: the Scene and Simulation objects Python holds, the
// conversion between Python values and scene-file JSON, and the errors Python sees.
#pragma once

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <nanobind/nanobind.h>
#include <nanobind/stl/string.h>
#include <nlohmann/json.hpp>

#include "drape/export.h"
#include "drape/scene.h"
#include "drape/simulation.h"

namespace drape::py {

namespace nb = nanobind;

/// Why a scene that tears is refused: a tear reloads the solver with more particles, which
/// moves the arrays the positions / velocities views point into.
inline constexpr const char* kNoTearing =
    "tearing (tear.strain) is not available from Python: a tear moves the arrays the positions and velocities "
    "views point into";

/// A scene as Python holds it: a SceneDesc, checked, its cloth resolved.
struct PyScene {
    SceneDesc desc;    ///< what a Simulation is built from
    std::string note;  ///< which default cloth it took ("" when its keys name one)
};

/// A simulation as Python holds it: the Simulation, the scene it runs, what its report needs
/// (the frames' times), its exports, and the lock that keeps two Python threads from using
/// it at once (the GIL is released while it steps).
struct PySimulation {
    std::unique_ptr<Simulation> sim;       ///< the cloth and its solver
    SceneDesc scene;                       ///< as built; params, mode and threshold as now
    std::string note;                      ///< why this backend (create_simulation's note)
    std::vector<double> frame_ms;          ///< solver time of every frame stepped since the start or reset
    std::vector<double> wall_ms;           ///< ... and the wall time of each whole frame (exports included)
    bool interrupted = false;              ///< the last step() stopped on Ctrl-C
    ExportSpec obj_spec, usd_spec;         ///< what export_obj / export_usd asked for
    std::unique_ptr<FrameExporter> obj_out, usd_out;  ///< open exports (none: not exporting)
    std::mutex busy;                       ///< held by whoever uses `sim`
    /// Finishes the open exports (the USD stage is usable without finish_exports()).
    ~PySimulation();
};

/// The Python-visible lock on a simulation: raises RuntimeError when another thread holds it.
class Busy {
public:
    /// Takes the lock or raises.
    explicit Busy(PySimulation& s);
    /// Releases it.
    ~Busy() { lock_.unlock(); }
    /// Not copyable.
    Busy(const Busy&) = delete;
    /// Not copyable.
    Busy& operator=(const Busy&) = delete;

private:
    std::unique_lock<std::mutex> lock_;
};

/// The exception a non-finite step raises (drape.SimulationError, a RuntimeError).
struct SimulationError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// A Python value as JSON: dicts (str keys), lists, tuples, numbers, bools, strings, None and
/// anything with tolist() (NumPy arrays and scalars). Dotted keys at the top ("cloth.grid")
/// are taken apart into groups. Raises ValueError naming the key for anything else, a key
/// given twice (dotted and nested) or nesting deeper than a scene file may be.
nlohmann::json to_json(nb::handle value);
/// A JSON document as Python values (dicts, lists, floats, ints, bools, str, None).
nb::object from_json(const nlohmann::json& doc);
/// A scene as its scene file's dict (mesh paths absolute).
nb::object scene_dict(const SceneDesc& scene);
/// The scene a simulation runs now: as built, with its parameters, mode and hybrid threshold
/// as they are now.
SceneDesc running_scene(const PySimulation& s);
/// Raises ValueError with the message when `r` failed.
template <class T>
T& value_or_raise(Result<T>& r) {
    if (!r) throw nb::value_error(r.error().c_str());
    return r.value();
}
/// Raises ValueError with the message when `s` failed.
inline void raise_if(const Status& s) {
    if (!s.ok()) throw nb::value_error(s.error.c_str());
}

/// The Scene class (py_scene.cpp).
void bind_scene(nb::module_& m);
/// The Simulation class (py_simulation.cpp), its state views (py_state.cpp) and live
/// parameters (py_params.cpp).
void bind_simulation(nb::module_& m);
/// The state views and device arrays of Simulation (py_state.cpp).
void bind_state(nb::module_& m, nb::class_<PySimulation>& cls);
/// set_params and the running scene of Simulation (py_params.cpp).
void bind_params(nb::module_& m, nb::class_<PySimulation>& cls);
/// render() and write_image() (py_render.cpp; without the viewer they raise).
void bind_render(nb::module_& m);

}  // namespace drape::py
