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
    return s;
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
    expect_refused("{\"cloth\": {\"spacing\": 0}}", "cloth.spacing:");
    expect_refused("{\"step\": {\"frame_dt\": 5}}", "step.frame_dt: the frame step must be at most 1 s");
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
    std::ofstream(file) << "{\"cloth\": {\"mesh\": \"../m/cloth.obj\"}}";
    Result<SceneDesc> s = load_scene_file(file.string());
    ASSERT_TRUE(s.ok()) << s.error();
    EXPECT_EQ(s.value().mesh_path, (dir / "m" / "cloth.obj").string());
    // Saved beside another folder, the mesh is written relative to it and read back the same.
    const fs::path saved = dir / "saved.json";
    ASSERT_TRUE(save_scene_file(saved.string(), s.value()).ok());
    Result<SceneDesc> again = load_scene_file(saved.string());
    ASSERT_TRUE(again.ok()) << again.error();
    EXPECT_EQ(again.value().mesh_path, s.value().mesh_path);
    std::ifstream in(saved);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find("\"m/cloth.obj\""), std::string::npos) << text;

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
    const std::vector<std::string> names = {"lecture.json", "flag.json", "mesh_on_sphere.json"};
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
    }
}

}  // namespace
}  // namespace drape
