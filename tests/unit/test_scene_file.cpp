// Scene files: every key read and written, the round trip bit for bit, bad input refused with
// one line naming the key, and the example scenes in assets/scenes.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>

#include <unistd.h>

#include "drape/mesh.h"
#include "drape/scene_file.h"

namespace drape {
namespace {

namespace fs = std::filesystem;

// A scene with every value off its default, so a key that is not read or not written shows.
SceneDesc unusual_scene() {
    SceneDesc s;
    s.grid.nx = 17;
    s.grid.ny = 9;
    s.grid.spacing = 0.0123f;
    s.grid.height = 1.7f;
    s.pins = Pins::TopCorners;
    s.params.sphere = false;
    s.params.sphere_center = Vec3{0.1f, 1.25f, -0.3f};
    s.params.sphere_radius = 0.37f;
    s.params.ground = false;
    s.params.gravity = Vec3{0.5f, -9.81f, 0.25f};
    s.params.compliance[0] = 1e-7f;
    s.params.compliance[1] = 2e-6f;
    s.params.compliance[2] = 3e-5f;
    s.params.friction = 0.3f;
    s.params.thickness = 0.004f;
    s.params.frame_dt = 1.0f / 50.0f;
    s.params.substeps = 17;
    s.params.jacobi_scale = 0.35f;
    s.solve.mode = SolveMode::Coloring;
    s.solve.backend = "serial";
    s.solve.hybrid_fraction = 0.05f;
    s.solve.tile_size = 23;
    s.params.tethers = false;  // not the default
    s.fold.folds = 3;
    s.fold.gap = 0.07f;
    s.copies.count = 2;
    s.copies.offset = Vec3{0.1f, 0.35f, -0.2f};
    s.copies.turn_deg = 30.5f;
    s.params.self_collision = true;
    s.params.collision_radius = 0.0123f;
    Collider mesh;
    mesh.type = ColliderType::Mesh;
    mesh.mesh_file = "/abs/colliders/table.obj";
    mesh.center = Vec3{0.2f, 0.01f, -0.3f};
    mesh.rotation_deg = Vec3{1.0f, 90.0f, -2.5f};
    mesh.mesh_scale = 0.7f;
    s.params.colliders = {sphere_collider(Vec3{1.0f, 0.3f, 0.1f}, 0.33f),
                          box_collider(Vec3{-0.5f, 0.2f, 0.4f}, Vec3{0.3f, 0.2f, 0.1f}, Vec3{0.0f, 30.0f, 12.5f}),
                          capsule_collider(Vec3{-1.0f, 0.2f, 0.0f}, Vec3{1.0f, 0.25f, 0.1f}, 0.07f), mesh};
    return s;
}

void expect_same_vec(Vec3 a, Vec3 b, const std::string& what) {
    EXPECT_EQ(a.x, b.x) << what;
    EXPECT_EQ(a.y, b.y) << what;
    EXPECT_EQ(a.z, b.z) << what;
}

// Every field a file holds of each collider (the mesh itself is not in the file).
void expect_same_colliders(const std::vector<Collider>& a, const std::vector<Collider>& b) {
    ASSERT_EQ(a.size(), b.size());
    for (size_t k = 0; k < a.size(); ++k) {
        const std::string what = "collider " + std::to_string(k + 1);
        EXPECT_EQ(a[k].type, b[k].type) << what;
        expect_same_vec(a[k].center, b[k].center, what + " center");
        expect_same_vec(a[k].rotation_deg, b[k].rotation_deg, what + " rotation");
        expect_same_vec(a[k].half_extents, b[k].half_extents, what + " half extents");
        expect_same_vec(a[k].a, b[k].a, what + " a");
        expect_same_vec(a[k].b, b[k].b, what + " b");
        EXPECT_EQ(a[k].radius, b[k].radius) << what;
        EXPECT_EQ(a[k].mesh_file, b[k].mesh_file) << what;
        EXPECT_EQ(a[k].mesh_scale, b[k].mesh_scale) << what;
    }
}

// Field by field, bitwise for floats (the file must give back the same bits).
void expect_same(const SceneDesc& a, const SceneDesc& b) {
    EXPECT_EQ(a.grid.nx, b.grid.nx);
    EXPECT_EQ(a.grid.ny, b.grid.ny);
    EXPECT_EQ(a.grid.spacing, b.grid.spacing);
    EXPECT_EQ(a.grid.height, b.grid.height);
    EXPECT_EQ(a.mesh_path, b.mesh_path);
    EXPECT_EQ(a.mesh_width, b.mesh_width);
    EXPECT_EQ(a.pins, b.pins);
    if (a.pins == Pins::Listed) {
        EXPECT_EQ(a.pin_list, b.pin_list);
    }
    const SimParams &p = a.params, &q = b.params;
    EXPECT_EQ(p.sphere, q.sphere);
    EXPECT_EQ(p.sphere_center.x, q.sphere_center.x);
    EXPECT_EQ(p.sphere_center.y, q.sphere_center.y);
    EXPECT_EQ(p.sphere_center.z, q.sphere_center.z);
    EXPECT_EQ(p.sphere_radius, q.sphere_radius);
    EXPECT_EQ(p.ground, q.ground);
    EXPECT_EQ(p.gravity.x, q.gravity.x);
    EXPECT_EQ(p.gravity.y, q.gravity.y);
    EXPECT_EQ(p.gravity.z, q.gravity.z);
    for (int t = 0; t < kNumConstraintTypes; ++t) EXPECT_EQ(p.compliance[t], q.compliance[t]) << t;
    EXPECT_EQ(p.friction, q.friction);
    EXPECT_EQ(p.thickness, q.thickness);
    EXPECT_EQ(p.frame_dt, q.frame_dt);
    EXPECT_EQ(p.substeps, q.substeps);
    EXPECT_EQ(p.jacobi_scale, q.jacobi_scale);
    EXPECT_EQ(a.solve.mode, b.solve.mode);
    EXPECT_EQ(a.solve.backend, b.solve.backend);
    EXPECT_EQ(a.solve.hybrid_fraction, b.solve.hybrid_fraction);
    EXPECT_EQ(a.solve.tile_size, b.solve.tile_size);
    EXPECT_EQ(p.tethers, q.tethers);
    EXPECT_EQ(a.fold.folds, b.fold.folds);
    EXPECT_EQ(a.fold.gap, b.fold.gap);
    EXPECT_EQ(a.copies.count, b.copies.count);
    expect_same_vec(a.copies.offset, b.copies.offset, "copy offset");
    EXPECT_EQ(a.copies.turn_deg, b.copies.turn_deg);
    EXPECT_EQ(p.self_collision, q.self_collision);
    EXPECT_EQ(p.collision_radius, q.collision_radius);
    expect_same_colliders(p.colliders, q.colliders);
}

TEST(SceneFile, GridRoundTripIsExact) {
    const SceneDesc s = unusual_scene();
    const std::string text = write_scene_file(s);
    Result<SceneDesc> back = parse_scene_file(text);
    ASSERT_TRUE(back.ok()) << back.error() << "\n" << text;
    expect_same(s, back.value());
    EXPECT_EQ(write_scene_file(back.value()), text);
    // Read over a different base: every key comes from the file, none from the base.
    SceneDesc other;
    other.mesh_path = "/elsewhere.obj";
    other.params.substeps = 3;
    other.params.colliders = {box_collider(Vec3{}, Vec3{1, 1, 1})};  // replaced by the file's
    Result<SceneDesc> over = parse_scene_file(text, other);
    ASSERT_TRUE(over.ok()) << over.error();
    expect_same(s, over.value());
}

TEST(SceneFile, EveryKeyIsWrittenForItsCloth) {
    SceneDesc grid = unusual_scene();
    SceneDesc mesh = unusual_scene();
    mesh.mesh_path = "/abs/cloth.obj";
    mesh.mesh_width = 1.5f;
    mesh.grid = GridSpec();  // a mesh's file has no grid keys: the base's grid stays
    mesh.grid.height = 1.7f;
    std::vector<std::string> grid_keys, mesh_keys;
    ASSERT_TRUE(parse_scene_file(write_scene_file(grid), SceneDesc(), &grid_keys).ok());
    Result<SceneDesc> m = parse_scene_file(write_scene_file(mesh), SceneDesc(), &mesh_keys);
    ASSERT_TRUE(m.ok()) << m.error();
    expect_same(mesh, m.value());
    for (const std::string& k : scene_file_keys()) {
        const bool in_grid = std::find(grid_keys.begin(), grid_keys.end(), k) != grid_keys.end();
        const bool in_mesh = std::find(mesh_keys.begin(), mesh_keys.end(), k) != mesh_keys.end();
        EXPECT_TRUE(in_grid || in_mesh) << k << " is never written";
        EXPECT_EQ(in_grid && in_mesh, k != "cloth.grid" && k != "cloth.spacing" && k != "cloth.mesh" &&
                                          k != "cloth.mesh_width")
            << k;
    }
}

TEST(SceneFile, ContactsAndTheStartRoundTrip) {
    // The automatic radius is written as "auto"; no colliders as an empty list.
    SceneDesc plain;
    const std::string text = write_scene_file(plain);
    EXPECT_NE(text.find("\"collision_radius\": \"auto\""), std::string::npos) << text;
    EXPECT_NE(text.find("\"colliders\": []"), std::string::npos) << text;
    Result<SceneDesc> back = parse_scene_file(text, unusual_scene());
    ASSERT_TRUE(back.ok()) << back.error();
    EXPECT_EQ(back.value().params.collision_radius, 0.0f);
    EXPECT_TRUE(back.value().params.colliders.empty()) << "an empty list replaces the base's";
    // A collider's absent fields keep a fresh Collider's values; "type" alone is a collider.
    Result<SceneDesc> s = parse_scene_file(
        "{\"colliders\": [{\"type\": \"box\", \"center\": [0, 0.5, 0]}, {\"type\": \"capsule\"},"
        " {\"type\": \"mesh\", \"file\": \"t.obj\", \"scale\": 2}],"
        " \"contact\": {\"self_collision\": true, \"collision_radius\": 0.02}}");
    ASSERT_TRUE(s.ok()) << s.error();
    const std::vector<Collider>& c = s.value().params.colliders;
    ASSERT_EQ(c.size(), 3u);
    Collider box;
    box.type = ColliderType::Box;
    box.center = Vec3{0.0f, 0.5f, 0.0f};
    Collider capsule;
    capsule.type = ColliderType::Capsule;
    Collider mesh;
    mesh.type = ColliderType::Mesh;
    mesh.mesh_file = "t.obj";
    mesh.mesh_scale = 2.0f;
    expect_same_colliders(c, {box, capsule, mesh});
    EXPECT_FALSE(c[2].mesh) << "parsing reads no mesh";
    EXPECT_TRUE(s.value().params.self_collision);
    EXPECT_EQ(s.value().params.collision_radius, 0.02f);
    // One collider a line, in the written order of its fields.
    const std::string written = write_scene_file(unusual_scene());
    EXPECT_NE(written.find("    {\"type\": \"box\", \"center\": [-0.5,0.2,0.4], \"half_extents\": [0.3,0.2,0.1], "
                           "\"rotation\": [0.0,30.0,12.5]},\n"),
              std::string::npos)
        << written;
}

TEST(SceneFile, AbsentKeysKeepTheBaseAndCommentsAreAllowed) {
    SceneDesc base = unusual_scene();
    Result<SceneDesc> s = parse_scene_file("// only the radius\n{\"sphere\": {\"radius\": 0.9} /* m */}", base);
    ASSERT_TRUE(s.ok()) << s.error();
    SceneDesc want = base;
    want.params.sphere_radius = 0.9f;
    expect_same(want, s.value());
    Result<SceneDesc> n = parse_scene_file("{\"cloth\": {\"grid\": 12}}");
    ASSERT_TRUE(n.ok()) << n.error();
    EXPECT_EQ(n.value().grid.nx, 12);
    EXPECT_EQ(n.value().grid.ny, 12);
}

// The message of a refused file: one line that contains `needle`.
void expect_refused(const std::string& text, const std::string& needle) {
    Result<SceneDesc> s = parse_scene_file(text);
    ASSERT_FALSE(s.ok()) << text;
    EXPECT_NE(s.error().find(needle), std::string::npos) << "'" << s.error() << "' lacks '" << needle << "'";
    EXPECT_EQ(s.error().find('\n'), std::string::npos) << s.error();
}

// cloth.pins as a list of particle indices: written as the list, read back as it was, built as
// those particles pinned and no others; bad lists refused naming the key.
TEST(SceneFile, PinListsRoundTripAndPinThoseParticles) {
    SceneDesc s = unusual_scene();
    s.pins = Pins::Listed;
    s.pin_list = {0, 17, 359, 5};  // 18 x 10 particles a copy, two copies: 0..359
    const std::string text = write_scene_file(s);
    EXPECT_NE(text.find("\"pins\": [0,17,359,5]"), std::string::npos) << text;
    Result<SceneDesc> back = parse_scene_file(text);
    ASSERT_TRUE(back.ok()) << back.error() << "\n" << text;
    expect_same(s, back.value());
    EXPECT_EQ(write_scene_file(back.value()), text);
    SceneDesc flat = back.value();
    flat.fold.folds = 0;
    auto cloth = build_cloth(flat);
    ASSERT_TRUE(cloth.ok()) << cloth.error();
    EXPECT_EQ(pinned_particles(cloth.value().inv_mass), (std::vector<int>{0, 5, 17, 359}));
    Result<SceneDesc> none = parse_scene_file("{\"cloth\": {\"grid\": [4, 4], \"pins\": []}}");
    ASSERT_TRUE(none.ok()) << none.error();
    EXPECT_EQ(none.value().pins, Pins::Listed);
    EXPECT_TRUE(pinned_particles(build_cloth(none.value()).value().inv_mass).empty());

    expect_refused("{\"cloth\": {\"grid\": [4, 4], \"pins\": [3, 25]}}",
                   "cloth.pins: pinned particle 25 is beyond the cloth's 25 particles (0..24)");
    expect_refused("{\"cloth\": {\"pins\": [-1]}}", "cloth.pins: pinned particles are indices >= 0 (got -1)");
    expect_refused("{\"cloth\": {\"pins\": [4, 4]}}", "cloth.pins: particle 4 is pinned twice");
    expect_refused("{\"cloth\": {\"pins\": [1.5]}}", "cloth.pins: must be \"none\", \"corners\" or a list");
    expect_refused("{\"cloth\": {\"pins\": 3}}", "cloth.pins: must be \"none\", \"corners\" or a list");
    // A mesh's particles are counted once it is read.
    SceneDesc mesh;
    mesh.mesh_path = std::string(DRAPE_ASSETS_DIR) + "/meshes/disc.obj";
    mesh.pins = Pins::Listed;
    mesh.pin_list = {1000000};
    ASSERT_EQ(validate_scene(mesh), "");
    auto refused = build_cloth(mesh);
    ASSERT_FALSE(refused.ok());
    EXPECT_NE(refused.error().find("cloth.pins (--pin): pinned particle 1000000 is beyond"), std::string::npos)
        << refused.error();
}

TEST(SceneFile, BadInputNamesTheKey) {
    expect_refused("{\"sphere\": {\"radias\": 1}}", "unknown key 'sphere.radias'");
    expect_refused("{\"spheres\": {}}", "unknown key 'spheres'");
    expect_refused("{\"sphere\": 1}", "sphere: must be an object");
    expect_refused("{\"sphere\": {\"radius\": 1, \"radius\": 2}}", "'radius' appears twice");
    expect_refused("{\"sphere\": {\"radius\": \"big\"}}", "sphere.radius: must be a number");
    expect_refused("{\"sphere\": {\"radius\": 1e300}}", "sphere.radius: is out of the float range");
    expect_refused("{\"sphere\": {\"on\": 1}}", "sphere.on: must be true or false");
    expect_refused("{\"sphere\": {\"center\": [0, 1]}}", "sphere.center: must be [x, y, z]");
    expect_refused("{\"step\": {\"substeps\": 30.5}}", "step.substeps: must be a whole number");
    expect_refused("{\"step\": {\"substeps\": 99999999999}}", "step.substeps: is out of range");
    expect_refused("{\"cloth\": {\"grid\": [10, -1]}}", "cloth.grid: the grid must have at least 1x1 cells");
    expect_refused("{\"cloth\": {\"grid\": [10, \"x\"]}}", "cloth.grid: must be [NX, NY]");
    expect_refused("{\"cloth\": {\"grid\": [5000, 5000]}}", "cloth.grid: a grid of 5000x5000 cells");
    expect_refused("{\"cloth\": {\"grid\": [4, 4], \"mesh\": \"a.obj\"}}", "cloth.grid and cloth.mesh exclude");
    expect_refused("{\"cloth\": {\"mesh\": \"\"}}", "cloth.mesh: must not be empty");
    expect_refused("{\"cloth\": {\"pins\": \"all\"}}", "cloth.pins: unknown pins 'all'");
    expect_refused("{\"solve\": {\"mode\": \"gauss\"}}", "solve.mode:");
    expect_refused("{\"solve\": {\"backend\": \"metal\"}}", "solve.backend: unknown backend 'metal'");
    expect_refused("{\"solve\": {\"hybrid_fraction\": 2}}", "solve.hybrid_fraction:");
    expect_refused("{\"solve\": {\"tile_size\": 2}}", "solve.tile_size: the tile size must be in 4..64");
    expect_refused("{\"solve\": {\"tile_size\": 16.5}}", "solve.tile_size:");
    expect_refused("{\"cloth\": {\"spacing\": 0}}", "cloth.spacing:");
    expect_refused("{\"step\": {\"frame_dt\": 5}}", "step.frame_dt: the frame step must be a finite number in (0, 1] s");
    expect_refused("{\"colliders\": {}}", "colliders: must be an array of colliders");
    expect_refused("{\"colliders\": [1]}", "colliders: collider 1: must be an object");
    expect_refused("{\"colliders\": [{\"center\": [0, 0, 0]}]}", "colliders: collider 1: has no \"type\"");
    expect_refused("{\"colliders\": [{\"type\": 3}]}", "colliders: collider 1: type: must be a string");
    expect_refused("{\"colliders\": [{\"type\": \"sphere\"}, {\"type\": \"cone\"}]}",
                   "colliders: collider 2: type: unknown collider type 'cone' (choose sphere, box, capsule, mesh or plane)");
    expect_refused("{\"colliders\": [{\"type\": \"box\", \"radius\": 1}]}",
                   "colliders: collider 1: unknown field 'radius' (a box has center, half_extents, rotation, motion, attach, resolve)");
    expect_refused("{\"colliders\": [{\"type\": \"capsule\", \"a\": [0, 1]}]}",
                   "colliders: collider 1: a: must be [x, y, z]");
    expect_refused("{\"colliders\": [{\"type\": \"sphere\", \"radius\": \"big\"}]}",
                   "colliders: collider 1: radius: must be a number");
    expect_refused("{\"colliders\": [{\"type\": \"mesh\"}]}", "colliders: collider 1: a mesh needs its \"file\"");
    expect_refused("{\"colliders\": [{\"type\": \"mesh\", \"file\": \"\"}]}",
                   "colliders: collider 1: file: must not be empty");
    expect_refused("{\"colliders\": [{\"type\": \"mesh\", \"file\": \"t.obj\", \"scale\": 0}]}",
                   "colliders: collider 1: the mesh scale must be a finite number > 0");
    expect_refused("{\"colliders\": [{\"type\": \"box\", \"type\": \"box\"}]}", "'type' appears twice");
    expect_refused("{\"contact\": {\"self_collision\": \"yes\"}}", "contact.self_collision: must be true or false");
    for (const char* r : {"0", "-0.01", "\"big\"", "[1]"})
        expect_refused(std::string("{\"contact\": {\"collision_radius\": ") + r + "}}",
                       "contact.collision_radius: must be \"auto\" or a number > 0 (m)");
    expect_refused("{\"cloth\": {\"folds\": 33}}", "cloth.folds: the folds must be in 0..32");
    expect_refused("{\"cloth\": {\"folds\": -1}}", "cloth.folds:");
    expect_refused("{\"cloth\": {\"fold_gap\": 0}}",
                   "cloth.fold_gap: the fold gap must be a finite number in (0, 1000] m");
    expect_refused("{\"cloth\": {\"copies\": 0}}", "cloth.copies: the number of cloths must be in 1..64");
    expect_refused("{\"cloth\": {\"copy_offset\": [0, 1]}}", "cloth.copy_offset: must be [x, y, z]");
    expect_refused("{\"cloth\": {\"copy_offset\": [0, 1e4, 0]}}", "cloth.copy_offset: the copy offset must be finite");
    expect_refused("[1, 2]", "a scene file is a JSON object");
    expect_refused("{\"cloth\": ", "not JSON: parse error at line 1");
    expect_refused("", "not JSON");
}

// Ranges are the solver's: the message is validate_params' own, after the key.
TEST(SceneFile, ValuesAreCheckedByTheSolversValidation) {
    const struct {
        const char* text;
        const char* key;
        void (*set)(SimParams&);
    } cases[] = {
        {"{\"contact\": {\"friction\": 2}}", "contact.friction", [](SimParams& p) { p.friction = 2.0f; }},
        {"{\"contact\": {\"thickness\": -1}}", "contact.thickness", [](SimParams& p) { p.thickness = -1.0f; }},
        {"{\"sphere\": {\"radius\": -0.5}}", "sphere.radius", [](SimParams& p) { p.sphere_radius = -0.5f; }},
        {"{\"compliance\": {\"shear\": -1}}", "compliance.shear", [](SimParams& p) { p.compliance[1] = -1.0f; }},
        {"{\"solve\": {\"jacobi_scale\": 0}}", "solve.jacobi_scale", [](SimParams& p) { p.jacobi_scale = 0.0f; }},
        {"{\"step\": {\"substeps\": 0}}", "step.substeps", [](SimParams& p) { p.substeps = 0; }},
        {"{\"step\": {\"substeps\": 300}}", "step.substeps", [](SimParams& p) { p.substeps = 300; }},
        {"{\"colliders\": [{\"type\": \"box\", \"half_extents\": [1, -1, 1]}]}", "colliders",
         [](SimParams& p) { p.colliders = {box_collider(Vec3{}, Vec3{1, -1, 1})}; }},
        {"{\"colliders\": [{\"type\": \"sphere\"}, {\"type\": \"capsule\", \"radius\": 0}]}", "colliders",
         [](SimParams& p) {
             p.colliders = {sphere_collider(Vec3{}, 0.5f), capsule_collider(Vec3{}, Vec3{0, 1, 0}, 0)};
         }},
        {"{\"colliders\": [{\"type\": \"sphere\", \"center\": [0, 1e30, 0]}]}", "colliders",
         [](SimParams& p) { p.colliders = {sphere_collider(Vec3{0, 1e30f, 0}, 0.5f)}; }},
    };
    for (const auto& c : cases) {
        SimParams p;
        c.set(p);
        const std::string why = validate_params(p);
        ASSERT_FALSE(why.empty()) << c.key;
        expect_refused(c.text, std::string(c.key) + ": " + why);
    }
}

TEST(SceneFile, ABadPairNamesBothKeys) {
    // 60 substeps of the default 1/60 s frame are fine, and so are the default 30 of a 5 ms
    // frame; 60 of 5 ms are 83 us, too short. Each alone is fine, so both are named.
    expect_refused("{\"step\": {\"substeps\": 60, \"frame_dt\": 0.005}}", "step.frame_dt and step.substeps:");
    EXPECT_TRUE(parse_scene_file("{\"step\": {\"substeps\": 60}}").ok());
    EXPECT_TRUE(parse_scene_file("{\"step\": {\"frame_dt\": 0.005}}").ok());
}

TEST(SceneFile, LoadResolvesMeshPathsBesideTheFile) {
    const fs::path dir = fs::temp_directory_path() / ("drape_scene_test_" + std::to_string(::getpid()));
    fs::create_directories(dir / "scenes");
    const fs::path file = dir / "scenes" / "s.json";
    std::ofstream(file) << "{\"cloth\": {\"mesh\": \"../m/cloth.obj\"}, \"colliders\": [{\"type\": \"box\"},"
                           " {\"type\": \"mesh\", \"file\": \"../c/table.obj\"},"
                           " {\"type\": \"mesh\", \"file\": \"/abs/t.obj\"}]}";
    Result<SceneDesc> s = load_scene_file(file.string());
    ASSERT_TRUE(s.ok()) << s.error();
    EXPECT_EQ(s.value().mesh_path, (dir / "m" / "cloth.obj").string());
    ASSERT_EQ(s.value().params.colliders.size(), 3u);
    EXPECT_EQ(s.value().params.colliders[1].mesh_file, (dir / "c" / "table.obj").string()) << "beside the file";
    EXPECT_EQ(s.value().params.colliders[2].mesh_file, "/abs/t.obj") << "absolute paths stay";
    // Saved beside another folder, the mesh is written relative to it and read back the same.
    const fs::path saved = dir / "saved.json";
    ASSERT_TRUE(save_scene_file(saved.string(), s.value()).ok());
    Result<SceneDesc> again = load_scene_file(saved.string());
    ASSERT_TRUE(again.ok()) << again.error();
    EXPECT_EQ(again.value().mesh_path, s.value().mesh_path);
    expect_same_colliders(again.value().params.colliders, s.value().params.colliders);
    std::ifstream in(saved);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find("\"m/cloth.obj\""), std::string::npos) << text;
    EXPECT_NE(text.find("\"file\": \"c/table.obj\""), std::string::npos) << text;

