// Building a scene's cloth and simulation. Compiled into drape_io: a mesh cloth is read from a
// file, and the solver library itself has no file dependencies.
#include "drape/scene.h"

#include <cmath>
#include <memory>
#include <utility>

#include "drape/collider_io.h"
#include "drape/mesh.h"

namespace drape {

Result<ClothModel> build_cloth(const SceneDesc& scene, std::vector<std::string>* warnings) {
    Result<ClothModel> m = Result<ClothModel>::failure("");
    if (!scene.mesh_path.empty()) {
        MeshOptions mo;
        mo.width = scene.mesh_width;
        mo.pins = scene.pins;
        m = load_obj_cloth(scene.mesh_path, mo, warnings);
    } else {
        m = build_grid(scene.grid);
        if (m) apply_pins(m.value(), scene.pins);
    }
    if (!m) return m;
    Status s = fold_cloth(m.value(), scene.fold);
    if (s.ok()) s = copy_cloth(m.value(), scene.copies);
    if (!s.ok()) return Result<ClothModel>::failure(s.error);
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
        Result<ColliderMesh> mesh = load_obj_collider(c.mesh_file, o, warnings);
        if (!mesh) return Status::failure(which + mesh.error());
        c.mesh = std::make_shared<const ColliderMesh>(mesh.take());
    }
    return Status::success();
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
