// The progress line: its text, when it first shows, and how often it comes, on a fake clock.
#include <gtest/gtest.h>

#include <cstdio>

#include "cli/progress.h"

namespace drape {
namespace {

TEST(Progress, Text) {
    EXPECT_EQ(progress_text(120, 600, 4.2), "frame 120/600, 35.0 ms/frame wall, 16.8 s left");
    EXPECT_EQ(progress_text(10, 1000, 60.0), "frame 10/1000, 6000.0 ms/frame wall, 99 min 00 s left");
    EXPECT_EQ(progress_text(1, 100000, 1.0), "frame 1/100000, 1000.0 ms/frame wall, 27 h 46 min left");
    EXPECT_EQ(progress_text(1, 1000000, 1e4), "frame 1/1000000, 10000000.0 ms/frame wall, over 100000 h left");
}

// Counts lines on stderr for `frames` frames taking `frame_s` each.
int lines_for(int frames, double frame_s, bool enabled, bool tty) {
    double t = 0.0;
    std::FILE* sink = std::tmpfile();
    Progress p("test", frames, enabled, tty, [&t] { return t; }, sink);
    for (int f = 1; f <= frames; ++f) {
        t += frame_s;
        p.update(f);
    }
    p.finish();
    std::fclose(sink);
    return p.printed();
}

TEST(Progress, ShortRunsAndQuietPrintNothing) {
    EXPECT_EQ(lines_for(100, 0.019, true, false), 0);  // 1.9 s
    EXPECT_EQ(lines_for(100, 0.019, true, true), 0);
    EXPECT_EQ(lines_for(1000, 1.0, false, false), 0);  // --quiet
    EXPECT_EQ(lines_for(1000, 1.0, false, true), 0);
}

TEST(Progress, PlainLinesArePaced) {
    // 25 s of 1/8 s frames: lines from 2 s on, one per 5 s at most (2, 7, 12, 17, 22 s), none
    // for the last frame (the report follows it).
    EXPECT_EQ(lines_for(200, 0.125, true, false), 5);
}

TEST(Progress, TerminalRedrawsArePaced) {
    // The same run on a terminal: every frame from the 16th (2 s) to the 199th redraws.
    EXPECT_EQ(lines_for(200, 0.125, true, true), 184);
    // 1 ms frames: at most 10 redraws a second over 8 s (from 2 s to 10 s).
    EXPECT_LE(lines_for(10000, 0.001, true, true), 81);
    EXPECT_GE(lines_for(10000, 0.001, true, true), 79);
}

}  // namespace
}  // namespace drape
