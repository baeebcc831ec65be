// Python values to scene-file JSON and back. A dict given to Scene is read by the scene-file
// reader itself (scene_from_json), so its keys, checks and messages are the files'.
#include <limits>
#include <string>

#include "drape/printable.h"
#include "drape/scene_file.h"
#include "py_common.h"

namespace drape::py {

namespace {

[[noreturn]] void fail(const std::string& message) { throw nb::value_error(message.c_str()); }

std::string py_type_name(nb::handle v) { return nb::cast<std::string>(nb::str(v.type().attr("__name__"))); }

std::string key_text(nb::handle key, const std::string& where) {
    if (!PyUnicode_Check(key.ptr())) fail((where.empty() ? std::string("a") : where + ": a") + " key must be a string, not " + py_type_name(key));
    Py_ssize_t size = 0;
    const char* utf8 = PyUnicode_AsUTF8AndSize(key.ptr(), &size);
    if (!utf8) {
        PyErr_Clear();
        fail("a key is not valid text (UTF-8)");
    }
    return std::string(utf8, static_cast<size_t>(size));
}

nlohmann::json convert(nb::handle v, const std::string& where, int depth);

nlohmann::json convert_number(nb::handle v) {
    if (PyFloat_Check(v.ptr())) return PyFloat_AsDouble(v.ptr());
    int overflow = 0;
    const long long i = PyLong_AsLongLongAndOverflow(v.ptr(), &overflow);
    if (overflow == 0 && !(i == -1 && PyErr_Occurred())) return i;
    PyErr_Clear();  // a huge whole number: as a double (infinite past its range), out of every key's range
    const double d = PyLong_AsDouble(v.ptr());
    if (!(d == -1.0 && PyErr_Occurred())) return d;
    PyErr_Clear();
    return overflow < 0 ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
}

nlohmann::json convert(nb::handle v, const std::string& where, int depth) {
    if (depth > kMaxSceneFileNesting)
        fail("nested deeper than " + std::to_string(kMaxSceneFileNesting) +
             " levels (a scene file has 4: the file, a group or the colliders, a collider, an array)");
    if (v.is_none()) return nullptr;
    if (PyBool_Check(v.ptr())) return v.ptr() == Py_True;
    if (PyLong_Check(v.ptr()) || PyFloat_Check(v.ptr())) return convert_number(v);
    if (PyUnicode_Check(v.ptr())) {
        Py_ssize_t size = 0;
        const char* utf8 = PyUnicode_AsUTF8AndSize(v.ptr(), &size);
        if (!utf8) {
            PyErr_Clear();
            fail(where + ": not valid text (UTF-8)");
        }
        return std::string(utf8, static_cast<size_t>(size));
    }
    if (PyDict_Check(v.ptr())) {
        nlohmann::json obj = nlohmann::json::object();
        for (auto [key, value] : nb::borrow<nb::dict>(v)) {
            const std::string k = key_text(key, where);
            obj[k] = convert(value, where.empty() ? k : where + "." + k, depth + 1);
        }
        return obj;
    }
    if (PyList_Check(v.ptr()) || PyTuple_Check(v.ptr())) {
        nlohmann::json arr = nlohmann::json::array();
        for (nb::handle item : v) arr.push_back(convert(item, where, depth + 1));
        return arr;
    }
    if (nb::hasattr(v, "tolist")) return convert(v.attr("tolist")(), where, depth);  // NumPy
    fail((where.empty() ? std::string("a scene") : where) + ": a " + py_type_name(v) +
         " is not a scene value (numbers, strings, true / false, lists and dicts)");
}

// Puts `value` at the dotted `key` ("cloth.grid": {"cloth": {"grid": ...}}) of `doc`, refusing
// a key given twice.
void place(nlohmann::json& doc, const std::string& key, nlohmann::json value) {
    nlohmann::json* at = &doc;
    size_t start = 0;
    for (size_t dot = key.find('.'); dot != std::string::npos; dot = key.find('.', start)) {
        at = &(*at)[key.substr(start, dot - start)];
        if (at->is_null()) *at = nlohmann::json::object();
        if (!at->is_object()) fail("key " + drape::quoted(key, 64) + " appears twice");
        start = dot + 1;
    }
    const std::string leaf = key.substr(start);
    if (at->contains(leaf)) {
        if (!(*at)[leaf].is_object() || !value.is_object()) fail("key " + drape::quoted(key, 64) + " appears twice");
        for (auto it = value.begin(); it != value.end(); ++it) place((*at)[leaf], it.key(), it.value());
        return;
    }
    (*at)[leaf] = std::move(value);
}

}  // namespace

nlohmann::json to_json(nb::handle value) {
    if (!PyDict_Check(value.ptr())) fail("a scene is a dict of scene-file keys, not a " + py_type_name(value));
    nlohmann::json doc = nlohmann::json::object();
    for (auto [key, item] : nb::borrow<nb::dict>(value)) {
        const std::string k = key_text(key, "");
        place(doc, k, convert(item, k, 1));
    }
    return doc;
}

nb::object from_json(const nlohmann::json& doc) {
    return nb::module_::import_("json").attr("loads")(doc.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
}

}  // namespace drape::py
