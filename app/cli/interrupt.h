// Ctrl-C for long runs: the first SIGINT asks the run to stop after the frame it is in (the
// command then reports what it has, finishes the files it is writing and exits 130); the
// handler resets itself on delivery, so a second Ctrl-C ends the program at once.
#pragma once

namespace drape {

/// The exit code of a run stopped by Ctrl-C (128 + SIGINT, as shells report it).
constexpr int kInterruptedExitCode = 130;

/// Catches SIGINT while alive; the previous handler comes back when it goes.
class InterruptScope {
public:
    /// Installs the handler and clears any earlier request.
    InterruptScope();
    /// Restores the previous handler.
    ~InterruptScope();
    /// Not copyable.
    InterruptScope(const InterruptScope&) = delete;
    /// Not copyable.
    InterruptScope& operator=(const InterruptScope&) = delete;
    /// True once Ctrl-C was pressed (SIGINT received) inside the scope.
    static bool requested();
};

}  // namespace drape
