// drape.render and drape.write_image: a simulation's state drawn off-screen through the
// viewer's own renderer and OSMesa (the pictures of `drape shot`), and images written as the
// commands write them. Without the viewer (DRAPE_VIEWER=OFF) both raise, saying so.
#include <cstring>

#include <nanobind/ndarray.h>
#include <nanobind/stl/filesystem.h>
#include <nanobind/stl/string.h>

#include "drape/out_of_memory.h"
#include "py_common.h"

#if defined(DRAPE_HAS_VIEWER)
#include "platform/frame_memory.h"
#include "platform/osmesa_platform.h"
#include "render/image.h"
#include "viewer/still.h"
#endif

namespace drape::py {

namespace {

using RgbArray = nb::ndarray<nb::numpy, uint8_t, nb::shape<-1, -1, 3>>;

#if defined(DRAPE_HAS_VIEWER)

// The framed camera with the fields the dict gives replaced.
std::function<void(Camera&)> camera_change(nb::handle camera) {
    if (camera.is_none()) return {};
    if (!PyDict_Check(camera.ptr())) throw nb::type_error("camera must be a dict (target, yaw, pitch, distance, fov_y) or None");
    Camera c;
    bool has[5] = {false, false, false, false, false};
    for (auto [key, value] : nb::borrow<nb::dict>(camera)) {
        const std::string k = nb::cast<std::string>(nb::str(key));
        float* scalar = k == "yaw" ? &c.yaw : k == "pitch" ? &c.pitch : k == "distance" ? &c.distance
                      : k == "fov_y" ? &c.fov_y : nullptr;
        if (k == "target") {
            std::vector<float> v;
            for (nb::handle h : value) v.push_back(static_cast<float>(PyFloat_AsDouble(h.ptr())));
            if (PyErr_Occurred()) throw nb::python_error();
            if (v.size() != 3 || !std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2]))
                throw nb::value_error("camera target must be 3 finite numbers (x, y, z) in m");
            c.target = Vec3{v[0], v[1], v[2]};
            has[0] = true;
        } else if (scalar) {
            *scalar = static_cast<float>(PyFloat_AsDouble(value.ptr()));
            if (PyErr_Occurred()) throw nb::python_error();
            if (!std::isfinite(*scalar)) throw nb::value_error(("camera " + k + " must be a finite number").c_str());
            has[k == "yaw" ? 1 : k == "pitch" ? 2 : k == "distance" ? 3 : 4] = true;
        } else {
            throw nb::value_error(("unknown camera field " + k + " (target, yaw, pitch, distance, fov_y)").c_str());
        }
    }
    if (has[3] && !(c.distance > 0.0f)) throw nb::value_error("camera distance must be > 0 (m)");
    if (has[4] && !(c.fov_y > 0.0f && c.fov_y < 3.1f)) throw nb::value_error("camera fov_y must be in (0, 3.1) radians");
    return [c, t = has[0], y = has[1], p = has[2], d = has[3], f = has[4]](Camera& framed) {
        if (t) framed.target = c.target;
        if (y) framed.yaw = c.yaw;
        if (p) framed.pitch = c.pitch;
        if (d) framed.distance = c.distance;
        if (f) framed.fov_y = c.fov_y;
    };
}

