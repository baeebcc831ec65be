// Bad OBJ input: every case fails with a clear message (never a crash, never a silent 0).
#include <sys/stat.h>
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

// Expects load_obj_cloth(path) to fail with a one-line message containing `needle`.
void expect_path_failure(const std::string& path, const std::string& needle, MeshOptions opt = {}) {
    Result<ClothModel> r = load_obj_cloth(path, opt);
    ASSERT_FALSE(r.ok()) << "accepted: " << path;
    EXPECT_NE(r.error().find(needle), std::string::npos) << "message: " << r.error();
    EXPECT_EQ(r.error().find('\n'), std::string::npos) << "message is not one line: " << r.error();
}

TEST(MeshBadInput, PipeIsRefusedWithoutBlocking) {
    // Opening a FIFO for reading blocks until a writer comes: it must be refused before that.
    ScratchDir dir;
    const std::string path = dir.path("pipe.obj");
    ASSERT_EQ(::mkfifo(path.c_str(), 0600), 0);
    expect_path_failure(path, "is a pipe (FIFO), not a regular file");
}

TEST(MeshBadInput, DevicesAreRefused) {
    expect_path_failure("/dev/zero", "is a device, not a regular file");  // would never end
    expect_path_failure("/dev/null", "is a device, not a regular file");
}

TEST(MeshBadInput, SymbolicLinks) {
    ScratchDir dir;
    std::filesystem::create_symlink(dir.path("b.obj"), dir.path("a.obj"));
    std::filesystem::create_symlink(dir.path("a.obj"), dir.path("b.obj"));
    expect_path_failure(dir.path("a.obj"), "symbolic link loop");
    std::filesystem::create_symlink(dir.path("gone.obj"), dir.path("dangling.obj"));
    expect_path_failure(dir.path("dangling.obj"), "a symbolic link to a file that does not exist");
    // A link to a good file is that file.
    const std::string target = dir.write("ok.obj", std::string(kSquare) + "f 1 2 3\n");
    std::filesystem::create_symlink(target, dir.path("link.obj"));
    Result<ClothModel> r = load_obj_cloth(dir.path("link.obj"), MeshOptions{});
    ASSERT_TRUE(r.ok()) << r.error();
    EXPECT_EQ(r.value().num_particles(), 3);
}

TEST(MeshBadInput, PathThroughAFile) {
    ScratchDir dir;
    const std::string file = dir.write("plain.obj", std::string(kSquare) + "f 1 2 3\n");
    expect_path_failure(file + "/inner.obj", "a part of the path is not a folder");
}

TEST(MeshBadInput, FileAboveTheByteLimitOfTheParticleLimit) {
    // The byte limit is max_particles * kObjBytesPerParticle: 3 * 256 = 768 bytes here.
    MeshOptions opt;
    opt.max_particles = 3;
    const long long limit = 3 * kObjBytesPerParticle;
    const std::string body = std::string(kSquare) + "f 1 2 3\n";
    ScratchDir dir;
    const std::string at_limit = body + "#" + std::string(limit - body.size() - 2, 'x') + "\n";
    ASSERT_EQ(static_cast<long long>(at_limit.size()), limit);
    Result<ClothModel> r = load_obj_cloth(dir.write("at.obj", at_limit), opt);
    EXPECT_TRUE(r.ok()) << r.error();
    expect_path_failure(dir.write("over.obj", at_limit + "\n"), "the file has 769 bytes, above the limit of 768 bytes",
                        opt);
    EXPECT_EQ(kMaxParticles * kObjBytesPerParticle, 1LL << 32);  // 4 GiB at the particle limit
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
    expect_failure("v 0 0 0\nv 1e39 0 0\nv 0 0 1\n" + faces, "too large");  // overflows float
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
