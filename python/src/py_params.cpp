// A running simulation's scene and its live keys: the parameters, the solve mode and the
// colliders change between steps as the viewer's panels change them, through the scene-file
// reader (the same checks and messages); the cloth and the backend are fixed.
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include "drape/scene_file.h"
#include "py_common.h"

namespace drape::py {

SceneDesc running_scene(const PySimulation& s) {
    SceneDesc d = s.scene;
    d.params = s.sim->params();
    d.solve.mode = s.sim->mode();
    d.solve.hybrid_fraction = s.sim->hybrid_fraction();
    d.solve.tile_size = s.sim->tile_size();
    return d;
}

namespace {

bool live(const std::string& key) { return key.rfind("cloth.", 0) != 0 && key != "solve.backend"; }

std::vector<std::string> live_keys() {
    std::vector<std::string> out;
    for (const std::string& k : scene_file_keys())
        if (live(k)) out.push_back(k);
    return out;
}

// Mesh colliders that name a file another collider already read take its mesh (no second read).
void reuse_meshes(const std::vector<Collider>& had, std::vector<Collider>& next) {
    for (Collider& c : next) {
        if (c.type != ColliderType::Mesh || c.mesh) continue;
        for (const Collider& h : had)
            if (h.type == ColliderType::Mesh && h.mesh && h.mesh_file == c.mesh_file && h.mesh_scale == c.mesh_scale)
                c.mesh = h.mesh;
    }
}

// Applies scene-file keys to the running simulation; nothing changes on an error.
void set_live(PySimulation& s, nb::handle keys) {
    const nlohmann::json doc = to_json(keys);
    std::vector<std::string> warnings;
    {
        Busy busy(s);
        const SceneDesc running = running_scene(s);
        std::vector<std::string> set;
        Result<SceneDesc> next = scene_from_json(doc, running, &set);
        SceneDesc n = value_or_raise(next);
        for (const std::string& k : set)
            if (!live(k))
                throw nb::value_error((k + " cannot change on a running simulation (build a new Simulation for it)").c_str());
        if (n.params.tear_strain > 0.0f) throw nb::value_error(kNoTearing);
        reuse_meshes(running.params.colliders, n.params.colliders);
        raise_if(load_colliders(n, &warnings));
        raise_if(s.sim->set_params(n.params));
        if (n.solve.mode != running.solve.mode) s.sim->set_mode(n.solve.mode);
        if (n.solve.hybrid_fraction != running.solve.hybrid_fraction) s.sim->set_hybrid_fraction(n.solve.hybrid_fraction);
        if (n.solve.tile_size != running.solve.tile_size) s.sim->set_tile_size(n.solve.tile_size);
    }
    for (const std::string& w : warnings)
        if (PyErr_WarnEx(PyExc_UserWarning, w.c_str(), 2) != 0) throw nb::python_error();
}

nb::list colliders(PySimulation& s) { return nb::borrow<nb::list>(scene_dict(running_scene(s))["colliders"]); }

void set_colliders(PySimulation& s, nb::handle list) {
    nb::dict keys;
    keys["colliders"] = list;
    set_live(s, keys);
}

size_t checked(const nb::list& cols, long long index) {
    if (index < 0 || index >= static_cast<long long>(nb::len(cols)))
        throw nb::index_error(("collider " + std::to_string(index) + " is out of range (there are " +
                               std::to_string(nb::len(cols)) + ")").c_str());
    return static_cast<size_t>(index);
}

// The running scene and its live keys.
void bind_scene_keys(nb::class_<PySimulation>& cls) {
    cls.def_prop_ro(
           "scene",
           [](PySimulation& s) {
               PyScene out;
               out.desc = running_scene(s);
               return out;
           },
           "The scene running now: as built, with the parameters, mode and colliders as they are now.")
        .def(
            "set", [](PySimulation& s, nb::kwargs keys) { set_live(s, keys); },
            "Changes live scene keys between steps, as the viewer's panels do (groups or dotted names,\n"
            "e.g. ``sim.set(**{\"compliance.stretch\": 1e-6})``, ``sim.set(gravity=[0, -5, 0])``): the\n"
            "parameters, solve.mode, solve.hybrid_fraction, solve.tile_size, contacts and colliders; the state is kept.\n"
            "ValueError with the scene file's message for a bad key or value, or for cloth.* and\n"
            "solve.backend; nothing changes then.")
        .def_prop_ro(
            "params", [](nb::handle self) { return nb::module_::import_("drape").attr("Params")(self); },
            nb::for_getter(nb::sig("def params(self, /) -> drape.Params")),
            "The live keys as a dict-like view: ``sim.params[\"compliance.stretch\"] = 1e-6``;\n"
            "``sim.params.update({...})`` changes several at once (see set()).")
        .def(
            "set_mode",
            [](PySimulation& s, const std::string& mode) {
                nb::dict keys;
                keys["solve.mode"] = mode;
                set_live(s, keys);
            },
            nb::arg("mode"), "Switches the solve mode (jacobi, coloring, hybrid, seed, tiled, or auto: the backend's); the state is kept.");
}

// The colliders as the scene file's list, and its edits.
void bind_colliders(nb::class_<PySimulation>& cls) {
    cls.def_prop_ro("colliders", &colliders, "The colliders now, as the scene file's list of dicts (a copy).")
        .def(
            "add_collider",
            [](PySimulation& s, nb::kwargs fields) {
                nb::list cols = colliders(s);
                cols.append(fields);
                set_colliders(s, cols);
                return nb::len(cols) - 1;
            },
            "Adds a collider given as the scene file's fields, e.g. ``add_collider(type=\"box\",\n"
            "center=[0, 0.5, 0], half_extents=[0.3, 0.5, 0.3])`` (a mesh: ``type=\"mesh\", file=...``);\n"
            "returns its index. ValueError with the scene file's message.")
        .def(
            "move_collider",
            [](PySimulation& s, long long index, nb::kwargs fields) {
                nb::list cols = colliders(s);
                nb::borrow<nb::dict>(cols[checked(cols, index)]).attr("update")(fields);
                set_colliders(s, cols);
            },
            nb::arg("index"), nb::arg("fields"),
            "Changes fields of collider `index` (center, rotation, a, b, radius, half_extents, scale,\n"
            "as its type has), e.g. ``move_collider(0, center=[0.2, 0.5, 0])``. IndexError, ValueError.")
        .def(
            "remove_collider",
            [](PySimulation& s, long long index) {
                nb::list cols = colliders(s);
                nb::del(cols[checked(cols, index)]);
                set_colliders(s, cols);
            },
            nb::arg("index"), "Removes collider `index` (IndexError out of range).");
}

}  // namespace

void bind_params(nb::module_& m, nb::class_<PySimulation>& cls) {
    m.def("live_keys", &live_keys,
          "The scene keys a running Simulation changes (Simulation.set, Simulation.params): all but\n"
          "cloth.* and solve.backend.");
    bind_scene_keys(cls);
    bind_colliders(cls);
}

}  // namespace drape::py
