#include "render/video.h"

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "drape/printable.h"

namespace drape {

namespace {

// The container ffmpeg writes for each accepted extension (all take H.264).
const char* container_for(const std::string& path) {
    const size_t dot = path.find_last_of('.');
    std::string ext = dot == std::string::npos ? "" : path.substr(dot);
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    if (ext == ".mp4") return "mp4";
    if (ext == ".mov") return "mov";
    if (ext == ".mkv") return "matroska";
    return nullptr;
}

}  // namespace

std::string find_ffmpeg() {
    const char* path = std::getenv("PATH");
    std::string dirs = path ? path : "";
    for (size_t start = 0; start <= dirs.size();) {
        const size_t end = std::min(dirs.find(':', start), dirs.size());
        const std::string dir = dirs.substr(start, end - start);
        const std::string exe = (dir.empty() ? "." : dir) + "/ffmpeg";
        if (::access(exe.c_str(), X_OK) == 0) return exe;
        start = end + 1;
    }
    return "";
}

Status check_video(const std::string& path) {
    if (!container_for(path)) return Status::failure("--video " + printable(path, 200) + ": name it .mp4, .mov or .mkv");
    Status w = check_writable(path);
    if (!w.ok()) return Status::failure("--video " + w.error);
    if (find_ffmpeg().empty())
        return Status::failure("--video needs ffmpeg, which is not installed (on PATH); install it (Debian: "
                               "apt-get install ffmpeg) or write an image sequence with --out DIR/");
    return Status::success();
}

Result<std::unique_ptr<VideoWriter>> VideoWriter::open(const std::string& path, int width, int height, double fps) {
    using R = Result<std::unique_ptr<VideoWriter>>;
    Status ok = check_video(path);
    if (!ok.ok()) return R::failure(ok.error);
    std::unique_ptr<VideoWriter> v(new VideoWriter());
    v->path_ = path;
    v->tmp_ = path + ".tmp." + std::to_string(static_cast<long>(getpid()));
    v->width_ = width;
    v->height_ = height;
    char size[32], rate[32];
    std::snprintf(size, sizeof size, "%dx%d", width, height);
    std::snprintf(rate, sizeof rate, "%.10g", fps);
    const std::string ffmpeg = find_ffmpeg();
    // yuv420p (what players expect) needs even sides: pad an odd one by a pixel.
    std::vector<std::string> args = {ffmpeg, "-hide_banner", "-loglevel", "error", "-y", "-f", "rawvideo",
                                     "-pix_fmt", "rgba", "-s", size, "-framerate", rate, "-i", "-",
                                     "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-pix_fmt", "yuv420p",
                                     "-f", container_for(path), v->tmp_};
    int fds[2];
    if (::pipe(fds) != 0) return R::failure(std::string("cannot start ffmpeg: ") + std::strerror(errno));
    v->pid_ = ::fork();
    if (v->pid_ < 0) return R::failure(std::string("cannot start ffmpeg: ") + std::strerror(errno));
    if (v->pid_ == 0) {
        ::setpgid(0, 0);  // its own group: a Ctrl-C reaches drape, which finishes the video
        ::dup2(fds[0], STDIN_FILENO);
        ::close(fds[0]);
        ::close(fds[1]);
        std::vector<char*> argv;
        for (std::string& a : args) argv.push_back(a.data());
        argv.push_back(nullptr);
        ::execv(ffmpeg.c_str(), argv.data());
        std::_Exit(127);
    }
    ::close(fds[0]);
    v->pipe_ = fds[1];
    v->old_sigpipe_ = std::signal(SIGPIPE, SIG_IGN);  // a dead ffmpeg is a write error, not a kill
    v->sigpipe_saved_ = true;
    return R(std::move(v));
}

Status VideoWriter::add(const Image& frame) {
    if (pipe_ < 0) return Status::failure("internal: video already finished");
    if (frame.width != width_ || frame.height != height_) return Status::failure("internal: video frame size changed");
    const uint8_t* p = frame.rgba.data();
    size_t left = frame.rgba.size();
    while (left > 0) {
        const ssize_t n = ::write(pipe_, p, left);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return Status::failure("ffmpeg stopped taking frames for " + path_ + " (see its message above)");
        p += n;
        left -= static_cast<size_t>(n);
    }
    ++frames_;
    return Status::success();
}

Status VideoWriter::close_pipe() {
    if (pipe_ >= 0) ::close(pipe_);
    pipe_ = -1;
    int status = 0;
    while (pid_ > 0 && ::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
    const bool ran = pid_ > 0;
    pid_ = -1;
    if (sigpipe_saved_) std::signal(SIGPIPE, old_sigpipe_);
    sigpipe_saved_ = false;
    if (!ran || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
        return Status::failure("ffmpeg failed to write " + path_ + " (see its message above)");
    return Status::success();
}

Status VideoWriter::finish() {
    Status s = close_pipe();
    if (s.ok() && std::rename(tmp_.c_str(), path_.c_str()) != 0)
        s = Status::failure("cannot write " + path_ + ": " + std::strerror(errno));
    if (!s.ok()) std::remove(tmp_.c_str());
    tmp_.clear();
    return s;
}

VideoWriter::~VideoWriter() {
    if (pid_ > 0) ::kill(pid_, SIGTERM);
    close_pipe();
    if (!tmp_.empty()) std::remove(tmp_.c_str());
}

}  // namespace drape
