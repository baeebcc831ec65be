// Simulation's state as arrays: NumPy views of a CPU backend's own arrays (no copy; writes
// are seen by the next step), copies from a GPU backend, and the GPU's device buffers through
// DLPack and __cuda_array_interface__ (no copy).
#include <cmath>
#include <cstring>

#include <nanobind/ndarray.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/tuple.h>

#include "py_common.h"

namespace drape::py {

namespace {

using namespace nb::literals;

enum class Which { Positions, Velocities, Normals };

const char* name(Which w) { return w == Which::Positions ? "positions" : w == Which::Velocities ? "velocities" : "normals"; }

// A read-only NumPy array holding its own copy.
nb::object owned_copy(std::vector<Vec3> data) {
    auto* held = new std::vector<Vec3>(std::move(data));
    nb::capsule owner(held, [](void* p) noexcept { delete static_cast<std::vector<Vec3>*>(p); });
    const size_t shape[2] = {held->size(), 3};
    return nb::cast(nb::ndarray<nb::numpy, const float>(held->data(), 2, shape, owner));
}

// positions / velocities / normals: a view on CPU backends, a read-only copy on the GPU.
nb::object state_array(nb::handle self, Which w) {
    PySimulation& s = nb::cast<PySimulation&>(self);
    Busy busy(s);
    Solver& solver = s.sim->solver();
    const HostArrays a = solver.host_arrays();
    if (a.x) {
        const size_t shape[2] = {static_cast<size_t>(a.n), 3};
        if (w == Which::Normals)
            return nb::cast(nb::ndarray<nb::numpy, const float>(&a.normals->x, 2, shape, self));
        Vec3* data = w == Which::Positions ? a.x : a.v;
        return nb::cast(nb::ndarray<nb::numpy, float>(&data->x, 2, shape, self));
    }
    std::vector<Vec3> copy;
    if (w == Which::Normals) solver.get_normals(copy);
    else copy = w == Which::Positions ? solver.get_state().x : solver.get_state().v;
    return owned_copy(std::move(copy));
}

// sim.positions = ... / sim.velocities = ...: an (N, 3) array of finite numbers.
void set_state_array(PySimulation& s, nb::handle value, Which w) {
    nb::object arr = nb::module_::import_("numpy").attr("ascontiguousarray")(value, "dtype"_a = "float32");
    const long long n = s.sim->model().num_particles();
    const std::string what = name(w);
    nb::tuple shape = nb::cast<nb::tuple>(arr.attr("shape"));
    if (nb::len(shape) != 2 || nb::cast<long long>(shape[0]) != n || nb::cast<long long>(shape[1]) != 3)
        throw nb::value_error((what + " must have shape (" + std::to_string(n) + ", 3), not " +
                               nb::cast<std::string>(nb::str(shape))).c_str());
    auto view = nb::cast<nb::ndarray<const float, nb::c_contig, nb::device::cpu>>(arr);
    const float* f = view.data();
    for (long long i = 0; i < 3 * n; ++i)
        if (!std::isfinite(f[i])) throw nb::value_error((what + " must be finite (no NaN or infinity)").c_str());
    Busy busy(s);
    Solver& solver = s.sim->solver();
    ParticleState st = solver.get_state();
    std::vector<Vec3>& dst = w == Which::Positions ? st.x : st.v;
    std::memcpy(&dst[0].x, f, sizeof(float) * 3 * static_cast<size_t>(n));
    solver.set_state(st);  // in place on CPU backends: views stay valid; normals follow
}

/// A GPU buffer shared without a copy: DLPack (torch.from_dlpack, cupy.from_dlpack,
/// jax.dlpack) and __cuda_array_interface__ (cupy.asarray, numba, torch.as_tensor).
struct DeviceArray {
    nb::object owner;          ///< the Simulation (keeps the buffer alive)
    uintptr_t ptr = 0;         ///< device address of element [0, 0]
    size_t rows = 0;           ///< particles
    size_t cols = 3;           ///< floats per row shown
    int64_t row_stride = 3;    ///< floats from one row to the next
    int device = 0;            ///< CUDA device ordinal
    bool readonly = false;     ///< normals
};

nb::object dlpack(const DeviceArray& d, nb::kwargs kwargs) {
    constexpr int kDLCUDA = 2;
    const size_t shape[2] = {d.rows, d.cols};
    const int64_t strides[2] = {d.row_stride, 1};
    nb::object nd = d.readonly ? nb::cast(nb::ndarray<const float>(reinterpret_cast<const float*>(d.ptr), 2, shape,
                                                                   d.owner, strides, nb::dtype<float>(), kDLCUDA, d.device))
                               : nb::cast(nb::ndarray<float>(reinterpret_cast<float*>(d.ptr), 2, shape, d.owner,
                                                             strides, nb::dtype<float>(), kDLCUDA, d.device));
    return nd.attr("__dlpack__")(**kwargs);
}

nb::dict cuda_array_interface(const DeviceArray& d) {
    nb::dict i;
    i["shape"] = nb::make_tuple(d.rows, d.cols);
    i["typestr"] = "<f4";
    i["data"] = nb::make_tuple(d.ptr, d.readonly);
    i["strides"] = d.row_stride == static_cast<int64_t>(d.cols) ? nb::none()
                                                                 : nb::cast(nb::make_tuple(4 * d.row_stride, 4));
    i["stream"] = nb::none();  // the solver's work is finished when step() returns
    i["version"] = 3;
    return i;
}

DeviceArray device_array(nb::handle self, Which w, bool padded) {
    PySimulation& s = nb::cast<PySimulation&>(self);
    Busy busy(s);
    const DeviceArrays a = s.sim->solver().device_arrays();
    if (!a.x)
        throw std::runtime_error(std::string(name(w)) + "_device() needs the cuda backend (this simulation runs on " +
                                 s.sim->solver().info().name + "): sim." + name(w) + " is a NumPy view there");
    DeviceArray d;
    d.owner = nb::borrow(self);
    d.rows = static_cast<size_t>(a.n);
    d.device = a.device;
    if (w == Which::Normals) {
        d.ptr = reinterpret_cast<uintptr_t>(a.normals);
        d.readonly = true;
    } else {
        d.ptr = reinterpret_cast<uintptr_t>(w == Which::Positions ? a.x : a.v);
        d.row_stride = 4;
        d.cols = padded ? 4 : 3;
    }
    return d;
}

constexpr const char* kDeviceDoc = R"(A buffer of the cuda backend's state in GPU memory, shared without a copy.

``torch.from_dlpack(a)``, ``cupy.from_dlpack(a)`` and ``jax.dlpack.from_dlpack(a)`` take it
through DLPack; ``cupy.asarray(a)``, ``torch.as_tensor(a, device="cuda")`` and numba through
``__cuda_array_interface__``. All see the solver's own memory: what they write, the next
step() reads. Stream: the solver's work is finished when step() returns (its stream is a
blocking one, so work queued on the default stream before step() is finished before it
starts); work of your own on another stream must be synchronized before the next step().
The buffer stays valid while the Simulation lives.)";

