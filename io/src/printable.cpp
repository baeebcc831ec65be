#include "drape/printable.h"

#include <cstdint>
#include <cstdio>

namespace drape {
namespace {

// Length of the valid UTF-8 sequence at s[i] (2 to 4 bytes) and its code point, or 0.
size_t utf8_sequence(std::string_view s, size_t i, uint32_t* cp) {
    const auto b = [&](size_t k) { return static_cast<unsigned char>(s[i + k]); };
    const unsigned char c = b(0);
    size_t n = 0;
    uint32_t min = 0;
    if (c >= 0xC2 && c <= 0xDF) { n = 2; *cp = c & 0x1F; min = 0x80; }
    else if (c >= 0xE0 && c <= 0xEF) { n = 3; *cp = c & 0x0F; min = 0x800; }
    else if (c >= 0xF0 && c <= 0xF4) { n = 4; *cp = c & 0x07; min = 0x10000; }
    else return 0;
    if (i + n > s.size()) return 0;
    for (size_t k = 1; k < n; ++k) {
        if ((b(k) & 0xC0) != 0x80) return 0;
        *cp = (*cp << 6) | (b(k) & 0x3F);
    }
    if (*cp < min || *cp > 0x10FFFF || (*cp >= 0xD800 && *cp <= 0xDFFF)) return 0;  // overlong, surrogate
    return n;
}

// Code points that a terminal acts on or that reorder or hide the text around them.
bool invisible_or_control(uint32_t cp) {
    return cp < 0xA0 || cp == 0xAD || (cp >= 0x200B && cp <= 0x200F) || (cp >= 0x2028 && cp <= 0x202E) ||
           (cp >= 0x2060 && cp <= 0x206F) || cp == 0xFEFF;
}

}  // namespace

std::string printable(std::string_view bytes, size_t max_chars) {
    std::string out;
    size_t shown = 0;  // characters of output, counting an escape as its length
    size_t i = 0;
    while (i < bytes.size()) {
        const unsigned char c = static_cast<unsigned char>(bytes[i]);
        std::string piece;
        size_t used = 1;
        uint32_t cp = 0;
        char buf[16];
        if (c >= 0x20 && c < 0x7F && c != '\\') {
            piece.assign(1, static_cast<char>(c));
        } else if (size_t n = c >= 0x80 ? utf8_sequence(bytes, i, &cp) : 0; n > 0) {
            used = n;
            if (invisible_or_control(cp)) {
                std::snprintf(buf, sizeof buf, "\\u{%04X}", static_cast<unsigned>(cp));
                piece = buf;
            } else {
                piece.assign(bytes.substr(i, n));
            }
        } else {
            std::snprintf(buf, sizeof buf, "\\x%02x", static_cast<unsigned>(c));
            piece = buf;
        }
        const size_t width = used > 1 && piece.size() == used ? 1 : piece.size();
        if (shown + width > max_chars) {
            out += "... (" + std::to_string(bytes.size()) + " bytes)";
            return out;
        }
        out += piece;
        shown += width;
        i += used;
    }
    return out;
}

std::string quoted(std::string_view bytes, size_t max_chars) {
    return "'" + printable(bytes, max_chars) + "'";
}

}  // namespace drape
