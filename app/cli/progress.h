// The progress line of long runs: after kProgressAfterS it says frame i/N, milliseconds per
// frame and the time left, on stderr; redrawn in place on a terminal, plain lines otherwise.
#pragma once

#include <cstdio>
#include <functional>
#include <string>

namespace drape {

/// Runs shorter than this (s) print no progress: their report comes soon enough.
constexpr double kProgressAfterS = 2.0;
/// A terminal's line is redrawn at most this often (s): faster is flicker, not news.
constexpr double kProgressRedrawS = 0.1;
/// Plain lines (a log, a pipe) come at most this often (s): a long run's log stays readable.
constexpr double kProgressLineS = 5.0;

/// "frame 120/600, 35.2 ms/frame wall, 16.9 s left" (from the frames done and the seconds they
/// took: the mean wall time of whole frames, which the report gives as wall_ms_per_frame beside
/// the median solver step of ms_per_frame).
std::string progress_text(int done, int total, double elapsed_s);

/// The progress of one run.
class Progress {
public:
    /// `label` starts each line ("drape run"); `enabled` false (--quiet) prints nothing. `tty`:
    /// redraw one line in place. `now` (seconds, monotonic) is the clock and `out` the stream;
    /// tests pass their own.
    Progress(std::string label, int total, bool enabled, bool tty, std::function<double()> now = {},
             std::FILE* out = stderr);
    /// A progress object for stderr: a terminal if stderr is one, the steady clock.
    static Progress for_stderr(const std::string& label, int total, bool enabled);
    /// After each frame: `done` frames of the total are finished.
    void update(int done);
    /// Ends the line on a terminal (if one was drawn), so the report starts on its own line.
    void finish();
    /// Lines or redraws written so far.
    int printed() const { return printed_; }

private:
    std::string label_;
    int total_;
    bool enabled_;
    bool tty_;
    std::function<double()> now_;
    std::FILE* out_;
    double start_ = 0.0;
    double last_ = -1e30;
    int printed_ = 0;
};

}  // namespace drape