// The views' docstrings share their last paragraph.
#define DRAPE_VIEW_NOTE                                                                                 \
    "\n\nOn the CPU backends (serial, omp): a NumPy view of the solver's own float32 array, (N, 3), no\n" \
    "copy; it stays valid for the simulation's life (reset() included). On cuda: a read-only copy."

// The GPU buffer type the *_device() calls return.
void bind_device_array(nb::module_& m) {
    nb::class_<DeviceArray>(m, "DeviceArray", kDeviceDoc)
        .def("__dlpack__", &dlpack, "The DLPack capsule (stream, max_version, dl_device, copy accepted).")
        .def("__dlpack_device__", [](const DeviceArray& d) { return std::make_tuple(2, d.device); },
             "(kDLCUDA, device ordinal).")
        .def_prop_ro("__cuda_array_interface__", &cuda_array_interface, "Version 3 of the CUDA array interface.")
        .def_prop_ro("shape", [](const DeviceArray& d) { return std::make_tuple(d.rows, d.cols); }, "(N, 3) or (N, 4).")
        .def_prop_ro("ptr", [](const DeviceArray& d) { return d.ptr; }, "The device address of element [0, 0].")
        .def_prop_ro("device", [](const DeviceArray& d) { return d.device; }, "The CUDA device ordinal.")
        .def("__repr__", [](const DeviceArray& d) {
            return "drape.DeviceArray(shape=(" + std::to_string(d.rows) + ", " + std::to_string(d.cols) + "), cuda:" +
                   std::to_string(d.device) + ")";
        });
}

