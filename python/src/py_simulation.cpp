// drape.Simulation: a scene's cloth and solver, stepped from Python (the GIL released while
// it steps), with the viewer's actions as calls and `drape run --json`'s report.
#include <nanobind/stl/optional.h>
#include <nanobind/stl/pair.h>
#include <nanobind/stl/filesystem.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include "drape/metrics.h"
#include "drape/report.h"
#include "drape/scene_file.h"
#include "drape/tunables.h"
#include "py_common.h"

namespace drape::py {

Busy::Busy(PySimulation& s) : lock_(s.busy, std::try_to_lock) {
    if (!lock_.owns_lock()) throw std::runtime_error("the simulation is in use by another thread");
}

namespace {

// The scene with the Simulation's overrides, checked as a scene file's keys are.
SceneDesc with_overrides(const PyScene& scene, const std::optional<std::string>& backend,
                         const std::optional<std::string>& mode, std::optional<int> threads) {
    SceneDesc s = scene.desc;
    nlohmann::json solve = nlohmann::json::object();
    if (backend) solve["backend"] = *backend;
    if (mode) solve["mode"] = *mode;
    if (!solve.empty()) {
        Result<SceneDesc> r = scene_from_json({{"solve", solve}}, s);
        s = value_or_raise(r);
    }
    if (threads) {
        s.solve.options.threads = *threads;
        const std::string why = validate_scene(s);
        if (!why.empty()) throw nb::value_error(why.c_str());
    }
    return s;
}

void warn(const std::vector<std::string>& warnings) {
    for (const std::string& w : warnings)
        if (PyErr_WarnEx(PyExc_UserWarning, w.c_str(), 2) != 0) throw nb::python_error();
}

void init(PySimulation* self, const PyScene& scene, const std::optional<std::string>& backend,
          const std::optional<std::string>& mode, std::optional<int> threads) {
    SceneDesc s = with_overrides(scene, backend, mode, threads);
    if (s.params.tear_strain > 0.0f) throw nb::value_error(kNoTearing);
    std::vector<std::string> warnings;
    std::string error, note;
    std::unique_ptr<Simulation> sim;
    {
        nb::gil_scoped_release release;  // a large cloth takes a while to color and load
        Result<ClothModel> cloth = build_cloth(s, &warnings);
        Status colliders = cloth ? load_colliders(s, &warnings) : Status::failure(cloth.error());
        if (colliders.ok()) {
            Result<std::unique_ptr<Simulation>> made = create_simulation(s, cloth.take(), &note);
            if (made) sim = made.take();
            else error = made.error();
        } else {
            error = colliders.error;
        }
    }
    if (!sim) throw nb::value_error(error.c_str());
    warn(warnings);
    new (self) PySimulation();
    self->sim = std::move(sim);
    self->scene = s;
    self->note = note;
}

// Writes the frame to the open exports that want it.
Status export_frame(PySimulation& s, const Simulation& sim) {
    for (FrameExporter* e : {s.obj_out.get(), s.usd_out.get()}) {
        if (!e || !e->wants(sim.frame())) continue;
        Status st = e->write(sim.frame(), sim.positions());
        if (!st.ok()) return st;
    }
    return Status::success();
}

void step(PySimulation& s, int frames) {
    if (frames < 0) throw nb::value_error("frames must be >= 0");
    if (frames > kMaxFrames) throw nb::value_error(("frames must be at most " + std::to_string(kMaxFrames)).c_str());
    Busy busy(s);
    std::vector<double> ms, wall;
    bool stopped = false;
    FrameHooks hooks;
    if (s.obj_out || s.usd_out) hooks.after_frame = [&s](const Simulation& sim) { return export_frame(s, sim); };
    hooks.stop = [&stopped] {  // Ctrl-C: stop after this frame, raise KeyboardInterrupt
        nb::gil_scoped_acquire gil;
        stopped = PyErr_CheckSignals() != 0;
        return stopped;
    };
    Status st;
    {
        nb::gil_scoped_release release;
        st = run_frames(*s.sim, frames, ms, hooks, &wall);
    }
    s.frame_ms.insert(s.frame_ms.end(), ms.begin(), ms.end());
    s.wall_ms.insert(s.wall_ms.end(), wall.begin(), wall.end());
    s.interrupted = stopped;
    if (stopped) throw nb::python_error();
    if (!st.ok()) throw SimulationError(st.error);
}

// Closes the exports (the USD stage completed); the first failure is raised.
void finish_exports(PySimulation& s) {
    Status first;
    for (std::unique_ptr<FrameExporter>* e : {&s.obj_out, &s.usd_out}) {
        if (!*e) continue;
        Status st = (*e)->finish();
        if (first.ok()) first = st;
        e->reset();
    }
    if (!first.ok()) {
        PyErr_SetString(PyExc_OSError, first.error.c_str());
        throw nb::python_error();
    }
}

void start_export(PySimulation& s, std::unique_ptr<FrameExporter>& slot, ExportSpec& kept, const ExportSpec& spec) {
    raise_if(check_export(spec));
    Busy busy(s);
    if (slot) {
        Status st = slot->finish();
        slot.reset();
        raise_if(st);
    }
    Result<std::unique_ptr<FrameExporter>> opened = FrameExporter::open(spec, s.sim->model(), s.sim->params());
    slot = std::move(value_or_raise(opened));
    kept = spec;
}

nb::dict export_entry(const ExportSpec& spec, const FrameExporter& e) {
    nb::dict x;
    x["every"] = spec.every;
    x["frames"] = e.frames_written();
    x["first_frame"] = e.first_frame();
    x["last_frame"] = e.last_frame();
    if (!spec.obj_dir.empty()) x["obj_dir"] = spec.obj_dir;
    if (!spec.usd_path.empty()) x["usd"] = spec.usd_path;
    return x;
}

nb::dict report(PySimulation& s) {
    Busy busy(s);
    const nlohmann::json r = run_report(*s.sim, s.frame_ms, s.wall_ms, s.note, running_scene(s), s.sim->frame(),
                                         s.interrupted);
    nb::dict out = nb::borrow<nb::dict>(from_json(r));
    nb::list exports;
    if (s.obj_out) exports.append(export_entry(s.obj_spec, *s.obj_out));
    if (s.usd_out) exports.append(export_entry(s.usd_spec, *s.usd_out));
    if (nb::len(exports) > 0) out["exports"] = exports;
    return out;
}

// Particle indices from an int or a sequence of ints (NumPy arrays included), checked.
std::vector<int> indices(const PySimulation& s, nb::handle which) {
    std::vector<int> out;
    const long long n = s.sim->model().num_particles();
    auto add = [&](nb::handle h) {
        nb::object index = nb::steal(PyNumber_Index(h.ptr()));  // ints, NumPy integers; not floats
        if (!index.is_valid()) throw nb::python_error();
        const long long i = PyLong_AsLongLong(index.ptr());
        if (i == -1 && PyErr_Occurred()) throw nb::python_error();
        if (i < 0 || i >= n)
            throw nb::index_error(("particle " + std::to_string(i) + " is out of range (the cloth has " +
                                   std::to_string(n) + " particles)").c_str());
        out.push_back(static_cast<int>(i));
    };
    nb::object items = nb::steal(PyLong_Check(which.ptr()) ? nullptr : PyObject_GetIter(which.ptr()));
    if (!items.is_valid()) {  // one index (an int, a NumPy integer or 0-d array)
        PyErr_Clear();
        add(which);
    } else {
        for (nb::handle h = nb::steal(PyIter_Next(items.ptr())).release(); h; h = PyIter_Next(items.ptr())) {
            nb::object item = nb::steal(h);
            add(item);
        }
        if (PyErr_Occurred()) throw nb::python_error();
    }
    return out;
}

Vec3 vec3(nb::handle v, const char* what) {
    std::vector<float> c;
    for (nb::handle h : v) {
        const double d = PyFloat_AsDouble(h.ptr());
        if (d == -1.0 && PyErr_Occurred()) {
            PyErr_Clear();
            c.clear();
            break;
        }
        c.push_back(static_cast<float>(d));
    }
    if (c.size() != 3 || !std::isfinite(c[0]) || !std::isfinite(c[1]) || !std::isfinite(c[2]))
        throw nb::value_error((std::string(what) + " must be 3 finite numbers (x, y, z) in m").c_str());
    return Vec3{c[0], c[1], c[2]};
}

constexpr const char* kSimulationDoc = R"(A cloth simulation: the scene's cloth on one solver backend.

``Simulation(scene, backend=None, mode=None, threads=None)`` builds the scene's cloth (reading
its meshes) and starts the backend: ``backend`` and ``mode`` override the scene's
``solve.backend`` ("auto": cuda where usable, else omp) and ``solve.mode`` (jacobi, coloring,
hybrid, seed, tiled; "auto", the default: tiled on cuda, hybrid on the CPU); ``threads`` is the
omp thread count (None or 0: automatic). Bad values raise ValueError with the CLI's message, a
cloth too large for memory MemoryError.

``step(frames)`` releases the GIL; the same object must not be used from two threads at once
(a second thread gets RuntimeError). Results are bitwise those of ``drape run`` for the same
scene and backend.)";

}  // namespace

