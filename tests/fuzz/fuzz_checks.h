// What the fuzz targets of the command line and of scene files both check: a failed promise
// aborts (libFuzzer's finding) naming the target, and a message is what a terminal may show.
#pragma once

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace drape::fuzz {

/// Aborts, naming `target` and what failed, unless `ok`.
inline void require(bool ok, const char* target, const char* what, const std::string& detail) {
    if (ok) return;
    std::fprintf(stderr, "%s: %s: %.300s\n", target, what, detail.c_str());
    std::abort();
}

/// One line, no control byte, short: short in characters, as printable() cuts (an argument or
/// a key of CJK letters is kept as letters, 3 bytes each).
inline void check_message(const char* target, const std::string& m) {
    const size_t chars = static_cast<size_t>(
        std::count_if(m.begin(), m.end(), [](char c) { return (static_cast<unsigned char>(c) & 0xC0) != 0x80; }));
    require(!m.empty() && chars < 400, target, "message empty or too long", m);
    for (unsigned char c : m) require(c >= 0x20 && c != 0x7F, target, "control byte in a message", m);
}

}  // namespace drape::fuzz
