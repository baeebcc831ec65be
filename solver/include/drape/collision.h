// Colliders (spheres, boxes, capsules, planes, static triangle meshes through a signed
// distance field) and what the tests and reports measure of self-collision. The switches and
// the collider list live in SimParams (params.h); the scene's own sphere and ground join the
// list as colliders resolved before the solve (drape/scene_colliders.h), the others act after
// the constraint passes of each substep.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "drape/math.h"
#include "drape/model.h"
#include "drape/result.h"

namespace drape {

/// The shape of a collider.
enum class ColliderType : int32_t {
    Sphere = 0,   ///< centre and radius
    Box = 1,      ///< centre, half extents and a rotation
    Capsule = 2,  ///< segment a-b and a radius
    Mesh = 3,     ///< any triangle mesh, queried through its signed distance field
    Plane = 4,    ///< the half-space below the horizontal plane y = center.y (the ground)
};
/// Lower-case name ("sphere", "box", "capsule", "mesh", "plane").
const char* to_string(ColliderType t);
/// The type of a to_string() name; fails naming the choices.
Result<ColliderType> parse_collider_type(const std::string& name);

/// When in the substep a collider acts on the cloth.
enum class ColliderResolve : int32_t {
    /// After the constraint passes, in the contact stage (collide_particle in
    /// common/collider_math.h): the solve cannot pull the cloth back in afterwards.
    AfterSolve = 0,
    /// In the integrate, before the solve, with the seed's response (integrate_particle in
    /// common/constraint_math.h), and once more onto the bare surface at the substep's end
    /// (finish_substep): the scene's sphere and ground act so. A sphere or a plane, static,
    /// holding no particles.
    BeforeSolve = 1,
};
/// "after_solve" or "before_solve" (the scene file's collider "resolve").
const char* to_string(ColliderResolve r);
/// The ColliderResolve of a to_string() name; fails naming the choices.
Result<ColliderResolve> parse_collider_resolve(const std::string& name);

/// A signed distance field sampled on a regular grid: negative inside. Nodes are at
/// origin + (i, j, k) * cell; values are stored with x fastest, then y, then z.
struct SdfGrid {
    Vec3 origin;              ///< position of node (0, 0, 0) in the mesh's frame (m)
    float cell = 0.0f;        ///< node spacing (m)
    int nx = 0;               ///< nodes along x (>= 2)
    int ny = 0;               ///< nodes along y (>= 2)
    int nz = 0;               ///< nodes along z (>= 2)
    std::vector<float> values;  ///< nx * ny * nz signed distances (m)

