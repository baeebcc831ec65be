#include <filesystem>

#include "drape/collider_io.h"
#include "drape/printable.h"

namespace drape {

Result<ColliderMesh> load_obj_collider(const std::string& path, const ColliderMeshOptions& options,
                                       std::vector<std::string>* warnings) {
    using R = Result<ColliderMesh>;
    const std::string name = printable(path, 200);  // as read_obj names it
    std::vector<std::string> local;
    Result<PolygonMesh> poly = read_obj(path, &local);
    if (!poly) return R::failure(poly.error());
    Result<ColliderMesh> mesh = build_collider_mesh(poly.value().vertices, poly.value().faces, options, &local);
    if (warnings)
        for (const std::string& w : local) warnings->push_back(w.rfind(name, 0) == 0 ? w : name + ": " + w);
    if (!mesh) return R::failure(name + ": " + mesh.error());
    mesh.value().name = std::filesystem::path(path).filename().string();
    return mesh;
}

}  // namespace drape
