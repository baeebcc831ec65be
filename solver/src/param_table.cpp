// The parameter table (param_table.h): one entry per scene-file key, in file order. A new
// SceneDesc or SimParams field that users set is one entry here; CONTRIBUTING.md says what
// else it may need.
#include "drape/param_table.h"

#include <climits>
#include <stdexcept>

namespace drape {

namespace {

constexpr int kStretch = static_cast<int>(ConstraintType::Stretch);
constexpr int kShear = static_cast<int>(ConstraintType::Shear);
constexpr int kBending = static_cast<int>(ConstraintType::Bending);

// Ranges, as the checks read them.
ParamRange closed(double lo, double hi) { return {lo, hi, false, false, false}; }
ParamRange open_closed(double lo, double hi) { return {lo, hi, true, false, false}; }
ParamRange at_least(double lo) { return {lo, 1e300, false, false, false}; }
ParamRange within(double m) { return {-m, m, false, false, false}; }  // each component's |x| <= m
ParamRange length_at_most(double m) { return {0.0, m, false, false, true}; }
ParamRange any_finite() { return {}; }

// An entry built a field at a time: entry(...) with the required fields, then what it adds.
struct Entry {
    ParamSpec p;
    Entry cli(const char* flag, ParamCli how = ParamCli::Value) const {
        Entry e = *this;
        e.p.flag = flag;
        e.p.cli = how;
        return e;
    }
    Entry slider(const char* label, float lo, float hi) const {
        Entry e = *this;
        e.p.label = label;
        e.p.slider_lo = lo;
        e.p.slider_hi = hi;
        return e;
    }
    Entry cloth(ParamCloth c) const {
        Entry e = *this;
        e.p.cloth = c;
        return e;
    }
    Entry air() const {
        Entry e = *this;
        e.p.air = true;
        return e;
    }
    Entry shown_default(const char* text) const {
        Entry e = *this;
        e.p.default_doc = text;
        return e;
    }
};

Entry entry(const char* key, ParamRef (*ref)(SceneDesc&), const char* what, const char* unit, const char* help,
            ParamRange range = any_finite()) {
    ParamSpec p{};
    p.key = key;
    p.ref = ref;
    p.what = what;
    p.unit = unit;
    p.help = help;
    p.range = range;
    return Entry{p};
}

// Where a value lives: a function of the scene, written once per entry.
#define DRAPE_AT(place) [](SceneDesc& s) -> ParamRef { return place; }

constexpr double kExtent = kMaxSceneExtent;

// The cloth: its source, pins and how it starts.
std::vector<Entry> cloth_entries() {
    const double extent = kExtent;
    return {
        entry("cloth.grid", DRAPE_AT(&s.grid), "the grid", "cells", "grid cells: N or NXxNY (files: [NX, NY]), of the spacing")
            .cloth(ParamCloth::Grid).cli("--grid", ParamCli::Custom)
            .shown_default("500x500 where CUDA runs, else 100x100"),
        entry("cloth.mesh", DRAPE_AT(ParamPath{&s.mesh_path}), "the mesh", "",
              "Wavefront OBJ cloth instead of a grid (files: relative to the file)")
            .cloth(ParamCloth::Mesh).cli("--mesh", ParamCli::Custom).shown_default("none"),
        entry("cloth.spacing", DRAPE_AT(&s.grid.spacing), "the grid spacing", "m", "grid cell size",
              closed(kMinGridSpacing, kMaxGridSpacing))
            .cloth(ParamCloth::Grid).cli("--spacing").shown_default("0.01 (0.05 on the CPU's 100x100)"),
        entry("cloth.height", DRAPE_AT(&s.grid.height), "the cloth's height", "m", "height of the cloth at the start"),
        entry("cloth.mesh_width", DRAPE_AT(&s.mesh_width), "the mesh width", "m",
              "the mesh is scaled to this width (0 keeps the file's size)", at_least(0.0))
            .cloth(ParamCloth::Mesh),
        entry("cloth.pins", DRAPE_AT((ParamPins{&s.pins, &s.pin_list})), "the pins", "",
              "none, corners (grid: two corners; mesh: highest vertices) or particle indices (files: [i, j, ...]; "
              "--pin I,J,...)")
            .cli("--pins, --pin", ParamCli::Custom),
        entry("cloth.folds", DRAPE_AT(&s.fold.folds), "the folds", "",
              "start folded like an accordion along x with this many folds", closed(0, kMaxFolds))
            .cli("--folds"),
        entry("cloth.fold_gap", DRAPE_AT(&s.fold.gap), "the fold gap", "m", "distance between the folded layers",
              open_closed(0.0, extent))
            .cli("--fold-gap"),
        entry("cloth.copies", DRAPE_AT(&s.copies.count), "the number of cloths", "",
              "cloths in the scene, each moved by the copy offset and turned by the copy turn", closed(1, kMaxCopies))
            .cli("--copies"),
        entry("cloth.copy_offset", DRAPE_AT(&s.copies.offset), "the copy offset", "m",
              "X,Y,Z from one copy to the next", within(extent))
            .cli("--copy-offset"),
        entry("cloth.copy_turn", DRAPE_AT(&s.copies.turn_deg), "the copy turn", "degrees",
              "turn about the vertical from one copy to the next")
            .cli("--copy-turn"),
    };
}

// The built-in colliders, the colliders, gravity, compliance and contacts.
std::vector<Entry> contact_entries() {
    const double extent = kExtent;
    return {
        entry("sphere.on", DRAPE_AT(&s.params.sphere), "the sphere", "", "the built-in sphere collider")
            .cli("--no-sphere", ParamCli::NoFlag),
        entry("sphere.center", DRAPE_AT(&s.params.sphere_center), "the sphere centre", "m", "the sphere's centre",
              within(extent)),
        entry("sphere.radius", DRAPE_AT(&s.params.sphere_radius), "the sphere radius", "m", "the sphere's radius",
              closed(0.0, extent))
            .slider("radius", 0.1f, 2.0f),
        entry("ground.on", DRAPE_AT(&s.params.ground), "the ground", "", "collide with the plane y = 0"),
        entry("colliders", DRAPE_AT(ParamColliders{&s.params.colliders}), "the colliders", "",
              "spheres, boxes, capsules and OBJ meshes, up to 64 (below)")
            .cli("--collider, --box, --capsule", ParamCli::Custom).shown_default("none"),
        entry("gravity", DRAPE_AT(&s.params.gravity), "gravity", "m/s^2", "gravity X,Y,Z", within(kMaxGravity)),
        entry("compliance.stretch", DRAPE_AT(&s.params.compliance[kStretch]), "the stretch compliance", "m/N",
              "XPBD compliance of the stretch constraints (0 = hard)", at_least(0.0))
            .cli("--compliance", ParamCli::Custom),
        entry("compliance.shear", DRAPE_AT(&s.params.compliance[kShear]), "the shear compliance", "m/N",
              "XPBD compliance of the shear constraints (0 = hard)", at_least(0.0))
            .cli("--compliance", ParamCli::Custom),
        entry("compliance.bending", DRAPE_AT(&s.params.compliance[kBending]), "the bending compliance", "m/N",
              "XPBD compliance of the bending constraints (0 = hard)", at_least(0.0))
            .cli("--compliance", ParamCli::Custom),
        entry("contact.friction", DRAPE_AT(&s.params.friction), "friction", "",
              "contact friction (sphere, ground, colliders, self)", closed(0.0, 1.0))
            .cli("--friction").slider("friction", 0.0f, 1.0f),
        entry("contact.thickness", DRAPE_AT(&s.params.thickness), "the thickness", "m",
              "contact thickness (sphere, ground, colliders)", closed(0.0, extent))
            .cli("--thickness").slider("thickness", 0.0f, 0.05f),
        entry("contact.self_collision", DRAPE_AT(&s.params.self_collision), "self-collision", "",
              "keep the cloth from passing through itself")
            .cli("--self-collision", ParamCli::Flag),
        entry("contact.collision_radius", DRAPE_AT(ParamRadius{&s.params.collision_radius}), "the collision radius", "m",
              "self-collision particle radius, or auto: half the cloth's mean edge")
            .cli("--collision-radius", ParamCli::Custom).shown_default("auto"),
    };
}

// The air and tearing.
std::vector<Entry> air_entries() {
    return {
        entry("air.on", DRAPE_AT(&s.params.air.on), "the air", "",
              "air drag and lift on the cloth, in still air unless the wind says otherwise")
            .cli("--air", ParamCli::Flag).air(),
        entry("air.wind", DRAPE_AT(&s.params.air.wind), "the wind", "m/s", "wind velocity X,Y,Z (turns the air on)",
              length_at_most(kMaxWindSpeed))
            .cli("--wind").air(),
        entry("air.gust", DRAPE_AT(&s.params.air.gust), "the gust strength", "",
              "gust strength: the wind's speed varies by +-this fraction", closed(0.0, 1.0))
            .cli("--gust").air(),
        entry("air.gust_period", DRAPE_AT(&s.params.air.gust_period), "the gust period", "s", "gust time scale",
              open_closed(0.0, 1000.0))
            .cli("--gust-period").air(),
        entry("air.gust_seed", DRAPE_AT(&s.params.air.seed), "the gust seed", "",
              "seed of the gusts (same seed, same gusts)", closed(0, INT_MAX))
            .cli("--gust-seed").air(),
        entry("air.drag", DRAPE_AT(&s.params.air.drag), "the air drag coefficient", "",
              "drag coefficient of the cloth face-on", closed(0.0, 10.0))
            .cli("--air-drag").air(),
        entry("air.lift", DRAPE_AT(&s.params.air.lift), "the air lift coefficient", "",
              "lift coefficient of the cloth (peak at 45 degrees)", closed(0.0, 10.0))
            .cli("--air-lift").air(),
        entry("air.density", DRAPE_AT(&s.params.air.density), "the air density", "kg/m^3", "density of the air",
              closed(0.0, 1000.0)),
        entry("air.cloth_density", DRAPE_AT(&s.params.air.cloth_density), "the cloth density", "kg/m^2",
              "the cloth's mass per area (for the air)", closed(1e-3f, 100.0))
            .cli("--cloth-density").air(),
        entry("tear.strain", DRAPE_AT(&s.params.tear_strain), "the tear strain", "",
              "tear where a stretch constraint stretches past this fraction of its rest length (0.5 = 50 %; 0 = never)",
              closed(0.0, kMaxTearStrain))
            .cli("--tear"),
    };
}

// The mouse drag (the viewer's; Simulation::grab and drag_to).
std::vector<Entry> drag_entries() {
    return {
        entry("drag.compliance", DRAPE_AT(&s.params.drag_compliance), "the drag compliance", "m/N",
              "XPBD compliance of the mouse drag's attachment (0 = hard)", at_least(0.0))
            .cli("--drag-compliance"),
        entry("drag.speed", DRAPE_AT(&s.params.drag_speed), "the drag speed", "m/s",
              "fastest the mouse drag's anchor follows the pointer", open_closed(0.0, kMaxDragSpeed))
            .cli("--drag-speed"),
        entry("drag.damping", DRAPE_AT(&s.params.drag_damping), "the drag damping", "1/s",
              "rate the dragged cloth's mean velocity follows the pointer's (0 = undamped)",
              closed(0.0, kMaxDragDamping))
            .cli("--drag-damping"),
    };
}

// The step and the solve.
std::vector<Entry> solve_entries() {
    return {
        entry("step.frame_dt", DRAPE_AT(&s.params.frame_dt), "the frame step", "s",
              "frame step, split into the substeps", open_closed(0.0, kMaxFrameDt))
            .cli("--dt"),
        entry("step.substeps", DRAPE_AT(&s.params.substeps), "substeps", "", "substeps per frame",
              closed(1, kMaxSubsteps))
            .cli("--substeps").slider("substeps", 1.0f, 100.0f),
        entry("solve.mode", DRAPE_AT(&s.solve.mode), "the mode", "", "jacobi, coloring, hybrid, seed, tiled or auto (tiled on cuda, hybrid on the CPU)")
            .cli("--mode", ParamCli::Custom),
        entry("solve.backend", DRAPE_AT(&s.solve.backend), "the backend", "",
              "auto, serial, omp or cuda (auto: cuda where usable, else omp)")
            .cli("--backend", ParamCli::Custom),
        entry("solve.jacobi_scale", DRAPE_AT(&s.params.jacobi_scale), "the Jacobi scale", "", "Jacobi relaxation",
              open_closed(0.0, kMaxJacobiScale))
            .cli("--jacobi-scale").slider("Jacobi scale", 0.05f, kMaxJacobiScale),
        entry("solve.hybrid_fraction", DRAPE_AT(&s.solve.hybrid_fraction), "the hybrid threshold", "",
              "hybrid: colors holding at least this fraction of all constraints stay colored", closed(0.0, 1.0))
            .cli("--hybrid-fraction").slider("hybrid threshold", 0.0f, 0.2f),
        entry("solve.tile_size", DRAPE_AT(&s.solve.tile_size), "the tile size", "",
              "tiled: particles along a tile's side", closed(kMinTileSize, kMaxTileSize))
            .cli("--tile-size"),
        entry("solve.tethers", DRAPE_AT(&s.params.tethers), "tethers", "",
              "keep every particle within its rest distance of its nearest pin")
            .cli("--tethers", ParamCli::OnOff),
    };
}

std::vector<ParamSpec> build_table() {
    std::vector<ParamSpec> out;
    for (const auto& group : {cloth_entries(), contact_entries(), air_entries(), drag_entries(), solve_entries()})
        for (const Entry& e : group) out.push_back(e.p);
    return out;
}

#undef DRAPE_AT

}  // namespace

const std::vector<ParamSpec>& param_table() {
    static const std::vector<ParamSpec> table = build_table();
    return table;
}

const ParamSpec* find_param(const std::string& key) {
    for (const ParamSpec& p : param_table())
        if (key == p.key) return &p;
    return nullptr;
}

const ParamSpec* find_param_flag(const std::string& flag) {
    for (const ParamSpec& p : param_table())
        if (p.flag && flag == p.flag) return &p;
    return nullptr;
}

const ParamSpec& param(const char* key) {
    const ParamSpec* p = find_param(key);
    if (!p) throw std::logic_error(std::string("no parameter ") + key);
    return *p;
}

ParamRef param_ref(const ParamSpec& p, const SceneDesc& s) {
    return p.ref(const_cast<SceneDesc&>(s));  // the refs only point; callers of this overload read
}

}  // namespace drape
