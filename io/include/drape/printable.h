// Text from files, paths and command lines made safe for a one-line message on a terminal.
// Defined in drape_io.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace drape {

/// `bytes` as a one-line, terminal-safe text: printable ASCII and valid UTF-8 letters are
/// kept; control bytes (NUL, ESC, CR, LF...), C1 controls, bidirectional overrides, invalid
/// UTF-8 and the backslash are written as \xNN or \u{NNNN}. At most `max_chars` characters of
/// output are kept; a cut text ends in "..." followed by the full length in bytes.
std::string printable(std::string_view bytes, size_t max_chars = 4096);

/// printable() in single quotes, for echoing a token read from a file (cut at 32 characters).
std::string quoted(std::string_view bytes, size_t max_chars = 32);

}  // namespace drape
