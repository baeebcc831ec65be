#include "cli/scene_options.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>

namespace drape {

namespace {

std::string joined(const std::vector<std::string>& names, const char* separator) {
    std::string out;
    for (const std::string& n : names) out += (out.empty() ? "" : separator) + n;
    return out;
}

std::vector<std::string> backend_choices() {
    std::vector<std::string> names = {"auto"};
    for (const std::string& b : backend_names()) names.push_back(b);
    return names;
}

std::vector<std::string> mode_names() {
    std::vector<std::string> names;
    for (SolveMode m : solve_modes()) names.push_back(to_string(m));
    return names;
}

bool parse_positive_int(const std::string& s, long long& out) {
    if (s.empty() || s.size() > 9) return false;
    for (char ch : s)
        if (ch < '0' || ch > '9') return false;
    out = std::strtoll(s.c_str(), nullptr, 10);
    return out >= 1;
}

std::string check_numbers(const SceneOptions& o) {
    if (o.frames < 0) return "--frames must be >= 0";
    if (o.frames > kMaxFrames) return "--frames must be at most " + std::to_string(kMaxFrames);
    if (o.substeps < 1) return "--substeps must be >= 1";
    if (o.substeps > 10000) return "--substeps must be <= 10000";
    if (!std::isfinite(o.dt) || !(o.dt > 0.0) || o.dt > 1.0) return "--dt must be a finite number in (0, 1] seconds";
    if (o.threads < 0 || o.threads > 1024) return "--threads must be in 0..1024";
    if (!std::isfinite(o.jacobi_scale) || !(o.jacobi_scale > 0.0) || o.jacobi_scale > 1.0)
        return "--jacobi-scale must be a finite number in (0, 1]";
    if (!std::isfinite(o.hybrid_fraction) || o.hybrid_fraction > 1.0 || o.hybrid_fraction < 0.0)
        return "--hybrid-fraction must be a finite number in [0, 1]";
    const std::string backend = check_backend_option(o.backend);
    if (!backend.empty()) return backend;
    if (o.pins != "none" && o.pins != "corners") return "unknown --pins '" + o.pins + "' (choose none or corners)";
    if (!o.grid.empty() && !o.mesh.empty()) return "--grid and --mesh exclude each other";
    if (!std::isfinite(o.spacing) || !(o.spacing >= 1e-4) || o.spacing > 1.0)
        return "--spacing must be a finite number in [0.0001, 1] m";
    if (!o.mesh.empty() && !o.default_spacing()) return "--spacing applies to grids, not to --mesh";
    return "";
}

bool all_finite(const std::vector<float>& v) {
    for (float f : v)
        if (!std::isfinite(f)) return false;
    return true;
}

// Contacts and the cloth's start: ranges the solver would refuse later, named by option.
std::string check_contacts(const SceneOptions& o) {
    if (o.compliance.size() != static_cast<size_t>(kNumConstraintTypes) || !all_finite(o.compliance) ||
        *std::min_element(o.compliance.begin(), o.compliance.end()) < 0.0f)
        return "--compliance wants 3 finite numbers >= 0: STRETCH,SHEAR,BENDING (m/N)";
    if (!std::isfinite(o.friction) || o.friction < 0.0 || o.friction > 1.0)
        return "--friction must be a finite number in [0, 1]";
    if (!std::isfinite(o.thickness) || o.thickness < 0.0 || o.thickness > 1.0)
        return "--thickness must be a finite number in [0, 1] m";
    if (o.collision_radius && (!std::isfinite(*o.collision_radius) || !(*o.collision_radius > 0.0)))
        return "--collision-radius must be a finite number > 0 (m)";
    for (const std::string& f : o.colliders)
        if (f.empty()) return "--collider wants an OBJ file";
    for (const std::vector<float>& b : o.boxes)
        if ((b.size() != 6 && b.size() != 9) || !all_finite(b))
            return "--box wants 6 or 9 finite numbers: CX,CY,CZ,HX,HY,HZ[,RX,RY,RZ] (m, degrees)";
    for (const std::vector<float>& c : o.capsules)
        if (c.size() != 7 || !all_finite(c)) return "--capsule wants 7 finite numbers: AX,AY,AZ,BX,BY,BZ,R (m)";
    if (o.colliders.size() + o.boxes.size() + o.capsules.size() > static_cast<size_t>(kMaxColliders))
        return "at most " + std::to_string(kMaxColliders) + " colliders (--collider, --box, --capsule)";
    if (o.folds < 0 || o.folds > kMaxFolds) return "--folds must be in 0.." + std::to_string(kMaxFolds);
    if (!std::isfinite(o.fold_gap) || !(o.fold_gap > 0.0) || o.fold_gap > 10.0)
        return "--fold-gap must be a finite number in (0, 10] m";
    if (o.copies < 1 || o.copies > kMaxCopies) return "--copies must be in 1.." + std::to_string(kMaxCopies);
    if (o.copy_offset.size() != 3 || !all_finite(o.copy_offset)) return "--copy-offset wants 3 finite numbers: X,Y,Z (m)";
    if (!std::isfinite(o.copy_turn)) return "--copy-turn must be a finite number (degrees)";
    return "";
}

// Self-collision, the colliders (meshes by file: load_colliders reads them), fold and copies.
void contacts_from_options(const SceneOptions& o, SceneDesc& s) {
    SimParams& p = s.params;
    for (int t = 0; t < kNumConstraintTypes; ++t) p.compliance[t] = o.compliance[static_cast<size_t>(t)];
    p.friction = static_cast<float>(o.friction);
    p.thickness = static_cast<float>(o.thickness);
    p.self_collision = o.self_collision;
    p.collision_radius = o.collision_radius ? static_cast<float>(*o.collision_radius) : 0.0f;
    for (const std::string& f : o.colliders) {
        Collider c;
        c.type = ColliderType::Mesh;
        c.mesh_file = f;
        p.colliders.push_back(c);
    }
    for (const std::vector<float>& b : o.boxes) {
        const Vec3 rot = b.size() == 9 ? Vec3{b[6], b[7], b[8]} : Vec3{};
        p.colliders.push_back(box_collider(Vec3{b[0], b[1], b[2]}, Vec3{b[3], b[4], b[5]}, rot));
    }
    for (const std::vector<float>& c : o.capsules)
        p.colliders.push_back(capsule_collider(Vec3{c[0], c[1], c[2]}, Vec3{c[3], c[4], c[5]}, c[6]));
    s.fold.folds = o.folds;
    s.fold.gap = static_cast<float>(o.fold_gap);
    s.copies.count = o.copies;
    s.copies.offset = Vec3{o.copy_offset[0], o.copy_offset[1], o.copy_offset[2]};
    s.copies.turn_deg = static_cast<float>(o.copy_turn);
}

}  // namespace

std::string check_backend_option(const std::string& name) {
    for (const std::string& b : backend_choices())
        if (name == b) return "";
    return "unknown backend '" + name + "' (choose " + choice_list(backend_choices()) + ")";
}

void add_scene_options(CLI::App* cmd, SceneOptions& o) {
    const CLI::Validator non_empty([](std::string& v) { return v.empty() ? std::string("must not be empty") : ""; },
                                   "NONEMPTY");
    cmd->add_option("--backend", o.backend, joined(backend_choices(), " | ") + " (auto: cuda where usable, else omp)")
        ->capture_default_str();
    cmd->add_option("--mode", o.mode, joined(mode_names(), " | "))->capture_default_str();
    cmd->add_option("--grid", o.grid, "grid cells: N or NXxNY (cells of --spacing)")->check(non_empty);
    cmd->add_option("--spacing", o.spacing, "grid cell size in m")->capture_default_str();
    cmd->add_option("--mesh", o.mesh, "Wavefront OBJ cloth instead of a grid")->check(non_empty);
    cmd->add_option("--pins", o.pins, "none | corners (grid: two corners; mesh: highest vertices)")
        ->capture_default_str();
    cmd->add_option("--frames", o.frames, "frames to simulate")->capture_default_str();
    cmd->add_option("--substeps", o.substeps, "substeps per frame")->capture_default_str();
    cmd->add_option("--dt", o.dt, "frame step in seconds, split into the substeps")->capture_default_str();
    cmd->add_option("--threads", o.threads, "omp threads (0 = automatic: up to all cores, fewer while measured faster)")->capture_default_str();
    cmd->add_option("--jacobi-scale", o.jacobi_scale, "Jacobi scale s in (0, 1]")->capture_default_str();
    cmd->add_option("--hybrid-fraction", o.hybrid_fraction,
                    "hybrid: colors holding at least this fraction of all constraints stay colored")
        ->capture_default_str();
    cmd->add_flag("--no-sphere", o.no_sphere, "remove the sphere");
    cmd->add_option("--compliance", o.compliance, "XPBD compliance STRETCH,SHEAR,BENDING in m/N (0 = hard)")
        ->delimiter(',')
        ->capture_default_str();
    cmd->add_option("--friction", o.friction, "contact friction in [0, 1] (sphere, ground, colliders, self)")
        ->capture_default_str();
    cmd->add_option("--thickness", o.thickness, "contact thickness in m (sphere, ground, colliders)")
        ->capture_default_str();
    cmd->add_flag("--self-collision", o.self_collision, "keep the cloth from passing through itself");
    cmd->add_option("--collision-radius", o.collision_radius,
                    "self-collision particle radius in m (default: half the cloth's mean edge)");
    cmd->add_option("--collider", o.colliders, "a closed OBJ mesh as a collider, at its file's coordinates (repeatable)");
    cmd->add_option("--box", o.boxes, "box collider CX,CY,CZ,HX,HY,HZ[,RX,RY,RZ]: centre, half sizes (m), rotation "
                                      "about x, y, z (degrees) (repeatable)")
        ->delimiter(',');
    cmd->add_option("--capsule", o.capsules, "capsule collider AX,AY,AZ,BX,BY,BZ,R: segment ends and radius (m) "
                                             "(repeatable)")
        ->delimiter(',');
    cmd->add_option("--folds", o.folds, "start folded like an accordion along x with this many folds")
        ->capture_default_str();
    cmd->add_option("--fold-gap", o.fold_gap, "distance between the folded layers in m")->capture_default_str();
    cmd->add_option("--copies", o.copies, "cloths in the scene, each moved by --copy-offset and turned by --copy-turn")
        ->capture_default_str();
    cmd->add_option("--copy-offset", o.copy_offset, "X,Y,Z from one copy to the next (m)")
        ->delimiter(',')
        ->capture_default_str();
    cmd->add_option("--copy-turn", o.copy_turn, "degrees about the vertical from one copy to the next")
        ->capture_default_str();
}

Result<GridSpec> parse_grid(const std::string& text, int default_n) {
    GridSpec g;
    g.nx = g.ny = default_n;
    if (text.empty()) return g;
    const size_t x = text.find_first_of("xX");
    long long nx = 0, ny = 0;
    bool ok = x == std::string::npos ? parse_positive_int(text, nx) && (ny = nx, true)
                                     : parse_positive_int(text.substr(0, x), nx) &&
                                           parse_positive_int(text.substr(x + 1), ny);
    if (!ok) return Result<GridSpec>::failure("--grid '" + text + "': expected N or NXxNY with whole numbers >= 1");
    if ((nx + 1) * (ny + 1) > kMaxParticles)
        return Result<GridSpec>::failure("--grid " + text + ": " + std::to_string((nx + 1) * (ny + 1)) +
                                         " particles is above the limit of " + std::to_string(kMaxParticles));
    g.nx = static_cast<int>(nx);
    g.ny = static_cast<int>(ny);
    return g;
}

Result<SceneDesc> scene_from_options(const SceneOptions& o, int default_grid) {
    using R = Result<SceneDesc>;
    std::string err = check_numbers(o);
    if (err.empty()) err = check_contacts(o);
    if (!err.empty()) return R::failure(err);
    Result<SolveMode> mode = parse_mode(o.mode);
    if (!mode) return R::failure(mode.error());
    Result<GridSpec> grid = parse_grid(o.grid, default_grid);
    if (!grid) return R::failure(grid.error());

    SceneDesc s;
    s.grid = grid.value();
    s.grid.spacing = static_cast<float>(o.spacing);
    s.mesh_path = o.mesh;
    s.pins = o.pins == "corners" ? Pins::TopCorners : Pins::None;
    s.params.frame_dt = static_cast<float>(o.dt);
    s.params.substeps = o.substeps;
    s.params.jacobi_scale = static_cast<float>(o.jacobi_scale);
    s.params.sphere = !o.no_sphere;
    contacts_from_options(o, s);
    SimParams unread = s.params;  // the mesh colliders are checked as load_colliders reads them
    unread.colliders.erase(std::remove_if(unread.colliders.begin(), unread.colliders.end(),
                                          [](const Collider& c) { return c.type == ColliderType::Mesh; }),
                           unread.colliders.end());
    err = validate_params(unread);
    if (!err.empty()) return R::failure(err);
    s.solve.mode = mode.value();
    s.solve.hybrid_fraction = static_cast<float>(o.hybrid_fraction);
    s.solve.backend = o.backend;
    s.solve.options.threads = o.threads;
    return s;
}

}  // namespace drape
