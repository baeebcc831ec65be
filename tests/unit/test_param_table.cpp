// The parameter table (drape/param_table.h): every entry complete, every key written and read
// back bit for bit, an out-of-range value refused naming the key (scene file) or the option
// (command line) and the range, and the README's table the one the table prints.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "cli/scene_options.h"
#include "drape/param_table.h"
#include "drape/scene_file.h"

namespace drape {
namespace {

TEST(ParamTable, EveryEntryIsComplete) {
    std::vector<std::string> keys, labels;
    for (const ParamSpec& p : param_table()) {
        EXPECT_EQ(param_spec_problem(p), "");
        keys.push_back(p.key);
        if (p.label) labels.push_back(p.label);
    }
    EXPECT_GE(keys.size(), 40u);
    auto unique = [](std::vector<std::string> v) {
        std::sort(v.begin(), v.end());
        return std::adjacent_find(v.begin(), v.end()) == v.end();
    };
    EXPECT_TRUE(unique(keys));
    EXPECT_TRUE(unique(labels));
}

// The check finds each missing or wrong field (so the test above can fail).
TEST(ParamTable, AnIncompleteEntryIsFound) {
    const ParamSpec good = param("contact.friction");
    ASSERT_EQ(param_spec_problem(good), "");
    auto broken = [&](auto change) {
        ParamSpec p = good;
        change(p);
        return param_spec_problem(p);
    };
    EXPECT_NE(broken([](ParamSpec& p) { p.help = ""; }), "");
    EXPECT_NE(broken([](ParamSpec& p) { p.what = nullptr; }), "");
    EXPECT_NE(broken([](ParamSpec& p) { p.unit = nullptr; }), "");
    EXPECT_NE(broken([](ParamSpec& p) { p.ref = nullptr; }), "");
    EXPECT_NE(broken([](ParamSpec& p) { p.key = ""; }), "");
    EXPECT_NE(broken([](ParamSpec& p) { p.cli = ParamCli::None; }), "") << "a flag without its form";
    EXPECT_NE(broken([](ParamSpec& p) { p.flag = "friction"; }), "");
    EXPECT_NE(broken([](ParamSpec& p) { p.range.hi = -1.0; }), "") << "lo above hi";
    EXPECT_NE(broken([](ParamSpec& p) { p.range.lo = 0.5; }), "") << "the default 0.4 is outside";
    EXPECT_NE(broken([](ParamSpec& p) { p.slider_hi = 2.0f; }), "") << "a slider beyond the range";
}

// Sets p's value in `s` to one inside its range and unlike its default.
void change_value(const ParamSpec& p, SceneDesc& s) {
    const ParamRef r = p.ref(s);
    const float tries[] = {0.37f, 0.0625f, 0.73f, 1.5f, -0.25f};
    if (auto* f = std::get_if<float*>(&r)) {
        for (float t : tries) {
            const float old = **f;
            **f = t;
            if (t != old && check_param(p, s).empty()) return;
            **f = old;
        }
        ADD_FAILURE() << p.key << ": no value to try";
    }
    if (auto* i = std::get_if<int*>(&r)) **i = **i == static_cast<int>(p.range.lo) + 1 ? **i + 1 : static_cast<int>(p.range.lo) + 1;
    if (auto* b = std::get_if<bool*>(&r)) **b = !**b;
    if (auto* v = std::get_if<Vec3*>(&r)) **v = Vec3{0.125f, 0.25f, -0.375f};
    if (auto* str = std::get_if<std::string*>(&r)) **str = "serial";
    if (auto* m = std::get_if<SolveMode*>(&r)) **m = SolveMode::Coloring;
    if (auto* path = std::get_if<ParamPath>(&r)) *path->path = "/abs/cloth.obj";
    if (auto* g = std::get_if<GridSpec*>(&r)) (*g)->nx = 7;
    if (auto* pins = std::get_if<ParamPins>(&r)) *pins->pins = Pins::TopCorners;
    if (auto* radius = std::get_if<ParamRadius>(&r)) *radius->value = 0.02f;
    if (auto* c = std::get_if<ParamColliders>(&r)) c->list->push_back(sphere_collider(Vec3{0.0f, 0.5f, 0.0f}, 0.25f));
}

// Each key alone off its default: written, read back over a default scene, written again the same.
TEST(ParamTable, EveryKeyRoundTrips) {
    for (const ParamSpec& p : param_table()) {
        SceneDesc s;
        if (p.cloth == ParamCloth::Mesh && std::string(p.key) != "cloth.mesh") s.mesh_path = "/abs/cloth.obj";
        const std::string before = write_scene_file(s);
        change_value(p, s);
        ASSERT_EQ(validate_scene(s), "") << p.key;
        const std::string text = write_scene_file(s);
        EXPECT_NE(text, before) << p.key << " is not written";
        Result<SceneDesc> back = parse_scene_file(text, SceneDesc());
        ASSERT_TRUE(back) << p.key << ": " << back.error();
        EXPECT_EQ(write_scene_file(back.value()), text) << p.key;
        const ParamRef a = p.ref(s), b = p.ref(back.value());
        if (auto* f = std::get_if<float*>(&a)) {
            EXPECT_EQ(std::memcmp(*f, std::get<float*>(b), sizeof(float)), 0) << p.key;
        }
        if (auto* i = std::get_if<int*>(&a)) {
            EXPECT_EQ(**i, *std::get<int*>(b)) << p.key;
        }
        if (auto* v = std::get_if<Vec3*>(&a)) {
            EXPECT_EQ(std::memcmp(*v, std::get<Vec3*>(b), sizeof(Vec3)), 0) << p.key;
        }
    }
}

// A value just outside the range as JSON text ("" when the range has no bound to cross).
std::string outside(const ParamSpec& p, bool* is_vector = nullptr) {
    const ParamRef r = param_ref(p, SceneDesc());
    const ParamRange& g = p.range;
    std::ostringstream o;
    o.precision(17);
    if (is_vector) *is_vector = std::holds_alternative<Vec3*>(r);
    if (std::holds_alternative<Vec3*>(r)) {
        o << 2.0 * g.hi + 1.0;
        return o.str();
    }
    if (!std::holds_alternative<float*>(r) && !std::holds_alternative<int*>(r)) return "";
    const bool whole = std::holds_alternative<int*>(r);
    if (g.hi < 1e300 && !(whole && g.hi >= 2147483647.0)) o << (whole ? g.hi + 1.0 : 2.0 * g.hi + 1.0);
    else if (g.lo > -1e300) o << (g.lo_open ? g.lo : g.lo - 1.0);
    return o.str();
}

// The scene file: "group.leaf: <what> must be ... <range>", one line.
TEST(ParamTable, OutOfRangeInAFileNamesTheKeyAndTheRange) {
    int checked = 0;
    for (const ParamSpec& p : param_table()) {
        bool vec = false;
        const std::string bad = outside(p, &vec);
        if (bad.empty()) continue;
        const std::string key = p.key, value = vec ? "[" + bad + ", 0, 0]" : bad;
        const size_t dot = key.find('.');
        // A mesh's keys apply to a mesh (read by build_cloth, not here).
        const std::string mesh = p.cloth == ParamCloth::Mesh ? "\"mesh\": \"/abs/cloth.obj\", " : "";
        const std::string doc = dot == std::string::npos ? "{\"" + key + "\": " + value + "}"
                                                         : "{\"" + key.substr(0, dot) + "\": {" + mesh + "\"" +
                                                               key.substr(dot + 1) + "\": " + value + "}}";
        Result<SceneDesc> s = parse_scene_file(doc, SceneDesc());
        ASSERT_FALSE(s) << doc;
        EXPECT_NE(s.error().find(key + ": "), std::string::npos) << s.error();  // a mesh's: "cloth.mesh and ..."
        EXPECT_NE(s.error().find(range_text(p)), std::string::npos) << s.error();
        EXPECT_EQ(s.error().find('\n'), std::string::npos);
        ++checked;
    }
    EXPECT_GE(checked, 25);
}

// The command line: "--flag: <what> must be ... <range>" from scene_from_options.
TEST(ParamTable, OutOfRangeOnTheCommandLineNamesTheOptionAndTheRange) {
    int checked = 0;
    for (const ParamSpec& p : param_table()) {
        bool vec = false;
        const std::string bad = outside(p, &vec);
        if (bad.empty() || p.cli != ParamCli::Value) continue;
        CLI::App app;
        SceneOptions o;
        add_scene_options(&app, o);
        const std::string value = vec ? bad + ",0,0" : bad;
        std::vector<std::string> args = {value, p.flag, "4", "--grid"};  // CLI11 parses a reversed vector
        app.parse(args);
        Result<SceneDesc> s = scene_from_options(o, 4);
        ASSERT_FALSE(s) << p.flag << " " << value;
        EXPECT_EQ(s.error().rfind(std::string(p.flag) + ": ", 0), 0u) << s.error();
        EXPECT_NE(s.error().find(range_text(p)), std::string::npos) << s.error();
        ++checked;
    }
    EXPECT_GE(checked, 15);
}

// The README's table between its markers is what `drape params --markdown` prints.
TEST(ParamTable, TheReadmeTableIsTheGeneratedOne) {
    std::ifstream in(DRAPE_README);
    ASSERT_TRUE(in) << DRAPE_README;
    std::stringstream text;
    text << in.rdbuf();
    const std::string readme = text.str(), begin = "<!-- params:begin", end = "<!-- params:end -->";
    const size_t a = readme.find(begin), b = readme.find(end);
    ASSERT_NE(a, std::string::npos);
    ASSERT_NE(b, std::string::npos);
    const size_t from = readme.find('\n', a) + 1;
    EXPECT_EQ(readme.substr(from, b - from), param_table_markdown())
        << "regenerate it: build/app/drape params --markdown (README.md, between the params markers)";
}

}  // namespace
}  // namespace drape
