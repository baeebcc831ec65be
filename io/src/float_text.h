// Floats as text in their shortest exact form (std::to_chars): what the exporters write, so a
// reader that rounds correctly (Python, USD) gets back the simulation's bits.
#pragma once

#include <charconv>
#include <string>

#include "drape/math.h"

namespace drape {

/// Appends the shortest decimal that reads back as `f`.
inline void append_float(std::string& out, float f) {
    char buf[24];
    const auto end = std::to_chars(buf, buf + sizeof buf, f).ptr;
    out.append(buf, end);
}

/// Appends "x<sep>y<sep>z".
inline void append_vec3(std::string& out, const Vec3& v, const char* sep) {
    append_float(out, v.x);
    out += sep;
    append_float(out, v.y);
    out += sep;
    append_float(out, v.z);
}

}  // namespace drape