    Result<SceneDesc> missing = load_scene_file((dir / "none.json").string());
    ASSERT_FALSE(missing.ok());
    EXPECT_NE(missing.error().find("none.json: no such file"), std::string::npos) << missing.error();
    Result<SceneDesc> folder = load_scene_file(dir.string());
    ASSERT_FALSE(folder.ok());
    EXPECT_NE(folder.error().find("not a regular file"), std::string::npos) << folder.error();
    std::ofstream(dir / "big.json") << std::string(kMaxSceneFileBytes + 1, ' ');
    Result<SceneDesc> big = load_scene_file((dir / "big.json").string());
    ASSERT_FALSE(big.ok());
    EXPECT_NE(big.error().find("too large"), std::string::npos) << big.error();
    fs::remove_all(dir);
}

// Cut and corrupted files: each is either a scene or one line of error, never a crash.
TEST(SceneFile, DamagedFilesFailCleanly) {
    const std::string text = write_scene_file(unusual_scene());
    std::mt19937 rng(20261215);
    for (int i = 0; i < 400; ++i) {
        std::string t = text.substr(0, rng() % (text.size() + 1));
        if (i % 2 && !t.empty()) t[rng() % t.size()] = static_cast<char>(rng());
        Result<SceneDesc> s = parse_scene_file(t);
        if (!s.ok()) {
            EXPECT_EQ(s.error().find('\n'), std::string::npos) << s.error();
        } else {
            EXPECT_EQ(validate_scene(s.value()), "");
        }
    }
}

// Nesting: a scene has 3 levels; deeper is refused as it is read, however deep (a 1 MB file
// of brackets used to overflow the stack while its values were copied).
TEST(SceneFile, DeepNestingIsRefused) {
    auto nested = [](int levels) {  // sphere.radius holds levels - 2 nested arrays
        return "{\"sphere\": {\"radius\": " + std::string(levels - 2, '[') + std::string(levels - 2, ']') + "}}";
    };
    expect_refused(nested(kMaxSceneFileNesting), "sphere.radius: must be a number");
    expect_refused(nested(kMaxSceneFileNesting + 1), "nested deeper than");
    expect_refused(nested(static_cast<int>(kMaxSceneFileBytes / 2)), "nested deeper than");
    std::string objects = "{\"sphere\": ";
    for (int i = 0; i < 100000; ++i) objects += "{\"a\": ";
    expect_refused(objects + "1" + std::string(100001, '}'), "nested deeper than");
}

// JSON holds only UTF-8: a mesh path that is not (a real file name on Linux) is written with
// U+FFFD for the run report, and a scene file that could not name it is not saved.
TEST(SceneFile, MeshPathsThatAreNotUtf8) {
    SceneDesc s;
    s.mesh_path = "/tmp/d\xff.obj";
    const std::string text = write_scene_file(s);
    EXPECT_NE(text.find("/tmp/d\xef\xbf\xbd.obj"), std::string::npos) << text;
    const fs::path saved = fs::temp_directory_path() / ("drape_utf8_" + std::to_string(getpid()) + ".json");
    Status st = save_scene_file(saved.string(), s);
    ASSERT_FALSE(st.ok());
    EXPECT_NE(st.error.find("not UTF-8"), std::string::npos) << st.error;
    EXPECT_NE(st.error.find("\\xff"), std::string::npos) << st.error;  // escaped, not the raw byte
    EXPECT_FALSE(fs::exists(saved));
}

TEST(SceneFile, ExampleScenesLoadAndBuild) {
    const std::vector<std::string> names = {"lecture.json", "flag.json", "mesh_on_sphere.json", "table_cloth.json",
                                            "tiles.json"};
    for (const std::string& n : names) {
        Result<SceneDesc> s = load_scene_file(std::string(DRAPE_ASSETS_DIR) + "/scenes/" + n);
        ASSERT_TRUE(s.ok()) << s.error();
        if (n == "lecture.json") {
            EXPECT_EQ(s.value().grid.nx, 500);  // too large to build in a unit test
            continue;
        }
        Result<ClothModel> c = build_cloth(s.value());
        ASSERT_TRUE(c.ok()) << n << ": " << c.error();
        EXPECT_GT(c.value().num_particles(), 100) << n;
        Status read = load_colliders(s.value());
        ASSERT_TRUE(read.ok()) << n << ": " << read.error;
        EXPECT_EQ(validate_params(s.value().params), "") << n;
        if (n == "tiles.json") {
            EXPECT_EQ(s.value().solve.mode, SolveMode::Tiled);
            EXPECT_EQ(s.value().solve.tile_size, 16);
        }
        if (n == "table_cloth.json") {  // two cloths, self-collision, the table read beside the scenes
            EXPECT_EQ(c.value().num_particles(), 2 * 51 * 51);
            EXPECT_TRUE(s.value().params.self_collision);
            ASSERT_EQ(s.value().params.colliders.size(), 1u);
            ASSERT_TRUE(s.value().params.colliders[0].mesh);
            EXPECT_EQ(s.value().params.colliders[0].mesh->name, "table.obj");
        }
    }
}

}  // namespace
}  // namespace drape