RgbArray render(PySimulation& s, int width, int height, nb::handle camera, bool ui, bool wireframe, bool pass_view) {
    const std::string size = std::to_string(width) + "x" + std::to_string(height);
    if (width < 1 || height < 1 || width > kMaxOffscreenSize || height > kMaxOffscreenSize)
        throw nb::value_error(("the image size must be WxH with each side 1.." + std::to_string(kMaxOffscreenSize) +
                               " (got " + size + ")").c_str());
    Status memory = check_frame_memory(width, height, kOffscreenFrameBytesPerPixel + kScreenshotBytesPerPixel, "size " + size);
    if (!memory.ok()) throw OutOfMemory(memory.error);
    StillView view;
    view.ui = ui;
    view.wireframe = wireframe;
    view.pass_colors = pass_view;
    view.adjust_camera = camera_change(camera);
    Busy busy(s);
    ViewerConfig config;
    config.scene = running_scene(s);
    config.backend_note = s.note;
    Result<Image> image = Result<Image>::failure("");
    {
        nb::gil_scoped_release release;
        auto platform = OsmesaPlatform::create(width, height);
        image = platform ? render_still_lent(s.sim, *platform.value(), view, config)
                         : Result<Image>::failure(platform.error());
    }
    if (!image) throw std::runtime_error(image.error());
    const Image& img = image.value();
    auto* rgb = new uint8_t[static_cast<size_t>(img.width) * img.height * 3];
    nb::capsule owner(rgb, [](void* p) noexcept { delete[] static_cast<uint8_t*>(p); });
    for (size_t i = 0, n = static_cast<size_t>(img.width) * img.height; i < n; ++i)
        std::memcpy(rgb + 3 * i, &img.rgba[4 * i], 3);
    return RgbArray(rgb, {static_cast<size_t>(img.height), static_cast<size_t>(img.width), 3}, owner);
}

void write_image(const std::filesystem::path& path, nb::ndarray<const uint8_t, nb::ndim<3>, nb::c_contig, nb::device::cpu> img) {
    const size_t h = img.shape(0), w = img.shape(1), c = img.shape(2);
    if (c != 3 && c != 4) throw nb::value_error("the image must be (height, width, 3) or (height, width, 4) uint8");
    Image out;
    out.width = static_cast<int>(w);
    out.height = static_cast<int>(h);
    out.rgba.assign(w * h * 4, 255);
    for (size_t i = 0; i < w * h; ++i) std::memcpy(&out.rgba[4 * i], img.data() + c * i, c);
    Result<ImageFormat> format = image_format_for(path.string());
    if (!format) throw nb::value_error(format.error().c_str());
    Status st = write_image_atomic(path.string(), out);
    if (!st.ok()) {
        PyErr_SetString(PyExc_OSError, st.error.c_str());
        throw nb::python_error();
    }
}

#else

[[noreturn]] void no_viewer() {
    throw std::runtime_error("this drape was built without the renderer (DRAPE_VIEWER=OFF: it needs GLFW and OSMesa)");
}
RgbArray render(PySimulation&, int, int, nb::handle, bool, bool, bool) { no_viewer(); }
void write_image(const std::filesystem::path&, nb::ndarray<const uint8_t, nb::ndim<3>, nb::c_contig, nb::device::cpu>) {
    no_viewer();
}

#endif

}  // namespace

void bind_render(nb::module_& m) {
    m.def("render", &render, nb::arg("sim"), nb::arg("width") = 320, nb::arg("height") = 240,
          nb::arg("camera") = nb::none(), nb::arg("ui") = false, nb::arg("wireframe") = false,
          nb::arg("pass_view") = false,
          "The simulation's current state drawn off-screen (OSMesa, no display) by the viewer's\n"
          "renderer: the picture ``drape shot`` writes, as a (height, width, 3) uint8 RGB array.\n"
          "`camera` (a dict of target [x, y, z] m, yaw, pitch (radians), distance (m), fov_y\n"
          "(radians)) replaces those fields of the view framed as the viewer frames a scene; `ui`\n"
          "draws the panels, `wireframe` and `pass_view` as the viewer's toggles. Nothing is\n"
          "stepped. ValueError for a bad size or camera, MemoryError for an image too large.");
    m.def("write_image", &write_image, nb::arg("path"), nb::arg("image"),
          "Writes a (height, width, 3 or 4) uint8 image as PNG or JPEG (by the name's extension),\n"
          "atomically, as ``drape shot --out`` does. ValueError for another extension, OSError.");
}

}  // namespace drape::py
