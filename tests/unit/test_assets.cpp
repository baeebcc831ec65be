// The assets lookup (drape/assets.h): only a complete folder counts, $DRAPE_ASSETS first, and the
// folder found holds what the viewer's panels list (the example scenes open from it).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "drape/assets.h"
#include "drape/scene.h"
#include "drape/scene_file.h"

namespace drape {
namespace {

namespace fs = std::filesystem;

class AssetsTest : public ::testing::Test {
protected:
    void SetUp() override {
        root_ = fs::temp_directory_path() / ("drape_assets_" + std::to_string(::getpid()));
        fs::remove_all(root_);
        fs::create_directories(root_ / "partial" / "meshes");
        fs::create_directories(root_ / "partial" / "scenes");  // no colliders/: a stale copy
        for (const std::string& sub : asset_subfolders()) fs::create_directories(root_ / "full" / sub);
    }
    void TearDown() override {
        unsetenv("DRAPE_ASSETS");
        fs::remove_all(root_);
    }
    std::string dir(const char* name) const { return (root_ / name).string(); }
    fs::path root_;
};

TEST_F(AssetsTest, APartialCopyIsPassedOver) {
    EXPECT_EQ(first_asset_dir({dir("partial"), dir("full")}), dir("full"));
    EXPECT_EQ(first_asset_dir({dir("missing"), dir("partial")}), "");
    EXPECT_EQ(first_asset_dir({}), "");
}

TEST_F(AssetsTest, TheEnvironmentComesFirst) {
    setenv("DRAPE_ASSETS", dir("full").c_str(), 1);
    ASSERT_FALSE(asset_dir_candidates().empty());
    EXPECT_EQ(asset_dir_candidates().front(), dir("full"));
    EXPECT_EQ(find_asset_dir(), dir("full"));
    setenv("DRAPE_ASSETS", dir("partial").c_str(), 1);
    EXPECT_NE(find_asset_dir(), dir("partial"));  // incomplete: the next candidate
}

// From this test's own folder (the build tree, no assets beside it) the lookup finds a complete
// folder, and every example scene in it opens with its meshes and colliders.
TEST_F(AssetsTest, TheFolderFoundOpensEveryExampleScene) {
    const std::string assets = find_asset_dir();
    ASSERT_NE(assets, "");
    ASSERT_TRUE(fs::exists(fs::path(assets) / "colliders" / "table.obj"));
    const std::vector<std::string> scenes = list_scene_files(assets + "/scenes");
    ASSERT_GE(scenes.size(), 4u);
    for (const std::string& path : scenes) {
        Result<SceneDesc> s = load_scene_file(path);
        ASSERT_TRUE(s.ok()) << s.error();
        if (!s.value().mesh_path.empty()) {
            EXPECT_TRUE(fs::exists(s.value().mesh_path)) << path;
        }
        SceneDesc scene = s.value();
        Status read = load_colliders(scene);
        EXPECT_TRUE(read.ok()) << path << ": " << read.error;
    }
}

}  // namespace
}  // namespace drape
