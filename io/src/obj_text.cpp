// Checks on an OBJ file's raw text, and the cleaned text handed to tinyobjloader. Both read
// the same lines (for_each_line), so nothing the checks see differs from what the loader reads.
#include "obj_text.h"

#include <charconv>
#include <climits>
#include <cmath>
#include <string>
#include <system_error>
#include <vector>

#include "drape/printable.h"

namespace drape {
namespace {

// Largest polygon tinyobjloader reads intact (its per-face corner count is an unsigned char).
constexpr size_t kMaxFaceCorners = 255;
// Largest coordinate magnitude: below FLT_MAX, so the loader's own rounding of a decimal
// cannot overflow the float it stores.
constexpr double kMaxCoordinate = 1e38;
// Longest coordinate token: 17 significant digits, sign, point and exponent take 24; a longer
// one is not a number any exporter writes, and its digits could overflow the loader's parser.
constexpr size_t kMaxNumberLength = 64;

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\v' || c == '\f'; }

// The whitespace-separated tokens of a line, up to a '#' comment.
void split_tokens(std::string_view line, std::vector<std::string_view>* tokens) {
    tokens->clear();
    size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && is_blank(line[i])) ++i;
        if (i == line.size() || line[i] == '#') return;
        const size_t start = i;
        while (i < line.size() && !is_blank(line[i]) && line[i] != '#') ++i;
        tokens->push_back(line.substr(start, i - start));
    }
}

std::string at_line(long long line) { return "line " + std::to_string(line) + ": "; }

// "" when `tok` is a finite coordinate within kMaxCoordinate, else why not.
std::string check_coordinate(std::string_view tok) {
    if (tok.size() > kMaxNumberLength)
        return "coordinate " + drape::quoted(tok) + " is too long to be a number (" + std::to_string(tok.size()) + " bytes)";
    std::string_view digits = tok;
    if (!digits.empty() && digits[0] == '+') digits.remove_prefix(1);  // from_chars takes no '+'
    double value = 0.0;
    const auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (ptr != digits.data() + digits.size() || digits.empty() || ec == std::errc::invalid_argument)
        return "coordinate " + drape::quoted(tok) + " is not a finite number";
    if (ec == std::errc::result_out_of_range) {
        // The mantissa has at most kMaxNumberLength digits: out of range with a negative
        // exponent is a value that rounds to 0, which the loader reads as 0.
        const bool tiny = digits.find("e-") != std::string_view::npos || digits.find("E-") != std::string_view::npos;
        if (tiny) return "";
    } else if (!std::isfinite(value)) {
        return "coordinate " + drape::quoted(tok) + " is not a finite number";
    } else if (std::fabs(value) <= kMaxCoordinate) {
        return "";
    }
    return "coordinate " + drape::quoted(tok) + " is too large (at most 1e38 in magnitude)";
}

// Parses an OBJ index: an optional sign and decimal digits.
bool parse_index(std::string_view s, long long* value, bool* overflow) {
    *overflow = false;
    bool negative = false;
    if (!s.empty() && (s[0] == '+' || s[0] == '-')) {
        negative = s[0] == '-';
        s.remove_prefix(1);
    }
    if (s.empty() || s[0] < '0' || s[0] > '9') return false;
    unsigned long long magnitude = 0;
    const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), magnitude);
    if (ptr != s.data() + s.size()) return false;
    if (ec == std::errc::result_out_of_range || magnitude > static_cast<unsigned long long>(LLONG_MAX)) {
        *overflow = true;
        return true;
    }
    *value = negative ? -static_cast<long long>(magnitude) : static_cast<long long>(magnitude);
    return true;
}

struct FaceContext {
    long long line, face, vertices_before, vertices_total;
};

