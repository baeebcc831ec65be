// What the parameter table says about a value (param_table.h): the range checks, their
// messages and the README's table.
#include <charconv>
#include <cmath>
#include <cstdio>

#include "drape/param_table.h"

namespace drape {

namespace {

constexpr double kNone = 1e300;  // ParamRange's "no bound"

std::string num(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

std::string unit_suffix(const ParamSpec& p) { return *p.unit ? std::string(" ") + p.unit : std::string(); }

bool is_int(const ParamSpec& p, const SceneDesc& s) { return std::holds_alternative<int*>(param_ref(p, s)); }

bool inside(double v, const ParamRange& r) {
    if (!std::isfinite(v)) return false;
    if (r.lo > -kNone && (r.lo_open ? !(v > r.lo) : !(v >= r.lo))) return false;
    if (r.hi < kNone && (r.hi_open ? !(v < r.hi) : !(v <= r.hi))) return false;
    return true;
}

// An interval in words: "in [0, 1]", ">= 0", "in 4..64"; "" for any finite value.
std::string interval(const ParamRange& r, bool whole) {
    const bool lo = r.lo > -kNone, hi = r.hi < kNone && !(whole && r.hi >= 2147483647.0);
    if (whole && lo && hi) return "in " + num(r.lo) + ".." + num(r.hi);
    if (lo && hi)
        return std::string("in ") + (r.lo_open ? "(" : "[") + num(r.lo) + ", " + num(r.hi) + (r.hi_open ? ")" : "]");
    if (lo) return (r.lo_open ? "> " : ">= ") + num(r.lo);
    if (hi) return (r.hi_open ? "< " : "<= ") + num(r.hi);
    return "";
}

std::string shortest(float f) {
    char buf[32];
    return std::string(buf, std::to_chars(buf, buf + sizeof buf, f).ptr);
}

// True when the value's address lies inside `params` (the entry is a SimParams field).
template <class T>
bool in_params(const T* field, const SimParams& params) {
    const char* a = reinterpret_cast<const char*>(field);
    const char* b = reinterpret_cast<const char*>(&params);
    return a >= b && a < b + sizeof(SimParams);
}

bool in_sim_params(const ParamSpec& p, const SceneDesc& s) {
    const ParamRef r = param_ref(p, s);
    if (auto* f = std::get_if<float*>(&r)) return in_params(*f, s.params);
    if (auto* i = std::get_if<int*>(&r)) return in_params(*i, s.params);
    if (auto* v = std::get_if<Vec3*>(&r)) return in_params(*v, s.params);
    return false;
}

bool applies(const ParamSpec& p, const SceneDesc& s) {
    const ParamCloth cloth = s.mesh_path.empty() ? ParamCloth::Grid : ParamCloth::Mesh;
    return p.cloth == ParamCloth::Any || p.cloth == cloth;
}

}  // namespace

std::string check_param(const ParamSpec& p, const SceneDesc& s) {
    const ParamRef r = param_ref(p, s);
    const ParamRange& range = p.range;
    const std::string in = interval(range, is_int(p, s));
    if (auto* f = std::get_if<float*>(&r)) {
        if (inside(**f, range)) return "";
        return std::string(p.what) + " must be a finite number" + (in.empty() ? "" : " " + in) +
               (in.empty() && *p.unit ? " (" + std::string(p.unit) + ")" : unit_suffix(p));
    }
    if (auto* i = std::get_if<int*>(&r)) return inside(**i, range) ? "" : std::string(p.what) + " must be " + in + unit_suffix(p);
    if (auto* v = std::get_if<Vec3*>(&r)) {
        const Vec3 x = **v;
        const bool finite = std::isfinite(x.x) && std::isfinite(x.y) && std::isfinite(x.z);
        if (range.length) {
            if (finite && length(x) <= static_cast<float>(range.hi)) return "";
            return std::string(p.what) + " must be finite and at most " + num(range.hi) + unit_suffix(p);
        }
        if (finite && inside(x.x, range) && inside(x.y, range) && inside(x.z, range)) return "";
        return std::string(p.what) + " must be finite and within +-" + num(range.hi) + unit_suffix(p);
    }
    return "";
}

std::string check_sim_param_ranges(const SimParams& params) {
    SceneDesc s;
    s.params = params;
    s.params.colliders.clear();  // not numbers; validate_params checks them
    for (const ParamSpec& p : param_table()) {
        if (!in_sim_params(p, s)) continue;
        std::string err = check_param(p, s);
        if (!err.empty()) return err;
    }
    return "";
}

std::string check_scene_param_ranges(const SceneDesc& s) {
    for (const ParamSpec& p : param_table()) {
        if (!applies(p, s) || in_sim_params(p, s)) continue;
        std::string err = check_param(p, s);
        if (!err.empty()) return err;
    }
    return "";
}

std::string range_text(const ParamSpec& p) {
    const ParamRef r = param_ref(p, SceneDesc());
    if (std::holds_alternative<Vec3*>(r))
        return (p.range.length ? "at most " : "within +-") + num(p.range.hi);
    if (!std::holds_alternative<float*>(r) && !std::holds_alternative<int*>(r)) return "";
    const std::string in = interval(p.range, std::holds_alternative<int*>(r));
    return in.rfind("in ", 0) == 0 ? in.substr(3) : in.empty() ? "finite" : in;
}

std::string default_text(const ParamSpec& p) {
    if (p.default_doc) return p.default_doc;
    SceneDesc s;
    const ParamRef r = param_ref(p, s);
    if (auto* f = std::get_if<float*>(&r)) return shortest(**f);
    if (auto* i = std::get_if<int*>(&r)) return std::to_string(**i);
    if (auto* b = std::get_if<bool*>(&r)) return **b ? "true" : "false";
    if (auto* v = std::get_if<Vec3*>(&r))
        return "[" + shortest((*v)->x) + ", " + shortest((*v)->y) + ", " + shortest((*v)->z) + "]";
    if (auto* m = std::get_if<SolveMode*>(&r)) return to_string(**m);
    if (auto* str = std::get_if<std::string*>(&r)) return **str;
    if (auto* pins = std::get_if<ParamPins>(&r)) return to_string(*pins->pins);
    return "";
}

std::string param_spec_problem(const ParamSpec& p) {
    const std::string key = p.key && *p.key ? p.key : "(no key)";
    if (!p.key || !*p.key) return "an entry has no key";
    if (!p.ref) return key + ": no ref (where its value lives)";
    if (!p.what || !*p.what) return key + ": no subject for its messages (what)";
    if (!p.unit) return key + ": no unit (\"\" for none)";
    if (!p.help || !*p.help) return key + ": no help";
    if ((p.cli == ParamCli::None) != (p.flag == nullptr)) return key + ": a flag needs its ParamCli and the reverse";
    if (p.flag && std::string(p.flag).rfind("--", 0) != 0) return key + ": a flag starts with --";
    const ParamRef r = param_ref(p, SceneDesc());
    const bool number = std::holds_alternative<float*>(r) || std::holds_alternative<int*>(r) ||
                        std::holds_alternative<Vec3*>(r);
    if (!(p.range.lo <= p.range.hi)) return key + ": a range with lo above hi";
    if (std::holds_alternative<Vec3*>(r) && !(p.range.hi < kNone)) return key + ": a vector needs a bound";
    if (std::holds_alternative<bool*>(r) && p.cli == ParamCli::Value) return key + ": a switch is a Flag, NoFlag or OnOff";
    if (!number && !std::holds_alternative<bool*>(r) && p.cli != ParamCli::None && p.cli != ParamCli::Custom)
        return key + ": a value of its own syntax is given by a Custom option";
    if (p.label && !(p.slider_lo < p.slider_hi && inside(p.slider_lo, p.range) && inside(p.slider_hi, p.range)))
        return key + ": the slider's range must be increasing and inside the parameter's";
    if (number && !check_param(p, SceneDesc()).empty()) return key + ": its default is outside its range";
    return "";
}

std::string param_table_markdown() {
    auto cell = [](std::string t) {
        std::string out;
        for (char c : t) out += c == '|' ? std::string("\\|") : std::string(1, c);
        return out;
    };
    std::string out = "| key | option | range | default | meaning |\n|---|---|---|---|---|\n";
    for (const ParamSpec& p : param_table()) {
        const std::string range = range_text(p);
        std::string option = p.flag ? std::string("`") + p.flag + "`" : "";
        if (p.cli == ParamCli::Custom && p.flag) {
            option.clear();
            for (std::string rest = p.flag; !rest.empty();) {  // "--pins, --pin": each in backticks
                const size_t comma = rest.find(", ");
                option += (option.empty() ? "`" : ", `") + rest.substr(0, comma) + "`";
                rest = comma == std::string::npos ? "" : rest.substr(comma + 2);
            }
        }
        if (p.cli == ParamCli::OnOff) option += " on\\|off";
        const std::string unit = p.unit;
        const std::string range_cell = range.empty() || unit.empty() ? range
                                       : range == "finite"           ? "finite (" + unit + ")"
                                                                     : range + " " + unit;
        out += "| `" + std::string(p.key) + "` | " + option + " | " + cell(range_cell) + " | " + cell(default_text(p)) +
               " | " + cell(p.help) + " |\n";
    }
    return out;
}

}  // namespace drape
