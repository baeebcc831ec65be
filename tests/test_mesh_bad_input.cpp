// Bad OBJ input: every case fails with a clear message (never a crash, never a silent 0).
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "drape/mesh.h"
#include "mesh_test_util.h"

namespace drape {
namespace {

using drape_test::ScratchDir;

const char* kSquare = "v 0 0 0\nv 1 0 0\nv 1 0 1\nv 0 0 1\n";

// Loads `text` as a file and expects a failure whose message contains `needle`.
void expect_failure(const std::string& text, const std::string& needle, MeshOptions opt = {}) {
    ScratchDir dir;
    const std::string path = dir.write("bad.obj", text);
    std::vector<std::string> warnings;
    Result<ClothModel> r = load_obj_cloth(path, opt, &warnings);
    ASSERT_FALSE(r.ok()) << "accepted: " << text;
    EXPECT_NE(r.error().find(needle), std::string::npos) << "message: " << r.error();
    EXPECT_NE(r.error().find("bad.obj"), std::string::npos) << "message names no file: " << r.error();
    EXPECT_EQ(r.error().find('\n'), std::string::npos) << "message is not one line: " << r.error();
}

TEST(MeshBadInput, MissingFile) {
    ScratchDir dir;
    Result<ClothModel> r = load_obj_cloth(dir.path("nope.obj"), MeshOptions{});
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().find("no such file"), std::string::npos) << r.error();
}

TEST(MeshBadInput, DirectoryInsteadOfFile) {
    ScratchDir dir;
    std::filesystem::create_directories(dir.path("sub.obj"));
    Result<ClothModel> r = load_obj_cloth(dir.path("sub.obj"), MeshOptions{});
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().find("directory"), std::string::npos) << r.error();
}

TEST(MeshBadInput, UnreadableFile) {
    if (::geteuid() == 0) GTEST_SKIP() << "root reads files whatever their mode";
    ScratchDir dir;
    const std::string path = dir.write("locked.obj", std::string(kSquare) + "f 1 2 3\n");
    std::filesystem::permissions(path, std::filesystem::perms::none);
    Result<ClothModel> r = load_obj_cloth(path, MeshOptions{});
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().find("cannot be opened"), std::string::npos) << r.error();
}

TEST(MeshBadInput, EmptyFile) {
    expect_failure("", "empty");
    expect_failure("   \n\t\n# only a comment\n\n", "empty");
}

TEST(MeshBadInput, NoTriangles) {
    expect_failure(kSquare, "no triangles");                              // vertices only
    expect_failure(std::string(kSquare) + "l 1 2\nl 2 3\n", "no triangles");  // lines only
    expect_failure(std::string(kSquare) + "f 1 2\n", "no triangles");     // a two-corner face
    expect_failure(std::string("\x7f" "ELF\x01\x02\x03 binary junk\n", 20), "no triangles");
}

TEST(MeshBadInput, AllTrianglesDegenerate) {
    expect_failure("v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\nf 1 1 2\n", "no usable triangles");
}

TEST(MeshBadInput, NonFiniteCoordinates) {
    const std::string faces = "f 1 2 3\n";
    expect_failure("v 0 0 0\nv nan 0 0\nv 0 0 1\n" + faces, "line 2");
    expect_failure("v 0 0 0\nv 1 0 0\nv 0 -inf 1\n" + faces, "not a finite number");
    expect_failure("v 0 0 0\nv 1 0 0\nv 0 0 Infinity\n" + faces, "not a finite number");
    expect_failure("v 0 0 0\nv 1e39 0 0\nv 0 0 1\n" + faces, "not a finite number");  // overflows float
    expect_failure("v 0 0 0\nv 1 0 0\nv 0 x 1\n" + faces, "not a finite number");
    expect_failure("v 0 0 0\nv 1 0 0\nv 0 1\n" + faces, "three coordinates");
}

TEST(MeshBadInput, FiniteNumbersInOtherSpellingsAreFine) {
    ScratchDir dir;
    const std::string path = dir.write("ok.obj", "v +0 0e0 0.\r\nv 1.0E+0 -0 0  # c\nv .0 0 1 1.0\nf 1 2 3\n");
    Result<ClothModel> r = load_obj_cloth(path, MeshOptions{});
    ASSERT_TRUE(r.ok()) << r.error();
    EXPECT_EQ(r.value().num_particles(), 3);
}

TEST(MeshBadInput, IndicesOutOfRange) {
    expect_failure(std::string(kSquare) + "f 1 2 5\n", "uses vertex 5");
    expect_failure(std::string(kSquare) + "f 1 2 3\nf 1 3 99\n", "face 2");
    expect_failure(std::string(kSquare) + "f -9 1 2\n", "4 vertices");  // relative index before the first
    expect_failure(std::string(kSquare) + "f 0 1 2\n", "line 5");        // OBJ indices start at 1
}

TEST(MeshBadInput, PolygonWithTooManyCorners) {
    // The loader keeps at most 255 corners per face; more would be cut off without a word.
    std::string text, face = "f";
    for (int i = 0; i < 256; ++i) {
        const double a = 6.283185307179586 * i / 256;
        text += "v " + std::to_string(std::cos(a)) + " 0 " + std::to_string(-std::sin(a)) + "\n";
        face += " " + std::to_string(i + 1);
    }
    expect_failure(text + face + "\n", "a face with 256 corners");
    // 255 corners load, as a fan of 253 triangles.
    ScratchDir dir;
    std::string ok = "f";
    for (int i = 0; i < 255; ++i) ok += " " + std::to_string(i + 1);
    Result<ClothModel> r = load_obj_cloth(dir.write("ok.obj", text + ok + "\n"), MeshOptions{});
    ASSERT_TRUE(r.ok()) << r.error();
    EXPECT_EQ(r.value().triangles.size(), 253u);
}

TEST(MeshBadInput, AboveTheParticleLimit) {
    MeshOptions opt;
    opt.max_particles = 3;
    expect_failure(std::string(kSquare) + "f 1 2 3\nf 1 3 4\n", "above the limit of 3", opt);
    // At the limit it loads.
    opt.max_particles = 4;
    ScratchDir dir;
    Result<ClothModel> r = load_obj_cloth(dir.write("ok.obj", std::string(kSquare) + "f 1 2 3\nf 1 3 4\n"), opt);
    EXPECT_TRUE(r.ok()) << r.error();
    EXPECT_EQ(MeshOptions{}.max_particles, kMaxParticles);
}

TEST(MeshBadInput, PolygonSoupChecksToo) {
    // build_mesh_cloth validates on its own, for callers that do not come through read_obj.
    PolygonMesh mesh;
    mesh.vertices = {Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{0, 0, 1}};
    mesh.faces = {{0, 1, 3}};
    EXPECT_FALSE(build_mesh_cloth(mesh, MeshOptions{}).ok());
    mesh.faces = {{0, 1, 2}};
    mesh.vertices[1].x = std::numeric_limits<float>::quiet_NaN();
    EXPECT_FALSE(build_mesh_cloth(mesh, MeshOptions{}).ok());
    mesh.vertices[1].x = 1.0f;
    EXPECT_TRUE(build_mesh_cloth(mesh, MeshOptions{}).ok());
}

}  // namespace
}  // namespace drape