// Checks one corner "v", "v/vt", "v//vn" or "v/vt/vn"; on success *vertex is its vertex index
// as written (relative indices stay relative: the loader counts the same vertices).
std::string check_corner(std::string_view tok, const FaceContext& f, long long* vertex) {
    const std::string where = at_line(f.line) + "face " + std::to_string(f.face);
    std::string_view parts[3];
    size_t n = 0, start = 0;
    for (size_t i = 0; i <= tok.size(); ++i) {
        if (i < tok.size() && tok[i] != '/') continue;
        if (n == 3) return where + ": " + drape::quoted(tok) + " is not a face corner (v, v/vt, v//vn or v/vt/vn)";
        parts[n++] = tok.substr(start, i - start);
        start = i + 1;
    }
    const bool shape_ok = (n == 1) || (n == 2 && !parts[1].empty()) || (n == 3 && !parts[2].empty());
    long long v = 0;
    bool overflow = false;
    if (!shape_ok || !parse_index(parts[0], &v, &overflow))
        return where + ": " + drape::quoted(tok) + " is not a face corner (v, v/vt, v//vn or v/vt/vn)";
    for (size_t k = 1; k < n; ++k) {  // texture and normal indices: unused, but must be numbers
        long long other = 0;
        bool big = false;
        if (parts[k].empty()) continue;
        if (!parse_index(parts[k], &other, &big) || big || other == 0 || other > INT_MAX || other < -INT_MAX)
            return where + ": " + drape::quoted(tok) + " has a texture or normal index that is not a valid index";
    }
    const std::string has = std::to_string(f.vertices_total) + " vertices";
    if (overflow) return where + " uses vertex " + drape::quoted(parts[0]) + ", but the file has " + has;
    if (v == 0) return where + " uses vertex 0, but OBJ indices start at 1";
    if (v > f.vertices_total)
        return where + " uses vertex " + std::to_string(v) + ", but the file has " + has;
    if (v < 0 && -v > f.vertices_before)
        return where + " uses relative vertex " + std::to_string(v) + " (counting back from the last vertex read), but only " +
               std::to_string(f.vertices_before) + " vertices come before it";
    *vertex = v;
    return "";
}

// A "v" line: three checked coordinates, written to out->text as the file spelled them.
std::string clean_vertex(long long line, const std::vector<std::string_view>& tokens, ObjText* out) {
    if (tokens.size() < 4) return at_line(line) + "a vertex needs three coordinates";
    for (size_t k = 1; k <= 3; ++k) {
        const std::string why = check_coordinate(tokens[k]);
        if (!why.empty()) return at_line(line) + why;
    }
    out->text += 'v';
    for (size_t k = 1; k <= 3; ++k) {
        out->text += ' ';
        out->text += tokens[k];
    }
    out->text += '\n';
    return "";
}

// An "f" line: every corner checked; kept (vertex indices only) if it has 3+ corners.
std::string clean_face(const FaceContext& face, const std::vector<std::string_view>& tokens, ObjText* out) {
    const size_t corners = tokens.size() - 1;
    if (corners > kMaxFaceCorners)
        return at_line(face.line) + "a face with " + std::to_string(corners) + " corners (at most " +
               std::to_string(kMaxFaceCorners) + ")";
    std::string cleaned = "f";
    for (size_t k = 1; k < tokens.size(); ++k) {
        long long v = 0;
        const std::string why = check_corner(tokens[k], face, &v);
        if (!why.empty()) return why;
        cleaned += ' ' + std::to_string(v);
    }
    if (corners < 3) {
        if (out->short_faces++ == 0) out->first_short_line = face.line;
        return "";
    }
    out->text += cleaned;
    out->text += '\n';
    ++out->faces;
    return "";
}

}  // namespace

std::string clean_obj_text(std::string_view raw, ObjText* out) {
    *out = ObjText{};
    if (raw.substr(0, 3) == "\xEF\xBB\xBF") raw.remove_prefix(3);  // a UTF-8 byte-order mark

    // First pass: the vertex count, which positive face indices are checked against.
    std::string error;
    std::vector<std::string_view> tokens;
    long long total = 0;
    for_each_line(raw, [&](long long line, std::string_view text) {
        if (!error.empty()) return;
        if (text.find('\0') != std::string_view::npos) {
            error = at_line(line) + "a NUL byte: this is a binary file, not OBJ text";
            return;
        }
        split_tokens(text, &tokens);
        if (!tokens.empty() && tokens[0] == "v") ++total;
    });
    if (!error.empty()) return error;
    if (total > INT_MAX) return "more than " + std::to_string(INT_MAX) + " vertices";

    long long before = 0;
    for_each_line(raw, [&](long long line, std::string_view text) {
        if (!error.empty()) return;
        split_tokens(text, &tokens);
        if (tokens.empty()) return;
        out->has_content = true;
        if (tokens[0] == "v") {
            error = clean_vertex(line, tokens, out);
            ++before;
        } else if (tokens[0] == "f") {
            error = clean_face(FaceContext{line, out->faces + out->short_faces + 1, before, total}, tokens, out);
        }  // normals, texture coordinates, groups, materials: unused
    });
    out->vertices = total;
    return error;
}

}  // namespace drape
