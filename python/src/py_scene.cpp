// drape.Scene: a scene as the scene files describe it, built from their keys (dicts, keyword
// arguments, files) by the scene-file reader itself.
#include <nanobind/stl/filesystem.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include "drape/scene_file.h"
#include "py_common.h"

namespace drape::py {

namespace {

// Scene(**keys) and Scene.from_dict: read as a scene file given alone is.
PyScene scene_from_dict(nb::handle d) {
    const nlohmann::json doc = to_json(d);
    PyScene s;
    Result<SceneDesc> desc = scene_from_json_defaulted(doc, &s.note);
    s.desc = value_or_raise(desc);
    return s;
}

std::string scene_text(const PyScene& s) { return write_scene_file(s.desc); }

// The value at a dotted key of the scene's dict ("solve.mode").
nb::object item(const PyScene& s, const std::string& key) {
    const nlohmann::json doc = nlohmann::json::parse(scene_text(s));  // NOLINT: one pass, no Python dict
    const nlohmann::json* at = &doc;
    size_t start = 0;
    while (true) {
        const size_t dot = key.find('.', start);
        const std::string part = key.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
        if (!at->is_object() || !at->contains(part)) throw nb::key_error(key.c_str());
        at = &(*at)[part];
        if (dot == std::string::npos) break;
        start = dot + 1;
    }
    return from_json(*at);
}

constexpr const char* kSceneDoc = R"(A cloth scene: the cloth (a grid or an OBJ mesh), its pins and start, the sphere, the ground,
colliders, contacts, time step and how it is solved.

Its keys are the scene files' (README, "Taking results away"), given as groups or dotted::

    drape.Scene(cloth={"grid": [60, 40], "spacing": 0.025, "pins": "corners"}, sphere={"on": False})
    drape.Scene(**{"cloth.grid": [60, 40], "solve.mode": "jacobi"})

A key left out keeps its default; a scene that names no cloth gets the commands' default one
(the lecture's 500x500 grid of 1 cm where CUDA is usable, else a 100x100 grid of 5 cm cells;
``note`` says which). Every value is checked as in a scene file: an unknown key or a bad
value raises ValueError with the scene file's one-line message. Mesh paths are relative to
the working directory (Scene.load: to the file's folder).)";

}  // namespace

// In the file's key order (ordered_json), as a scene file lists them.
nb::object scene_dict(const SceneDesc& scene) {
    return nb::module_::import_("json").attr("loads")(nlohmann::ordered_json::parse(write_scene_file(scene)).dump());
}

void bind_scene(nb::module_& m) {
    nb::class_<PyScene>(m, "Scene", kSceneDoc)
        .def("__init__", [](PyScene* self, nb::kwargs keys) { new (self) PyScene(scene_from_dict(keys)); },
             "Builds a scene from scene-file keys (groups such as ``cloth={...}`` or dotted\n"
             "names such as ``**{\"cloth.grid\": [10, 10]}``). Raises ValueError for bad keys or values.")
        .def_static("from_dict", [](nb::dict d) { return scene_from_dict(d); }, nb::arg("d"),
                    "A scene from a dict shaped like a scene file (what to_dict() returns, or a\n"
                    "report's ``scene_file``); dotted top-level keys are taken apart. Raises ValueError.")
        .def_static(
            "load",
            [](const std::filesystem::path& path) {
                PyScene s;
                Result<SceneDesc> desc = load_scene_file_defaulted(path.string(), &s.note);
                s.desc = value_or_raise(desc);
                return s;
            },
            nb::arg("path"),
            "Reads a scene file (JSON, comments allowed) as ``drape run --scene PATH`` does; its mesh\n"
            "paths are relative to its folder. Raises ValueError with the file's one-line message.")
        .def(
            "to_dict", [](const PyScene& s) { return nb::borrow<nb::dict>(scene_dict(s.desc)); },
            "Every key of the scene as a scene file's dict (mesh paths absolute): Scene.from_dict of\n"
            "it gives the same scene, bit for bit.")
        .def(
            "save",
            [](const PyScene& s, const std::filesystem::path& path) {
                Status st = save_scene_file(path.string(), s.desc);
                if (!st.ok()) {
                    PyErr_SetString(PyExc_OSError, st.error.c_str());
                    throw nb::python_error();
                }
            },
            nb::arg("path"),
            "Writes the scene file (every key; mesh paths relative to its folder), atomically.\n"
            "Raises OSError when it cannot be written.")
        .def(
            "replace",
            [](const PyScene& s, nb::kwargs keys) {
                PyScene out;
                Result<SceneDesc> desc = scene_from_json(to_json(keys), s.desc);
                out.desc = value_or_raise(desc);
                return out;
            },
            "A copy with the given keys changed (groups or dotted names, as Scene()). Raises ValueError.")
        .def("__getitem__", &item, nb::arg("key"),
             "The value of one dotted key, e.g. ``scene[\"solve.mode\"]`` (KeyError when there is none).")
        .def_prop_ro("note", [](const PyScene& s) { return s.note; },
                     "Which default cloth the scene took when its keys name none (else \"\").")
        .def("__eq__", [](const PyScene& a, const PyScene& b) { return scene_text(a) == scene_text(b); })
        .def("__getstate__", [](const PyScene& s) { return scene_dict(s.desc); })
        .def("__setstate__", [](PyScene& s, nb::dict d) { new (&s) PyScene(scene_from_dict(d)); })
        .def("__repr__", [](const PyScene& s) {
            return "drape.Scene.from_dict(" + nlohmann::ordered_json::parse(scene_text(s)).dump() + ")";
        });
    m.def("scene_keys", &scene_file_keys, "Every key a scene (file) may hold, dotted, in file order.");
}

}  // namespace drape::py
