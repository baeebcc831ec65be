// Helpers shared by the mesh tests: scratch OBJ files and constraint counting.
#pragma once

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "drape/mesh.h"

namespace drape_test {

/// A fresh folder under the system temp dir, removed with everything in it at scope exit.
class ScratchDir {
public:
    /// Creates the folder.
    ScratchDir() {
        static std::atomic<int> counter{0};
        dir_ = std::filesystem::temp_directory_path() /
               ("drape_mesh_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
        std::filesystem::create_directories(dir_);
    }
    /// Removes the folder.
    ~ScratchDir() {
        std::error_code ec;
        std::filesystem::remove_all(dir_, ec);
    }
    /// Writes `text` to `name` in the folder and returns its path.
    std::string write(const std::string& name, const std::string& text) const {
        const std::string path = (dir_ / name).string();
        std::ofstream(path, std::ios::binary) << text;
        return path;
    }
    /// Path of `name` in the folder (not created).
    std::string path(const std::string& name) const { return (dir_ / name).string(); }

private:
    std::filesystem::path dir_;
};

/// Number of warnings containing `needle`.
inline int count_matching(const std::vector<std::string>& warnings, const std::string& needle) {
    int n = 0;
    for (const std::string& w : warnings) n += w.find(needle) != std::string::npos;
    return n;
}

/// Folder of the committed mesh assets (set by tests/unit/mesh_tests.cmake).
inline std::string asset_dir() { return DRAPE_ASSET_DIR; }

}  // namespace drape_test
