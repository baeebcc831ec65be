// Reading a whole input file (an OBJ mesh, a scene file) with limits.
#pragma once

#include <string>

namespace drape {

/// Reads the regular file `path` of at most `max_bytes` bytes into *out. Returns "" or why not,
/// in words and without the path (e.g. "no such file", "is a pipe (FIFO), not a regular file").
/// Pipes and devices are refused before they are opened (a FIFO would block, /dev/zero never
/// ends), the opened file is checked again, and never more than max_bytes + 1 bytes are read.
/// Out of memory throws std::bad_alloc.
std::string read_regular_file(const std::string& path, long long max_bytes, std::string* out);

}  // namespace drape
