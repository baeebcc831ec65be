// OBJ text that tries to fool the checks: line ends, comments, byte-order marks, huge or
// relative indices, and bytes that must not reach a terminal. Parsed from memory (parse_obj).
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "drape/mesh.h"
#include "mesh_test_util.h"

namespace drape {
namespace {

const char* kSquareText = "v 0 0 0\nv 1 0 0\nv 1 0 1\nv 0 0 1\n";

Result<PolygonMesh> parse(const std::string& text, std::vector<std::string>* warnings = nullptr) {
    return parse_obj(text, "t.obj", warnings);
}

// Parses `text`, expects a failure whose message contains `needle`, and returns the message.
std::string expect_text_failure(const std::string& text, const std::string& needle) {
    Result<PolygonMesh> r = parse(text);
    EXPECT_FALSE(r.ok()) << "accepted: " << text.substr(0, 200);
    if (r.ok()) return "";
    EXPECT_NE(r.error().find(needle), std::string::npos) << "message: " << r.error();
    EXPECT_EQ(r.error().rfind("t.obj: ", 0), 0u) << "message names no file: " << r.error();
    return r.error();
}

// A message fit for a terminal line: short, no control byte, nothing outside printable ASCII
// and UTF-8 letters.
void expect_safe(const std::string& message) {
    EXPECT_LT(message.size(), 300u) << message.substr(0, 400);
    for (unsigned char c : message) EXPECT_TRUE(c >= 0x20 && c != 0x7F) << "byte " << int(c) << " in: " << message;
}

std::vector<std::vector<int>> faces_of(const std::string& text) {
    Result<PolygonMesh> r = parse(text);
    EXPECT_TRUE(r.ok()) << r.error();
    return r.ok() ? r.value().faces : std::vector<std::vector<int>>{};
}

TEST(ObjTextBadInput, EveryLineEndIsALineEnd) {
    const std::string lf = std::string(kSquareText) + "f 1 2 3\nf 1 3 4\n";
    std::string cr = lf, crlf;
    for (char& c : cr) c = c == '\n' ? '\r' : c;
    for (char c : lf) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
    const auto expected = faces_of(lf);
    ASSERT_EQ(expected.size(), 2u);
    EXPECT_EQ(faces_of(cr), expected);
    EXPECT_EQ(faces_of(crlf), expected);
    EXPECT_EQ(faces_of("v 0 0 0\rv 1 0 0\r\nv 0 0 1\nf 1 2 3"), (std::vector<std::vector<int>>{{0, 1, 2}}));
}

TEST(ObjTextBadInput, CarriageReturnsHideNothingFromTheChecks) {
    // With CR-only line ends the checks once saw one long line, and the loader many.
    expect_text_failure("v 0 0 0\rv nan 0 0\rv 0 0 1\rf 1 2 3\r", "line 2: coordinate 'nan' is not a finite number");
    std::string text, face = "f";
    for (int i = 0; i < 300; ++i) {
        text += "v " + std::to_string(i % 17) + " 0 " + std::to_string(i / 17) + "\r";
        face += " " + std::to_string(i + 1);
    }
    expect_text_failure(text + face + "\r", "line 301: a face with 300 corners (at most 255)");
}

TEST(ObjTextBadInput, ByteOrderMarkIsSkipped) {
    Result<PolygonMesh> r = parse("\xEF\xBB\xBFv 5 0 0\nv 1 0 0\nv 0 0 1\nf 1 2 3\n");
    ASSERT_TRUE(r.ok()) << r.error();
    ASSERT_EQ(r.value().vertices.size(), 3u);  // the first vertex is not lost
    EXPECT_EQ(r.value().vertices[0].x, 5.0f);
    expect_text_failure("\xEF\xBB\xBF", "file is empty");
}

TEST(ObjTextBadInput, CommentsEndEveryStatement) {
    EXPECT_EQ(faces_of(std::string(kSquareText) + "f 1 2 3 # a comment\nf 1 3 4#another\n"),
              (std::vector<std::vector<int>>{{0, 1, 2}, {0, 2, 3}}));
    Result<PolygonMesh> r = parse("v 0 0 0#c\nv 1 0 0 # c\nv 0 0 1\t#\nf 1 2 3\n");
    ASSERT_TRUE(r.ok()) << r.error();
    EXPECT_EQ(r.value().vertices[1].x, 1.0f);
    expect_text_failure("v 0 0 # 1\nv 1 0 0\nv 0 0 1\nf 1 2 3\n", "line 1: a vertex needs three coordinates");
}

TEST(ObjTextBadInput, HugeIndicesAreReportedAsWritten) {
    // The loader's atoi wraps 99999999999 to 1215752191.
    const std::string m = expect_text_failure(std::string(kSquareText) + "f 1 2 99999999999\n",
                                              "line 5: face 1 uses vertex 99999999999, but the file has 4 vertices");
    EXPECT_EQ(m.find("1215752191"), std::string::npos) << m;
    expect_text_failure(std::string(kSquareText) + "f 1 2 123456789012345678901234567890\n",
                        "uses vertex '123456789012345678901234567890', but the file has 4 vertices");
    expect_text_failure(std::string(kSquareText) + "f 1 2 -99999999999\n", "relative vertex -99999999999");
}

TEST(ObjTextBadInput, RelativeIndices) {
    expect_text_failure(std::string(kSquareText) + "f -10 -2 -1\n",
                        "line 5: face 1 uses relative vertex -10 (counting back from the last vertex read), but only 4 "
                        "vertices come before it");
    // Relative to the vertices read so far, not to all in the file.
    expect_text_failure("v 0 0 0\nv 1 0 0\nf -3 -2 -1\nv 0 0 1\n", "only 2 vertices come before it");
    EXPECT_EQ(faces_of(std::string(kSquareText) + "f -4 -3 -2\nv 2 0 2\nf -1 -3 -2\n"),
              (std::vector<std::vector<int>>{{0, 1, 2}, {4, 2, 3}}));
    expect_text_failure(std::string(kSquareText) + "f 1 0 2\n", "uses vertex 0, but OBJ indices start at 1");
}

TEST(ObjTextBadInput, ForwardReferencesAreValid) {
    EXPECT_EQ(faces_of("f 1 2 3\nv 0 0 0\nv 1 0 0\nv 0 0 1\n"), (std::vector<std::vector<int>>{{0, 1, 2}}));
}

TEST(ObjTextBadInput, CornerSyntax) {
    EXPECT_EQ(faces_of(std::string(kSquareText) + "f 1/1 2/2 3/3\nf 1//7 3//7 4//7\nf 1/2/3 3/2/3 4/2/3\n").size(), 3u);
    for (const char* bad : {"f 1/2/3/4 2 3", "f 1// 2 3", "f 1/ 2 3", "f /1 2 3", "f a b c", "f 1x 2 3", "f 1.0 2 3"})
        expect_text_failure(std::string(kSquareText) + bad + "\n", "is not a face corner (v, v/vt, v//vn or v/vt/vn)");
    expect_text_failure(std::string(kSquareText) + "f 1/0 2/1 3/1\n",
                        "has a texture or normal index that is not a valid index");
    expect_text_failure(std::string(kSquareText) + "f 1//99999999999 2 3\n", "texture or normal index");
}

TEST(ObjTextBadInput, ShortFacesAreSkippedWithAWarning) {
    std::vector<std::string> warnings;
    Result<PolygonMesh> r = parse(std::string(kSquareText) + "f 1 2\nf 1 2 3\nf 3\n", &warnings);
    ASSERT_TRUE(r.ok()) << r.error();
    EXPECT_EQ(r.value().faces.size(), 1u);
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_EQ(warnings[0], "t.obj: 2 faces with fewer than 3 corners skipped (the first on line 5)");
    expect_text_failure(std::string(kSquareText) + "f 1 9\nf 1 2 3\n",
                        "line 5: face 1 uses vertex 9");  // still checked
}

TEST(ObjTextBadInput, UnusedStatementsAreIgnored) {
    std::vector<std::string> warnings;
    const std::string text = std::string("mtllib cloth.mtl\no cloth\ng a b\nusemtl \x1b[2J\ns 1\n") + kSquareText +
                             "vn 0 1 0\nvt nan inf\nvw 0 1e30 0.5\nl 1 99999999999\np 0\nf 1 2 3\n";
    Result<PolygonMesh> r = parse(text, &warnings);
    ASSERT_TRUE(r.ok()) << r.error();
    EXPECT_EQ(r.value().faces.size(), 1u);
    EXPECT_TRUE(warnings.empty()) << warnings[0];
}

TEST(ObjTextBadInput, NumbersAtTheEdgesOfFloat) {
    Result<PolygonMesh> r = parse("v 1e-400 0 0\nv 1e38 0 0\nv 0 0 -1e38\nf 1 2 3\n");
    ASSERT_TRUE(r.ok()) << r.error();
    EXPECT_EQ(r.value().vertices[0].x, 0.0f);
    EXPECT_EQ(r.value().vertices[1].x, 1e38f);
    expect_text_failure("v 0 0 0\nv 1.1e38 0 0\nv 0 0 1\nf 1 2 3\n", "line 2: coordinate '1.1e38' is too large");
    expect_text_failure("v 0 0 0\nv 1e400 0 0\nv 0 0 1\nf 1 2 3\n", "coordinate '1e400' is too large");
    expect_text_failure("v 0 0 0\nv 1 0x10 0\nv 0 0 1\nf 1 2 3\n", "coordinate '0x10' is not a finite number");
    const std::string digits = "0." + std::string(80, '0') + "1";
    expect_text_failure("v " + digits + " 0 0\n", "is too long to be a number (83 bytes)");
}

TEST(ObjTextBadInput, EchoedBytesAreQuotedAndCut) {
    // A megabyte-long token: the message stays short.
    expect_safe(expect_text_failure("v 0 0 " + std::string(1 << 20, '7') + "x\n", "... (1048577 bytes)"));
    // Terminal escapes (set the window title, clear the screen) come out as text.
    const std::string m = expect_text_failure("v 0 0 \x1b]0;owned\x07\x1b[2J\n", "not a finite number");
    expect_safe(m);
    EXPECT_NE(m.find("'\\x1b]0;owned\\x07\\x1b[2J'"), std::string::npos) << m;
    // Invalid UTF-8, a C1 control in UTF-8, a right-to-left override; letters stay readable.
    const std::string u = expect_text_failure("v 0 0 \xff\xc2\x9b\xe2\x80\xae\xc3\xa9\n", "not a finite number");
    expect_safe(u);
    EXPECT_NE(u.find("'\\xff\\u{009B}\\u{202E}\xc3\xa9'"), std::string::npos) << u;
}

TEST(ObjTextBadInput, NulBytesMarkABinaryFile) {
    const std::string m = expect_text_failure(std::string(kSquareText) + "f 1 2 3\n" + std::string("\0\x01\x02", 3) +
                                                  "\n",
                                              "line 6: a NUL byte: this is a binary file, not OBJ text");
    expect_safe(m);
    expect_text_failure(std::string("v 0 0 0\0 junk\n", 14), "line 1: a NUL byte");
}

TEST(ObjTextBadInput, ThePathIsPrintableToo) {
    drape_test::ScratchDir dir;
    const std::string path = dir.write("odd\x1b[2Jname.obj", "v 0 0 0\n");
    Result<PolygonMesh> r = read_obj(path);
    ASSERT_FALSE(r.ok());
    expect_safe(r.error());
    EXPECT_NE(r.error().find("odd\\x1b[2Jname.obj: no triangles"), std::string::npos) << r.error();
}

}  // namespace
}  // namespace drape
