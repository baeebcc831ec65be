// Videos of image sequences: frames are piped as raw RGBA to an `ffmpeg` process (Debian's
// ffmpeg package), which encodes H.264 into a temporary file beside the target; finish()
// renames it into place.
#pragma once

#include <sys/types.h>

#include <memory>
#include <string>

#include "drape/result.h"
#include "render/image.h"

namespace drape {

/// The ffmpeg executable on PATH, or "" when there is none.
std::string find_ffmpeg();

/// Checks a video target before anything runs: a .mp4, .mov or .mkv name, writable, and ffmpeg
/// installed. Fails with one line saying which.
Status check_video(const std::string& path);

/// One video being written.
class VideoWriter {
public:
    /// Starts ffmpeg for frames of width x height at `fps` frames per second.
    static Result<std::unique_ptr<VideoWriter>> open(const std::string& path, int width, int height, double fps);
    /// Without finish(): stops ffmpeg and removes the temporary file.
    ~VideoWriter();
    /// Not copyable.
    VideoWriter(const VideoWriter&) = delete;
    /// Not copyable.
    VideoWriter& operator=(const VideoWriter&) = delete;
    /// Sends one frame (the size given to open()).
    Status add(const Image& frame);
    /// Ends the stream, waits for ffmpeg and renames the video into place.
    Status finish();
    /// Frames sent so far.
    int frames() const { return frames_; }

private:
    VideoWriter() = default;
    Status close_pipe();
    std::string path_, tmp_;
    int width_ = 0, height_ = 0;
    int pipe_ = -1;       ///< ffmpeg's stdin
    pid_t pid_ = -1;      ///< ffmpeg
    int frames_ = 0;
    void (*old_sigpipe_)(int) = nullptr;  ///< SIGPIPE's handler before open()
    bool sigpipe_saved_ = false;
};

}  // namespace drape
