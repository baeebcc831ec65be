#include "read_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <system_error>

namespace drape {

namespace {

// Why a path cannot be read, in words for the common cases.
std::string open_error(int err, const std::string& path) {
    switch (err) {
        case ENOENT: {
            struct stat ls;
            if (::lstat(path.c_str(), &ls) == 0 && S_ISLNK(ls.st_mode))
                return "a symbolic link to a file that does not exist";
            return "no such file";
        }
        case ELOOP: return "too many levels of symbolic links (a symbolic link loop?)";
        case ENOTDIR: return "a part of the path is not a folder";
        case EACCES: case EPERM: return "cannot be opened for reading (permission denied)";
        case ENAMETOOLONG: return "the path is too long";
        default: return "cannot be opened: " + std::generic_category().message(err);
    }
}

std::string not_regular(mode_t mode) {
    if (S_ISDIR(mode)) return "is a directory, not a regular file";
    if (S_ISFIFO(mode)) return "is a pipe (FIFO), not a regular file";
    if (S_ISCHR(mode) || S_ISBLK(mode)) return "is a device, not a regular file";
    if (S_ISSOCK(mode)) return "is a socket, not a regular file";
    return "is not a regular file";
}

}  // namespace

std::string read_regular_file(const std::string& path, long long max_bytes, std::string* out) {
    const std::string limit = "above the limit of " + std::to_string(max_bytes) + " bytes";
    struct stat st;
    if (::stat(path.c_str(), &st) != 0) return open_error(errno, path);
    if (!S_ISREG(st.st_mode)) return not_regular(st.st_mode);
    if (st.st_size > max_bytes) return "too large: the file has " + std::to_string(st.st_size) + " bytes, " + limit;
    const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
    if (fd < 0) return open_error(errno, path);
    struct Closer {
        int fd;
        ~Closer() { ::close(fd); }
    } closer{fd};
    if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) return "is not a regular file";
    out->clear();
    out->reserve(static_cast<size_t>(std::min<long long>(st.st_size, max_bytes)));  // may throw bad_alloc
    char buf[1 << 16];
    for (;;) {
        const ssize_t n = ::read(fd, buf, sizeof buf);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) return "read error: " + std::generic_category().message(errno);
        if (n == 0) return "";
        if (static_cast<long long>(out->size()) + n > max_bytes) return "the file grew " + limit + " while read";
        out->append(buf, static_cast<size_t>(n));
    }
}

}  // namespace drape
