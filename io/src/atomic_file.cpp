#include "drape/atomic_file.h"

#include <cerrno>
#include <cstring>
#include <filesystem>

#include <sys/stat.h>
#include <unistd.h>

#include "drape/printable.h"

namespace drape {

namespace {

// A path in a message: one terminal-safe line, cut when very long.
std::string shown(const std::string& path) { return printable(path, 200); }

// Temporary name in the same folder as the target, so rename() stays on one file system and is
// atomic; the pid keeps two concurrent writers of one path apart.
std::string temp_name(const std::string& path) { return path + ".tmp." + std::to_string(static_cast<long>(getpid())); }

}  // namespace

Status check_writable(const std::string& path) {
    if (path.empty()) return Status::failure("output path is empty");
    struct stat st {};
    if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode))
        return Status::failure("cannot write " + shown(path) + ": exists and is not a regular file");
    const std::string tmp = temp_name(path);
    std::FILE* f = std::fopen(tmp.c_str(), "wb");
    if (!f) return Status::failure("cannot write " + shown(path) + ": " + std::strerror(errno));
    std::fclose(f);
    std::remove(tmp.c_str());
    return Status::success();
}

Status check_output_folder(const std::string& dir) {
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::path p(dir);
    if (dir.empty()) return Status::failure("output folder is empty");
    if (fs::exists(p, ec)) {
        if (!fs::is_directory(p, ec)) return Status::failure(shown(dir) + ": exists and is not a folder");
        if (::access(dir.c_str(), W_OK) != 0) return Status::failure(shown(dir) + ": folder not writable");
        return Status::success();
    }
    fs::path up = fs::absolute(p, ec).parent_path();
    while (!up.empty() && !fs::exists(up, ec) && up != up.parent_path()) up = up.parent_path();
    if (!fs::is_directory(up, ec)) return Status::failure(shown(dir) + ": " + shown(up.string()) + " is not a folder");
    if (::access(up.c_str(), W_OK) != 0) return Status::failure(shown(dir) + ": cannot make folders in " + shown(up.string()));
    return Status::success();
}

Status make_output_folder(const std::string& dir) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    return ec ? Status::failure(shown(dir) + ": " + ec.message()) : Status::success();
}

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)), tmp_(temp_name(path_)) {
    struct stat st {};
    if (::stat(path_.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
        error_ = "cannot write " + shown(path_) + ": exists and is not a regular file";
        return;
    }
    file_ = std::fopen(tmp_.c_str(), "wb");
    if (!file_) fail_errno();
}

AtomicFile::~AtomicFile() {
    if (file_) {
        std::fclose(file_);
        std::remove(tmp_.c_str());
    }
}

void AtomicFile::fail_errno() {
    if (error_.empty()) error_ = "cannot write " + shown(path_) + ": " + std::strerror(errno);
}

void AtomicFile::write(const void* data, size_t size) {
    if (!ok() || size == 0) return;
    if (std::fwrite(data, 1, size, file_) != size) fail_errno();
}

Status AtomicFile::commit() {
    if (!file_) return Status::failure(error_.empty() ? "cannot write " + shown(path_) : error_);
    if (std::fflush(file_) != 0) fail_errno();
    const bool closed = std::fclose(file_) == 0;
    file_ = nullptr;
    if (!closed) fail_errno();
    if (error_.empty() && std::rename(tmp_.c_str(), path_.c_str()) != 0) fail_errno();
    if (!error_.empty()) {
        std::remove(tmp_.c_str());
        return Status::failure(error_);
    }
    return Status::success();
}

Status write_file_atomic(const std::string& path, const std::string& data) {
    AtomicFile f(path);
    f.write(data);
    return f.commit();
}

}  // namespace drape