PySimulation::~PySimulation() {
    for (std::unique_ptr<FrameExporter>* e : {&obj_out, &usd_out})
        if (*e) (*e)->finish();  // what was stepped stays readable, even without finish_exports()
}

namespace {

// Making, stepping and reading the simulation.
void bind_stepping(nb::class_<PySimulation>& cls) {
    cls.def("__init__", &init, nb::arg("scene"), nb::arg("backend") = nb::none(), nb::arg("mode") = nb::none(),
            nb::arg("threads") = nb::none(), "Builds the scene's cloth and starts the solver (see the class).")
        .def("step", &step, nb::arg("frames") = 1,
             "Advances `frames` frames (each: the scene's substeps, then the normals), writing the\n"
             "exports' frames as they come. A frame that turns the state non-finite is undone and\n"
             "raises SimulationError naming it; Ctrl-C stops after the current frame\n"
             "(KeyboardInterrupt, the frames done are kept).")
        .def(
            "reset",
            [](PySimulation& s) {
                finish_exports(s);
                Busy busy(s);
                s.sim->reset();
                s.frame_ms.clear();
                s.wall_ms.clear();
                s.interrupted = false;
            },
            "Back to the start: start positions, zero velocity, the scene's pins, no drag; the\n"
            "exports are finished (frame numbers start again). Views stay valid.")
        .def("report", &report,
             "The report ``drape run --json`` prints for the frames stepped since the start or reset\n"
             "(backend, sizes, passes, ms_per_frame median, wall_ms_per_frame mean, stretch errors,\n"
             "state_hash, scene_file ...), as a dict; ``exports`` lists the open exports.")
        .def(
            "stretch_error",
            [](PySimulation& s) {
                Busy busy(s);
                const StretchError e = stretch_error(s.sim->model(), s.sim->positions());
                return std::make_pair(e.mean, e.max);
            },
            "(mean, max) relative stretch error |l - l0| / l0 over the stretch constraints, now.")
        .def_prop_ro("frame", [](PySimulation& s) { return s.sim->frame(); }, "Frames stepped since the start or reset.")
        .def_prop_ro("backend", [](PySimulation& s) { return s.sim->solver().info().name; },
                     "The backend running: \"serial\", \"omp\" or \"cuda\".")
        .def_prop_ro("device", [](PySimulation& s) { return s.sim->solver().info().device; }, "CPU model or GPU name.")
        .def_prop_ro("note", [](PySimulation& s) { return s.note; },
                     "Why the backend is the one it is (\"\" when named), e.g. no CUDA device.")
        .def_prop_ro("num_particles", [](PySimulation& s) { return s.sim->model().num_particles(); }, "Particles.")
        .def_prop_ro("num_constraints", [](PySimulation& s) { return s.sim->model().num_constraints(); },
                     "Distance constraints (stretch, shear, bending).");
}

// Pins and the drag, as the viewer's mouse gives them.
void bind_interaction(nb::class_<PySimulation>& cls) {
    cls.def(
            "pin",
            [](PySimulation& s, nb::handle which) {
                const std::vector<int> idx = indices(s, which);
                Busy busy(s);
                s.sim->set_pinned(idx, true);
            },
            nb::arg("indices"), nb::sig("def pin(self, indices: int | collections.abc.Iterable[int]) -> None"),
            "Pins particles (an index or a sequence of them): they stay where they are, velocity 0.\n"
            "IndexError for an index out of range.")
        .def(
            "unpin",
            [](PySimulation& s, nb::handle which) {
                const std::vector<int> idx = indices(s, which);
                Busy busy(s);
                s.sim->set_pinned(idx, false);
            },
            nb::arg("indices"), nb::sig("def unpin(self, indices: int | collections.abc.Iterable[int]) -> None"),
            "Gives pinned particles their mass back (velocity 0). IndexError out of range.")
        .def(
            "grab",
            [](PySimulation& s, long long particle) {
                const std::vector<int> idx = indices(s, nb::int_(particle));
                Busy busy(s);
                s.sim->grab_particle(idx[0]);
            },
            nb::arg("particle"),
            "Holds one particle where it is, as the viewer's mouse drag does; drag() moves it,\n"
            "release() lets go. One particle at a time (grabbing another releases the first).")
        .def(
            "drag",
            [](PySimulation& s, nb::handle target) {
                const Vec3 t = vec3(target, "the drag target");
                Busy busy(s);
                if (s.sim->grabbed() < 0) throw std::runtime_error("nothing is grabbed: call grab(particle) first");
                s.sim->drag_to(t);
            },
            nb::arg("target"), nb::sig("def drag(self, target: collections.abc.Sequence[float]) -> None"),
            "Moves the grabbed particle to `target` (x, y, z in m), bounded to the scene as the\n"
            "viewer bounds a drag (outside the sphere, above the ground); it is held there each frame.")
        .def(
            "release",
            [](PySimulation& s) {
                Busy busy(s);
                s.sim->release();
            },
            "Lets the grabbed particle go (its mass back, velocity 0).")
        .def_prop_ro(
            "grabbed", [](PySimulation& s) -> std::optional<int> {
                const int g = s.sim->grabbed();
                return g < 0 ? std::nullopt : std::optional<int>(g);
            },
            "The grabbed particle, or None.");
}

// The exports of the frames stepped from now on, and the ``with`` block that finishes them.
void bind_exports(nb::class_<PySimulation>& cls) {
    cls.def(
            "export_obj",
            [](PySimulation& s, const std::filesystem::path& dir, int every) {
                ExportSpec spec;
                spec.obj_dir = dir.string();
                spec.every = every;
                start_export(s, s.obj_out, s.obj_spec, spec);
            },
            nb::arg("dir"), nb::arg("every") = 1,
            "Writes the frames stepped from now on, every `every`-th (frames K, 2K, ...), as\n"
            "DIR/cloth_NNNN.obj (positions, normals, triangles), as ``drape run --export-obj``.")
        .def(
            "export_usd",
            [](PySimulation& s, const std::filesystem::path& path, int every) {
                ExportSpec spec;
                spec.usd_path = path.string();
                spec.every = every;
                start_export(s, s.usd_out, s.usd_spec, spec);
            },
            nb::arg("path"), nb::arg("every") = 1,
            "Writes the frames stepped from now on, every `every`-th, into one USD stage (.usda), as\n"
            "``drape run --export-usd``. The stage is complete after finish_exports() (or reset(),\n"
            "the end of a ``with`` block, or the simulation's deletion).")
        .def("finish_exports", &finish_exports, "Completes and closes the exports (OSError when a file fails).")
        .def(
            "__enter__", [](nb::handle self) { return nb::borrow(self); },
            nb::sig("def __enter__(self, /) -> Simulation"), "The simulation itself (``with`` finishes its exports).")
        .def(
            "__exit__", [](PySimulation& s, nb::handle, nb::handle, nb::handle) { finish_exports(s); },
            nb::arg("exc_type").none(), nb::arg("exc").none(), nb::arg("tb").none(), "Finishes the exports.");
}

}  // namespace

void bind_simulation(nb::module_& m) {
    nb::exception<SimulationError>(m, "SimulationError", PyExc_RuntimeError);
    nb::class_<PySimulation> cls(m, "Simulation", kSimulationDoc);
    bind_stepping(cls);
    bind_interaction(cls);
    bind_exports(cls);
    bind_state(m, cls);
    bind_params(m, cls);
    m.def("backends", &available_backends, "The backends that can run here now (cuda only with a usable GPU).");
    m.def(
        "auto_backend", [] { return auto_backend(); }, "What backend=\"auto\" picks here: \"cuda\" where usable, else \"omp\".");
}

}  // namespace drape::py
