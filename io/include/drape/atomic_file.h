// Files that readers never see half-written: written to a temporary name beside the target,
// then renamed over it. Every file drape writes (images, scene files, exports) goes through here.
#pragma once

#include <cstdio>
#include <string>

#include "drape/result.h"

namespace drape {

/// Checks that `path` can be written (its folder exists and accepts a new file, and it is not a
/// folder itself) without leaving anything behind. Fails with one line naming the path and why.
Status check_writable(const std::string& path);

/// Checks that `dir` is a writable folder, or can be made (parents included) in the nearest
/// folder above it that exists, without making anything. Fails with one line naming `dir`.
Status check_output_folder(const std::string& dir);

/// Makes `dir` and its missing parents (after check_output_folder).
Status make_output_folder(const std::string& dir);

/// A file being written: bytes go to a temporary file beside the target; commit() renames it
/// over the target. Destroyed without commit() (an error, an interruption), it removes the
/// temporary file and leaves the target as it was.
class AtomicFile {
public:
    /// Opens the temporary file for `path`; on failure ok() is false and error() says why.
    explicit AtomicFile(std::string path);
    /// Removes the temporary file unless committed.
    ~AtomicFile();
    /// Not copyable (owns the open file).
    AtomicFile(const AtomicFile&) = delete;
    /// Not copyable.
    AtomicFile& operator=(const AtomicFile&) = delete;

    /// True while open and no write failed.
    bool ok() const { return file_ != nullptr && error_.empty(); }
    /// The first failure, naming the target ("" when none).
    const std::string& error() const { return error_; }
    /// The open stream (for fprintf); nullptr after a failure to open.
    std::FILE* stream() { return file_; }
    /// Appends bytes.
    void write(const void* data, size_t size);
    /// Appends text.
    void write(const std::string& text) { write(text.data(), text.size()); }
    /// Flushes, closes and renames onto the target. Fails (and removes the temporary file) when
    /// any write failed.
    Status commit();

private:
    void fail_errno();
    std::string path_;
    std::string tmp_;
    std::FILE* file_ = nullptr;
    std::string error_;
};

/// Writes `data` to `path` through an AtomicFile.
Status write_file_atomic(const std::string& path, const std::string& data);

}  // namespace drape
