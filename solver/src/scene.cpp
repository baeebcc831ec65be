// Building a scene's cloth and simulation, and checking a scene before either. Compiled into
// drape_io: a mesh cloth is read from a file, and the solver library itself has no file
// dependencies.
#include "drape/scene.h"

#include <cmath>
#include <filesystem>
#include <new>
#include <system_error>
#include <utility>

#include "drape/mesh.h"
#include "drape/out_of_memory.h"
#include "drape/printable.h"

namespace drape {

const char* to_string(Pins pins) { return pins == Pins::TopCorners ? "corners" : "none"; }

Result<Pins> parse_pins(const std::string& name) {
    if (name == "none") return Pins::None;
    if (name == "corners") return Pins::TopCorners;
    return Result<Pins>::failure("unknown pins " + drape::quoted(name) + " (choose none or corners)");
}

namespace {

std::string check_backend(const std::string& name) {
    std::vector<std::string> names = {"auto"};
    for (const std::string& b : backend_names()) names.push_back(b);
    for (const std::string& b : names)
        if (name == b) return "";
    return "unknown backend " + drape::quoted(name) + " (choose " + choice_list(names) + ")";
}

std::string check_cloth(const SceneDesc& s) {
    if (!std::isfinite(s.grid.height)) return "the cloth's height must be finite";
    if (!s.mesh_path.empty())
        return std::isfinite(s.mesh_width) && s.mesh_width >= 0.0f
                   ? ""
                   : "the mesh width must be a finite number >= 0 m (0 keeps the file's size)";
    const GridSpec& g = s.grid;
    if (g.nx < 1 || g.ny < 1) return "the grid must have at least 1x1 cells";
    const long long particles = (static_cast<long long>(g.nx) + 1) * (static_cast<long long>(g.ny) + 1);
    if (particles > kMaxParticles)
        return "a grid of " + std::to_string(g.nx) + "x" + std::to_string(g.ny) + " cells has " +
               std::to_string(particles) + " particles, above the limit of " + std::to_string(kMaxParticles);
    if (!std::isfinite(g.spacing) || !(g.spacing >= kMinGridSpacing) || g.spacing > kMaxGridSpacing)
        return "the grid spacing must be a finite number in [0.0001, 1] m";
    return "";
}

}  // namespace

std::string validate_scene(const SceneDesc& s) {
    std::string err = check_backend(s.solve.backend);
    if (err.empty()) err = check_cloth(s);
    if (!err.empty()) return err;
    if (!std::isfinite(s.solve.hybrid_fraction) || s.solve.hybrid_fraction < 0.0f || s.solve.hybrid_fraction > 1.0f)
        return "the hybrid threshold must be a finite number in [0, 1]";
    if (s.solve.options.threads < 0 || s.solve.options.threads > kMaxThreads)
        return "threads must be in 0.." + std::to_string(kMaxThreads);
    if (s.params.frame_dt > kMaxFrameDt) return "the frame step must be at most 1 s";
    return validate_params(s.params);
}

Result<SceneDesc> apply_settings(const SceneDesc& base, const std::vector<SceneSetting>& settings) {
    auto build = [&](size_t skip) {
        SceneDesc s = base;
        for (size_t i = 0; i < settings.size(); ++i)
            if (i != skip) settings[i].apply(s);
        return s;
    };
    SceneDesc all = build(settings.size());
    const std::string err = validate_scene(all);
    if (err.empty()) return all;
    // The settings the failure depends on: leaving one out changes (or clears) the message.
    std::string names;
    for (size_t i = 0; i < settings.size(); ++i)
        if (validate_scene(build(i)) != err) names += (names.empty() ? "" : " and ") + settings[i].name;
    return Result<SceneDesc>::failure(names.empty() ? err : names + ": " + err);
}

Result<ClothModel> build_cloth(const SceneDesc& scene, std::vector<std::string>* warnings) {
    if (!scene.mesh_path.empty()) {
        MeshOptions mo;
        mo.width = scene.mesh_width;
        mo.height = scene.grid.height;
        mo.pins = scene.pins;
        try {
            return load_obj_cloth(scene.mesh_path, mo, warnings);
        } catch (const std::bad_alloc&) {
            std::error_code ec;
            const auto bytes = std::filesystem::file_size(scene.mesh_path, ec);
            throw OutOfMemory("out of memory reading the mesh " + drape::quoted(scene.mesh_path, 200) +
                              (ec ? std::string() : " (" + std::to_string(bytes) + " bytes)"));
        }
    }
    Result<ClothModel> m = build_grid(scene.grid);  // out of memory: build_grid names the size
    if (m) apply_pins(m.value(), scene.pins);
    return m;
}

Result<std::unique_ptr<Simulation>> create_simulation(const SceneDesc& scene, ClothModel cloth,
                                                      std::string* note) {
    const SolveSetup& s = scene.solve;
    std::string why;
    const bool automatic = s.backend == "auto";
    const std::string backend = automatic ? auto_backend(&why) : s.backend;
    if (note) *note = why;
    if (!automatic || backend != "cuda")
        return Simulation::create(std::move(cloth), scene.params, backend, s.mode, s.options, s.hybrid_fraction);
    // auto chose cuda: if it fails to start, fall back to OpenMP and say so.
    auto sim = Simulation::create(cloth, scene.params, backend, s.mode, s.options, s.hybrid_fraction);
    if (sim) return sim;
    if (note) *note = "cuda failed (" + sim.error() + "); using OpenMP";
    return Simulation::create(std::move(cloth), scene.params, "omp", s.mode, s.options, s.hybrid_fraction);
}

}  // namespace drape
