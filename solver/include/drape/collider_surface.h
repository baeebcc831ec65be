// The surfaces of a scene's solid things as triangle meshes in world space: each collider
// (sphere, box, capsule, mesh, plane), the sphere of SimParams and the ground. The renderer draws
// them and the exporters write them (OBJ), so what is drawn and what is exported agree.
#pragma once

#include <string>
#include <vector>

#include "drape/collision.h"
#include "drape/model.h"
#include "drape/params.h"

namespace drape {

/// A triangle mesh: positions, one normal per position (outward; flat per face for boxes, meshes
/// and the ground, smooth for spheres and capsules), triangles counter-clockwise seen from outside.
struct SurfaceMesh {
    std::string name;               ///< a name for files: "Sphere", "Ground", "Box_2", ...
    std::vector<Vec3> positions;    ///< world space (m)
    std::vector<Vec3> normals;      ///< unit, outward
    std::vector<Triangle> triangles;  ///< indices into positions
};

/// Half the side of the square a plane collider's surface is (m), around the y axis.
constexpr float kPlaneSurfaceHalfSize = 5.0f;

/// The collider's surface (a mesh collider without its mesh read: empty). Spheres and capsules
/// have 40 slices around and 20 stacks pole to pole; a plane is a square of
/// kPlaneSurfaceHalfSize at its height.
SurfaceMesh collider_surface(const Collider& c);

/// The name the exporters give collider `index` (0-based) of a scene: its type with the first
/// letter upper case and its number from 1, "Box_2": a valid USD prim and OBJ object name.
std::string collider_name(const Collider& c, size_t index);

/// Half the side of the ground square the exporters write around the origin (m): at least 5,
/// and twice the cloth's reach from the origin, so it holds the cloth wherever it falls.
float ground_half_size(const ClothModel& model);

/// Every solid of the scene as it is exported: the sphere ("Sphere", when on), the ground
/// ("Ground", a square of ground_half_size, when on), then each collider (collider_name).
std::vector<SurfaceMesh> scene_surfaces(const ClothModel& model, const SimParams& params);

}  // namespace drape
