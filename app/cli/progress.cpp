#include "cli/progress.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>

namespace drape {

namespace {

double steady_seconds() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string duration_text(double s) {
    char buf[48];
    if (!(s < 3.6e8)) return "over 100000 h";  // and the casts below stay in int's range
    if (s < 100.0)
        std::snprintf(buf, sizeof buf, "%.1f s", s);
    else if (s < 6000.0)
        std::snprintf(buf, sizeof buf, "%d min %02d s", static_cast<int>(s) / 60, static_cast<int>(s) % 60);
    else
        std::snprintf(buf, sizeof buf, "%d h %02d min", static_cast<int>(s) / 3600, static_cast<int>(s) / 60 % 60);
    return buf;
}

}  // namespace

std::string progress_text(int done, int total, double elapsed_s) {
    const double per_frame = done > 0 ? elapsed_s / done : 0.0;
    char buf[96];
    std::snprintf(buf, sizeof buf, "frame %d/%d, %.1f ms/frame wall, ", done, total, per_frame * 1000.0);
    return buf + duration_text(per_frame * (total - done)) + " left";
}

Progress::Progress(std::string label, int total, bool enabled, bool tty, std::function<double()> now, std::FILE* out)
    : label_(std::move(label)), total_(total), enabled_(enabled), tty_(tty),
      now_(now ? std::move(now) : steady_seconds), out_(out) {
    start_ = now_();
}

Progress Progress::for_stderr(const std::string& label, int total, bool enabled) {
    return Progress(label, total, enabled, isatty(STDERR_FILENO) == 1);
}

void Progress::update(int done) {
    if (!enabled_ || done >= total_) return;  // the report follows the last frame at once
    const double t = now_();
    if (t - start_ < kProgressAfterS || t - last_ < (tty_ ? kProgressRedrawS : kProgressLineS)) return;
    last_ = t;
    const std::string line = label_ + ": " + progress_text(done, total_, t - start_);
    if (tty_)
        std::fprintf(out_, "\r%s\033[K", line.c_str());  // back to the line start, clear its rest
    else
        std::fprintf(out_, "%s\n", line.c_str());
    std::fflush(out_);
    ++printed_;
}

void Progress::finish() {
    if (tty_ && printed_ > 0) std::fprintf(out_, "\r\033[K");
}

}  // namespace drape
