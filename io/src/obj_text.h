// The raw text of an OBJ file: one line splitter, and the checks tinyobjloader leaves out.
#pragma once

#include <string>
#include <string_view>

namespace drape {

/// Calls fn(line_number, line) for every line of `text` (numbered from 1, without its line
/// end). A line ends at LF, CRLF or a lone CR, as in tinyobjloader's own getline.
template <class Fn>
void for_each_line(std::string_view text, Fn&& fn) {
    long long number = 0;
    size_t pos = 0;
    while (pos < text.size()) {
        size_t eol = text.find_first_of("\r\n", pos);
        if (eol == std::string_view::npos) eol = text.size();
        fn(++number, text.substr(pos, eol - pos));
        pos = eol + 1;
        if (eol + 1 < text.size() && text[eol] == '\r' && text[eol + 1] == '\n') ++pos;
    }
}

/// What a cloth takes from an OBJ file, checked, in the form tinyobjloader is given.
struct ObjText {
    /// Only "v x y z" and "f a b c ..." lines (3+ corners, vertex indices only), LF-ended,
    /// with the file's own coordinate tokens: every other statement and every comment removed.
    std::string text;
    long long vertices = 0;          ///< "v" lines
    long long faces = 0;             ///< faces kept (3+ corners)
    long long short_faces = 0;       ///< faces with 1 or 2 corners (skipped)
    long long first_short_line = 0;  ///< line of the first of those
    bool has_content = false;        ///< anything besides blanks and comments (and a UTF-8 BOM)
};

/// Checks the raw bytes of an OBJ file (no NUL byte; every "v" has three finite coordinates
/// within float range; every face corner a well-formed index that names an existing vertex;
/// at most 255 corners) and fills `out`. Returns "" or a one-line message naming the line.
std::string clean_obj_text(std::string_view raw, ObjText* out);

}  // namespace drape