// The state as arrays: views on the CPU backends, copies or device buffers on cuda.
void bind_state_arrays(nb::class_<PySimulation>& cls) {
    cls.def_prop_rw(
           "positions", [](nb::handle self) { return state_array(self, Which::Positions); },
           [](PySimulation& s, nb::handle v) { set_state_array(s, v, Which::Positions); },
           nb::for_getter(nb::sig("def positions(self, /) -> numpy.typing.NDArray[numpy.float32]")),
           nb::for_setter(nb::sig("def positions(self, value: numpy.typing.ArrayLike, /) -> None")),
           "Particle positions (m), (N, 3) float32. Writes through the array are seen by the next\n"
           "step() (the velocities are kept); assigning an array of that shape sets them all\n"
           "(finite values only, ValueError else)." DRAPE_VIEW_NOTE)
        .def_prop_rw(
            "velocities", [](nb::handle self) { return state_array(self, Which::Velocities); },
            [](PySimulation& s, nb::handle v) { set_state_array(s, v, Which::Velocities); },
            nb::for_getter(nb::sig("def velocities(self, /) -> numpy.typing.NDArray[numpy.float32]")),
            nb::for_setter(nb::sig("def velocities(self, value: numpy.typing.ArrayLike, /) -> None")),
            "Particle velocities (m/s), (N, 3) float32, as positions." DRAPE_VIEW_NOTE)
        .def_prop_ro(
            "normals", [](nb::handle self) { return state_array(self, Which::Normals); },
            nb::for_getter(nb::sig("def normals(self, /) -> numpy.typing.NDArray[numpy.float32]")),
            "Vertex normals as of the last step, (N, 3) float32, read-only." DRAPE_VIEW_NOTE)
        .def(
            "positions_device", [](nb::handle self, bool padded) { return device_array(self, Which::Positions, padded); },
            nb::arg("padded") = false,
            "The cuda backend's positions in GPU memory without a copy (DeviceArray: DLPack and\n"
            "__cuda_array_interface__): (N, 3) float32 with rows 16 bytes apart; padded=True gives\n"
            "the (N, 4) contiguous buffer (x, y, z, inverse mass: 0 pins), which JAX needs.\n"
            "RuntimeError on the CPU backends (sim.positions is a view there).")
        .def(
            "velocities_device", [](nb::handle self, bool padded) { return device_array(self, Which::Velocities, padded); },
            nb::arg("padded") = false, "As positions_device(), for the velocities (fourth column 0).")
        .def(
            "normals_device", [](nb::handle self) { return device_array(self, Which::Normals, false); },
            "As positions_device(), for the vertex normals: (N, 3) contiguous, read-only.");
}

// The cloth's model: rest shape, triangles, masses.
void bind_model_arrays(nb::class_<PySimulation>& cls) {
    cls.def_prop_ro(
            "rest_positions",
            [](nb::handle self) {
                PySimulation& s = nb::cast<PySimulation&>(self);
                const std::vector<Vec3>& x = s.sim->model().positions;
                const size_t shape[2] = {x.size(), 3};
                return nb::ndarray<nb::numpy, const float, nb::shape<-1, 3>>(&x[0].x, 2, shape, self);
            },
            "The cloth's rest shape (m), (N, 3) float32, read-only (a view).")
        .def_prop_ro(
            "triangles",
            [](nb::handle self) {
                PySimulation& s = nb::cast<PySimulation&>(self);
                const std::vector<Triangle>& t = s.sim->model().triangles;
                const size_t shape[2] = {t.size(), 3};
                return nb::ndarray<nb::numpy, const int32_t, nb::shape<-1, 3>>(&t[0].v[0], 2, shape, self);
            },
            "The cloth's triangles as particle indices, (T, 3) int32, read-only (a view).")
        .def_prop_ro(
            "inv_masses",
            [](PySimulation& s) {
                Busy busy(s);
                auto* held = new std::vector<float>(s.sim->inv_masses());
                nb::capsule owner(held, [](void* p) noexcept { delete static_cast<std::vector<float>*>(p); });
                const size_t shape[1] = {held->size()};
                return nb::cast(nb::ndarray<nb::numpy, const float, nb::ndim<1>>(held->data(), 1, shape, owner));
            },
            nb::for_getter(nb::sig("def inv_masses(self, /) -> numpy.typing.NDArray[numpy.float32]")),
            "Inverse masses (1/kg) with the pins (0), without the drag: a read-only copy.");
}

}  // namespace

void bind_state(nb::module_& m, nb::class_<PySimulation>& cls) {
    bind_device_array(m);
    bind_state_arrays(cls);
    bind_model_arrays(cls);
}

}  // namespace drape::py