    /// Bytes the values take.
    long long bytes() const { return static_cast<long long>(values.size()) * 4; }
};

/// A static collider mesh: the surface (for drawing and exact checks) and its SDF. The
/// surface may be open, non-manifold, in several pieces and inconsistently wound: inside is
/// where its generalized winding number is >= 0.5 (Jacobson et al. 2013), so a closed piece
/// encloses its volume, a piece with holes is closed across them, overlapping pieces make
/// their union, and an open sheet that encloses nothing is a two-sided surface that the
/// contact thickness (plus kSheetShellCells) turns into a shell.
struct ColliderMesh {
    std::vector<Vec3> vertices;       ///< welded positions in the mesh's frame (m)
    /// Each piece turned to one orientation, counter-clockwise from outside when closed.
    std::vector<Triangle> triangles;
    Vec3 min;                         ///< bounds of the vertices
    Vec3 max;                         ///< bounds of the vertices
    /// Sampled signed distance: negative where inside; near a thin sheet the unsigned
    /// distance less kSheetShellCells cells, on both sides.
    SdfGrid sdf;
    std::string name;                 ///< e.g. the file name
};

/// How a collider moves (drape/collider_motion.h evaluates it at a time).
enum class MotionKind : int32_t {
    None = 0,       ///< it stays where it is placed
    Velocity = 1,   ///< constant linear and angular velocity from its placement at time 0
    Keyframes = 2,  ///< its centre and rotation interpolated between keys
};

/// One keyframe: where the collider is at a time.
struct MotionKey {
    float time = 0.0f;   ///< s since the start, >= 0, ascending along the keys
    Vec3 center;         ///< the collider's centre (a capsule's: the midpoint of a-b) (m)
    /// Rotations about x, then y, then z (degrees): a box's or mesh's own rotation; for a
    /// capsule or sphere, from the placement its fields give.
    Vec3 rotation_deg;
};

/// A collider's motion. Friction carries cloth with the moving surface and attached particles
/// follow it (collide_particle, attached_position in common/collider_math.h).
struct ColliderMotion {
    MotionKind kind = MotionKind::None;  ///< which of the fields below are read
    Vec3 velocity;           ///< Velocity: of the centre (m/s)
    /// Velocity: turning rate about the world x, y and z axes through the centre (degrees/s),
    /// as one rotation about the axis along this vector.
    Vec3 angular_velocity_deg;
    std::vector<MotionKey> keys;  ///< Keyframes: at least one, times ascending
    /// Keyframes: ease out of and into every key (smoothstep of the segment's fraction),
    /// else linear in the centre and the angles. Before the first key and after the last the
    /// collider rests at that key.
    bool smooth = false;
};

/// Which particles a collider holds: chosen once, from where the cloth starts; each is
/// placed every substep where its point of the collider's frame has gone, inverse mass 0.
struct ColliderAttach {
    /// How the particles are chosen.
    enum class Region : int32_t {
        None = 0,    ///< none
        Box = 1,     ///< those inside the world box [min, max]
        Within = 2,  ///< those within `within` of the collider's surface (or inside it)
        Listed = 3,  ///< the particles of `particles` (picked in the viewer, or listed in a scene file)
    };
    Region region = Region::None;  ///< which of the fields below are read
    Vec3 min;                      ///< Box: lowest corner (m)
    Vec3 max;                      ///< Box: highest corner (m)
    float within = 0.0f;           ///< Within: distance from the surface (m), >= 0
    std::vector<int> particles;    ///< Listed: particle indices (model order), ascending, each once
    /// Listed: where each is held in the collider's frame (ColliderAttachment::local), one per
    /// particle: where they were when picked. Empty: where they start, as the other regions.
    std::vector<Vec3> local;
};

/// One collider of a scene. Only the fields of its type are read.
struct Collider {
    ColliderType type = ColliderType::Sphere;  ///< which shape
    Vec3 center;  ///< sphere, box: centre; mesh: where the mesh's origin goes; plane: y its height (m)
    Vec3 rotation_deg;               ///< box, mesh: rotations about x, then y, then z (degrees)
    Vec3 half_extents{0.5f, 0.5f, 0.5f};  ///< box: half sizes along its own axes (m)
    float radius = 0.5f;             ///< sphere, capsule (m)
    Vec3 a;                          ///< capsule: one end of the segment (m)
    Vec3 b{0.0f, 1.0f, 0.0f};        ///< capsule: the other end (m)
    std::shared_ptr<const ColliderMesh> mesh;  ///< mesh: surface and SDF (shared, never changed)
    std::string mesh_file;           ///< mesh: the OBJ file it comes from (load_colliders reads it)
    float mesh_scale = 1.0f;         ///< mesh: uniform scale of the file's coordinates
    ColliderMotion motion;           ///< how it moves (none: static)
    ColliderAttach attach;           ///< the particles it holds (none by default)
    ColliderResolve resolve = ColliderResolve::AfterSolve;  ///< when in the substep it acts
};

/// A sphere collider.
Collider sphere_collider(Vec3 center, float radius);
/// The plane y = `height` (a plane collider), resolved as `resolve` says.
Collider plane_collider(float height, ColliderResolve resolve = ColliderResolve::AfterSolve);
/// A box collider (rotation in degrees about x, then y, then z).
Collider box_collider(Vec3 center, Vec3 half_extents, Vec3 rotation_deg = Vec3{});
/// A capsule collider: the points within `radius` of the segment a-b.
Collider capsule_collider(Vec3 a, Vec3 b, float radius);
/// A mesh collider placed at `translation` with a rotation (degrees about x, then y, then z).
Collider mesh_collider(std::shared_ptr<const ColliderMesh> mesh, Vec3 translation = Vec3{},
                       Vec3 rotation_deg = Vec3{});

/// Checks one collider: finite fields, positive sizes, a mesh with an SDF. "" when usable.
std::string validate_collider(const Collider& c);

/// The collider's own x, y and z axes in world space (its rotation, as the solver applies it):
/// a local point l of a box or mesh is at center + axes[0] l.x + axes[1] l.y + axes[2] l.z.
void collider_axes(const Collider& c, Vec3 axes[3]);

/// How a collider mesh is built from a polygon soup.
struct ColliderMeshOptions {
    float scale = 1.0f;     ///< uniform scale applied to the file's coordinates
    /// SDF node spacing (m); <= 0: the largest extent / kSdfDefaultCells.
    float cell = 0.0f;
    /// Largest SDF accepted (bytes); only tests lower it.
    long long max_sdf_bytes = 0;  // 0 = kMaxSdfBytes
    /// Sum every triangle's solid angle at each node (Jacobson et al.) instead of the
    /// hierarchical approximation (Barill et al.); for tests and the build-time study.
    bool exact_winding = false;
};

/// Builds a collider mesh from polygons (vertex indices into `vertices`): welds equal
/// positions, fans polygons into triangles, drops faces that repeat a vertex (a warning),
/// turns each piece to one orientation, skips zero-area triangles in the distance (a warning)
/// and samples the SDF. What the surface is made of (pieces, open and non-manifold edges,
/// faces turned, thin sheets) is one line of `warnings`, for information: any surface is
/// accepted. Refuses, with a message, non-finite coordinates, no faces (or only zero-area
/// ones) and an SDF above the size limit (naming its size).
Result<ColliderMesh> build_collider_mesh(const std::vector<Vec3>& vertices,
                                         const std::vector<std::vector<int>>& faces,
                                         const ColliderMeshOptions& options = {},
                                         std::vector<std::string>* warnings = nullptr);

/// Exact signed distance from a point to a collider mesh's surface (negative inside):
/// nearest triangle through a bounding-volume hierarchy, inside by the generalized winding
/// number (its fast hierarchical form, as the SDF build uses). Slow next to the SDF; for
/// tests, checks and the SDF build itself. A thin sheet's shell is not included.
class MeshDistance {
public:
    /// Indexes the mesh (kept by reference: it must outlive this object).
    explicit MeshDistance(const ColliderMesh& mesh);
    ~MeshDistance();
    /// Not copyable.
    MeshDistance(const MeshDistance&) = delete;
    /// Not copyable.
    MeshDistance& operator=(const MeshDistance&) = delete;
    /// Signed distance of `p` (mesh frame).
    float signed_distance(Vec3 p) const;
    /// Unsigned distance to the nearest triangle.
    float distance(Vec3 p) const;
    /// True when the winding number at `p` is >= 0.5.
    bool inside(Vec3 p) const;
    /// The generalized winding number at `p`, hierarchical (Barill et al. 2018).
    double winding_number(Vec3 p) const;
    /// The generalized winding number at `p`, summed over every triangle.
    double exact_winding_number(Vec3 p) const;
    /// Inside by the parity of ray crossings (a majority of three rays): right only for a
    /// closed surface; kept to check the winding number against.
    bool inside_by_ray_parity(Vec3 p) const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

/// Signed distance of a world point to a collider (negative inside; for a mesh, through its
/// SDF as the solver sees it; +infinity-like far from a mesh's SDF box).
float collider_distance(const Collider& c, Vec3 p);

/// Self-collision radius used for `model`: `radius` if > 0, else half the mean rest length
/// of its stretch constraints (all constraints if it has none; 0.005 m if none at all).
float effective_collision_radius(const ClothModel& model, float radius);
/// The cloth's size: the largest extent of its rest positions' bounding box (m).
float cloth_extent(const ClothModel& model);
/// "" or why `radius` cannot be used with `model` (not finite, <= 0, larger than the cloth).
std::string validate_collision_radius(const ClothModel& model, float radius);

/// Interpenetration measure: pairs of particles closer than `distance` that were farther
/// apart than the self-collision contact distance (2 `radius`, with its rest exclusion) in the
/// model's rest positions, i.e. the pairs self-collision is meant to keep apart.
long long count_close_pairs(const ClothModel& model, const std::vector<Vec3>& x, float radius, float distance);

}  // namespace drape
