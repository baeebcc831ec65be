// Out of memory: thrown, never turned into an error Result. A failed allocation is no fault
// of the input (the same scene runs on a bigger machine), so the commands exit 3 on it
// (README), not 2, and the viewer keeps its old scene.
#pragma once

#include <new>
#include <string>
#include <utility>

namespace drape {

/// A std::bad_alloc that says what could not be allocated, where that is known: what() is one
/// line, e.g. "out of memory setting up the serial backend for 4000000 particles".
class OutOfMemory : public std::bad_alloc {
public:
    /// `what` is the whole message.
    explicit OutOfMemory(std::string what) : what_(std::move(what)) {}
    /// The message given.
    const char* what() const noexcept override { return what_.c_str(); }

private:
    std::string what_;
};

/// The one line to print for `e`: its message for an OutOfMemory, else "out of memory".
inline std::string out_of_memory_line(const std::bad_alloc& e) {
    return dynamic_cast<const OutOfMemory*>(&e) ? std::string(e.what()) : std::string("out of memory");
}

}  // namespace drape
