#include "drape/assets.h"

#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace drape {

namespace fs = std::filesystem;

const std::vector<std::string>& asset_subfolders() {
    static const std::vector<std::string> names = {"meshes", "colliders", "scenes"};
    return names;
}

std::string first_asset_dir(const std::vector<std::string>& candidates) {
    std::error_code ec;
    for (const std::string& c : candidates) {
        if (c.empty()) continue;
        bool complete = fs::is_directory(c, ec);
        for (const std::string& sub : asset_subfolders()) complete = complete && fs::is_directory(fs::path(c) / sub, ec);
        if (complete) return fs::path(c).lexically_normal().string();
    }
    return "";
}

std::vector<std::string> asset_dir_candidates() {
    std::vector<std::string> out;
    if (const char* env = std::getenv("DRAPE_ASSETS")) out.emplace_back(env);
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        out.push_back((exe.parent_path() / "assets").string());
        out.push_back((exe.parent_path().parent_path() / "share" / "drape").string());
    }
    out.emplace_back(DRAPE_SOURCE_ASSETS);
    return out;
}

std::string find_asset_dir() { return first_asset_dir(asset_dir_candidates()); }

}  // namespace drape
