// Building a scene's cloth and simulation, and checking a scene before either. Compiled into
// drape_io: a mesh cloth is read from a file, and the solver library itself has no file
// dependencies.
#include "drape/scene.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <new>
#include <system_error>
#include <utility>

#include "drape/collider_io.h"
#include "drape/collider_motion.h"
#include "drape/mesh.h"
#include "drape/out_of_memory.h"
#include "drape/param_table.h"
#include "drape/printable.h"
#include "drape/scene_colliders.h"

namespace drape {

std::vector<int> pinned_particles(const std::vector<float>& inv_mass) {
    std::vector<int> out;
    for (size_t i = 0; i < inv_mass.size(); ++i)
        if (inv_mass[i] == 0.0f) out.push_back(static_cast<int>(i));
    return out;
}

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

// The grid's size (its spacing, the cloth's height and a mesh's width are the table's ranges).
std::string check_cloth(const SceneDesc& s) {
    if (!s.mesh_path.empty()) return "";
    const GridSpec& g = s.grid;
    if (g.nx < 1 || g.ny < 1) return "the grid must have at least 1x1 cells";
    const long long particles = (static_cast<long long>(g.nx) + 1) * (static_cast<long long>(g.ny) + 1);
    if (particles > kMaxParticles)
        return "a grid of " + std::to_string(g.nx) + "x" + std::to_string(g.ny) + " cells has " +
               std::to_string(particles) + " particles, above the limit of " + std::to_string(kMaxParticles);
    return "";
}

bool finite3(Vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
const std::string kExtentNumber = std::to_string(static_cast<int>(kMaxSceneExtent));
const std::string kExtent = kExtentNumber + " m";

// A pin list: indices >= 0, each once, below `particles` when known (> 0).
std::string check_pin_list(const std::vector<int>& list, long long particles) {
    std::vector<int> sorted = list;
    std::sort(sorted.begin(), sorted.end());
    if (!sorted.empty() && sorted.front() < 0)
        return "pinned particles are indices >= 0 (got " + std::to_string(sorted.front()) + ")";
    for (size_t k = 1; k < sorted.size(); ++k)
        if (sorted[k] == sorted[k - 1]) return "particle " + std::to_string(sorted[k]) + " is pinned twice";
    if (particles > 0 && !sorted.empty() && sorted.back() >= particles)
        return "pinned particle " + std::to_string(sorted.back()) + " is beyond the cloth's " +
               std::to_string(particles) + " particles (0.." + std::to_string(particles - 1) + ")";
    return "";
}

// The pins: a list is checked against the cloth's particles where the scene alone says how many
// (a grid and its copies; a mesh's count is known once read).
std::string check_pins(const SceneDesc& s) {
    if (s.pins != Pins::Listed) return "";
    const long long particles =
        s.mesh_path.empty() ? (s.grid.nx + 1LL) * (s.grid.ny + 1LL) * std::max(s.copies.count, 1) : 0;
    return check_pin_list(s.pin_list, particles);
}

// A mesh collider named by its file is read later (load_colliders): its placement and scale
// are checked here, its surface when it is read.
bool unread_mesh(const Collider& c) { return c.type == ColliderType::Mesh && !c.mesh && !c.mesh_file.empty(); }

std::string check_unread_mesh(const Collider& c) {
    const Vec3 o = c.center;
    if (!finite3(o) || !finite3(c.rotation_deg) || std::fabs(o.x) > kMaxSceneExtent ||
        std::fabs(o.y) > kMaxSceneExtent || std::fabs(o.z) > kMaxSceneExtent)
        return "the mesh placement must be finite and within +-" + kExtent;
    if (!std::isfinite(c.mesh_scale) || !(c.mesh_scale > 0.0f)) return "the mesh scale must be a finite number > 0";
    return validate_motion(c);
}

// validate_params, with unread mesh colliders checked as far as they can be before reading.
std::string check_params(const SimParams& p) {
    SimParams without = p;
    without.colliders.clear();
    const std::string err = validate_params(without);
    if (!err.empty()) return err;
    if (p.colliders.size() > static_cast<size_t>(kMaxColliders))
        return "at most " + std::to_string(kMaxColliders) + " colliders";
    for (size_t k = 0; k < p.colliders.size(); ++k) {
        const Collider& c = p.colliders[k];
        std::string e = unread_mesh(c) ? check_unread_mesh(c) : validate_collider(c);
        if (e.empty() && c.resolve != ColliderResolve::AfterSolve && unread_mesh(c))
            e = "a mesh cannot be resolved before the solve (only a sphere or a plane)";
        if (!e.empty()) return "collider " + std::to_string(k + 1) + ": " + e;
    }
    return validate_integrate_colliders(p);
}

}  // namespace

std::string validate_scene(const SceneDesc& s) {
    std::string err = check_backend(s.solve.backend);
    if (err.empty()) err = check_cloth(s);
    if (err.empty()) err = check_scene_param_ranges(s);  // the table's (param_table.cpp)
    if (!err.empty()) return err;
    if (s.solve.options.threads < 0 || s.solve.options.threads > kMaxThreads)
        return "threads must be in 0.." + std::to_string(kMaxThreads);
    err = check_pins(s);
    return err.empty() ? check_params(s.params) : err;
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
    Result<ClothModel> m = Result<ClothModel>::failure("");
    if (!scene.mesh_path.empty()) {
        MeshOptions mo;
        mo.width = scene.mesh_width;
        mo.height = scene.grid.height;
        mo.pins = scene.pins;
        try {
            m = load_obj_cloth(scene.mesh_path, mo, warnings);
        } catch (const std::bad_alloc&) {
            std::error_code ec;
            const auto bytes = std::filesystem::file_size(scene.mesh_path, ec);
            throw OutOfMemory("out of memory reading the mesh " + drape::quoted(scene.mesh_path, 200) +
                              (ec ? std::string() : " (" + std::to_string(bytes) + " bytes)"));
        }
    } else {
        m = build_grid(scene.grid);  // out of memory: build_grid names the size
        if (m) apply_pins(m.value(), scene.pins);
    }
    if (!m) return m;
    const long long particles = m.value().num_particles(), constraints = m.value().num_constraints();
    Status s = Status::success();
    try {
        s = fold_cloth(m.value(), scene.fold);
        if (s.ok()) s = copy_cloth(m.value(), scene.copies);
    } catch (const std::bad_alloc&) {
        const long long n = std::max(scene.copies.count, 1);
        throw OutOfMemory(out_of_memory_message(particles * n, constraints * n) +
                          (n > 1 ? " (" + std::to_string(n) + " copies of the cloth)" : std::string()));
    }
    if (!s.ok()) return Result<ClothModel>::failure(s.error);
    if (scene.pins == Pins::Listed) {
        const std::string bad = check_pin_list(scene.pin_list, m.value().num_particles());
        if (!bad.empty()) return Result<ClothModel>::failure("cloth.pins (--pin): " + bad);
        for (int i : scene.pin_list) m.value().inv_mass[static_cast<size_t>(i)] = 0.0f;
    }
    return m;
}

Status load_colliders(SceneDesc& scene, std::vector<std::string>* warnings) {
    std::vector<Collider>& list = scene.params.colliders;
    for (size_t k = 0; k < list.size(); ++k) {
        Collider& c = list[k];
        if (c.type != ColliderType::Mesh || c.mesh || c.mesh_file.empty()) continue;
        const std::string which = "collider " + std::to_string(k + 1) + ": ";
        if (!std::isfinite(c.mesh_scale) || !(c.mesh_scale > 0.0f))
            return Status::failure(which + "the mesh scale must be a finite number > 0");
        ColliderMeshOptions o;
        o.scale = c.mesh_scale;
        Result<ColliderMesh> mesh = Result<ColliderMesh>::failure("");
        try {
            mesh = load_obj_collider(c.mesh_file, o, warnings);
        } catch (const std::bad_alloc&) {
            throw OutOfMemory("out of memory reading the collider mesh " + drape::quoted(c.mesh_file, 200));
        }
        if (!mesh) return Status::failure(which + mesh.error());
        c.mesh = std::make_shared<const ColliderMesh>(mesh.take());
    }
    return Status::success();
}

GridSpec default_grid(const std::string& backend, std::string* note) {
    constexpr float kLectureClothSize = 5.0f;  // m
    GridSpec g;
    const bool cuda = (backend == "auto" ? auto_backend() : backend) == "cuda";
    g.nx = g.ny = cuda ? kCudaDefaultGrid : kCpuDefaultGrid;
    if (!cuda) g.spacing = kLectureClothSize / static_cast<float>(g.nx);
    if (note)
        *note = cuda ? "default scene: the lecture's 500x500 grid of 1 cm cells"
                     : "default scene: a CPU-sized " + std::to_string(g.nx) + "x" + std::to_string(g.ny) +
                           " grid of 5 cm cells (the lecture's 500x500 runs where CUDA is usable)";
    return g;
}

Result<std::unique_ptr<Simulation>> create_simulation(const SceneDesc& scene, ClothModel cloth,
                                                      std::string* note) {
    const SolveSetup& s = scene.solve;
    std::string why;
    const bool automatic = s.backend == "auto";
    const std::string backend = automatic ? auto_backend(&why) : s.backend;
    if (note) *note = why;
    if (!automatic || backend != "cuda")
        return Simulation::create(std::move(cloth), scene.params, backend, s.mode, s.options, s.hybrid_fraction, s.tile_size);
    // auto chose cuda: if it fails to start, fall back to OpenMP and say so.
    auto sim = Simulation::create(cloth, scene.params, backend, s.mode, s.options, s.hybrid_fraction, s.tile_size);
    if (sim) return sim;
    if (note) *note = "cuda failed (" + sim.error() + "); using OpenMP";
    return Simulation::create(std::move(cloth), scene.params, "omp", s.mode, s.options, s.hybrid_fraction, s.tile_size);
}

}  // namespace drape
