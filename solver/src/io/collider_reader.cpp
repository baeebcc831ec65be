#include <filesystem>

#include "drape/collider_io.h"

namespace drape {

Result<ColliderMesh> load_obj_collider(const std::string& path, const ColliderMeshOptions& options,
                                       std::vector<std::string>* warnings) {
    using R = Result<ColliderMesh>;
    std::vector<std::string> local;
    Result<PolygonMesh> poly = read_obj(path, &local);
    if (!poly) return R::failure(poly.error());
    Result<ColliderMesh> mesh = build_collider_mesh(poly.value().vertices, poly.value().faces, options, &local);
    if (warnings)
        for (const std::string& w : local) warnings->push_back(w.rfind(path, 0) == 0 ? w : path + ": " + w);
    if (!mesh) return R::failure(path + ": " + mesh.error());
    mesh.value().name = std::filesystem::path(path).filename().string();
    return mesh;
}

}  // namespace drape
