// Building a scene's cloth and simulation. Compiled into drape_io: a mesh cloth is read from a
// file, and the solver library itself has no file dependencies.
#include "drape/scene.h"

#include <filesystem>
#include <new>
#include <system_error>
#include <utility>

#include "drape/mesh.h"
#include "drape/out_of_memory.h"
#include "drape/printable.h"

namespace drape {

Result<ClothModel> build_cloth(const SceneDesc& scene, std::vector<std::string>* warnings) {
    if (!scene.mesh_path.empty()) {
        MeshOptions mo;
        mo.width = scene.mesh_width;
        mo.pins = scene.pins;
        try {
            return load_obj_cloth(scene.mesh_path, mo, warnings);
        } catch (const std::bad_alloc&) {
            std::error_code ec;
            const auto bytes = std::filesystem::file_size(scene.mesh_path, ec);
            throw OutOfMemory("out of memory reading the mesh " + quoted(scene.mesh_path, 200) +
                              (ec ? std::string() : " (" + std::to_string(bytes) + " bytes)"));
        }
    }
    try {
        Result<ClothModel> m = build_grid(scene.grid);
        if (m) apply_pins(m.value(), scene.pins);
        return m;
    } catch (const std::bad_alloc&) {
        const GridSpec& g = scene.grid;
        throw OutOfMemory("out of memory building the " + std::to_string(g.nx) + "x" + std::to_string(g.ny) +
                          " grid (" + std::to_string((g.nx + 1LL) * (g.ny + 1LL)) + " particles)");
    }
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
