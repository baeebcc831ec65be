// The command-line options of the parameter table (param_table.h): each entry with a flag is
// registered, checked and applied here from its table entry, so its name, help, range and
// default are the scene file's. Options with their own syntax (--grid, --pin, --box, ...) are
// scene_options.cpp's.
#include <cfloat>
#include <cmath>
#include <stdexcept>

#include "cli/int_option.h"
#include "cli/scene_options.h"
#include "drape/printable.h"

namespace drape {

namespace {

float as_float(double d) { return d > FLT_MAX ? INFINITY : d < -FLT_MAX ? -INFINITY : static_cast<float>(d); }

bool on_cli(const ParamSpec& p) { return p.flag && p.cli != ParamCli::None && p.cli != ParamCli::Custom; }

// The option's help: the table's, with the range and unit.
std::string help_of(const ParamSpec& p) {
    std::string h = p.help;
    const std::string range = range_text(p);
    if (!range.empty() && range != "finite") h += ", " + range;
    if (*p.unit) h += std::string(range.empty() || range == "finite" ? ", in " : " ") + p.unit;
    if (p.cli == ParamCli::NoFlag) h = "remove " + std::string(p.what);
    if (p.cli == ParamCli::OnOff) h = "on | off: " + h;
    return h;
}

}  // namespace

std::vector<ParamOption> param_options() {
    std::vector<ParamOption> out;
    const SceneDesc defaults;
    for (const ParamSpec& p : param_table()) {
        if (!on_cli(p)) continue;
        ParamOption o;
        o.spec = &p;
        const ParamRef r = param_ref(p, defaults);
        if (auto* f = std::get_if<float*>(&r)) o.number = **f;
        if (auto* i = std::get_if<int*>(&r)) o.whole = **i;
        if (auto* b = std::get_if<bool*>(&r)) o.on_off = **b ? "on" : "off";
        if (auto* v = std::get_if<Vec3*>(&r)) o.vec = {(*v)->x, (*v)->y, (*v)->z};
        out.push_back(o);
    }
    return out;
}

const ParamOption& SceneOptions::param(const std::string& flag) const {
    for (const ParamOption& o : params)
        if (flag == o.spec->flag) return o;
    throw std::logic_error("no table option " + flag);
}

void add_param_options(CLI::App* cmd, SceneOptions& opts) {
    const SceneDesc defaults;
    for (ParamOption& o : opts.params) {
        const ParamSpec& p = *o.spec;
        const std::string help = help_of(p);
        const ParamRef r = param_ref(p, defaults);
        if (p.cli == ParamCli::Flag || p.cli == ParamCli::NoFlag) {
            cmd->add_flag(p.flag, o.flag, help);
        } else if (p.cli == ParamCli::OnOff) {
            cmd->add_option(p.flag, o.on_off, help)->capture_default_str();
        } else if (std::holds_alternative<int*>(r)) {
            add_int_option(cmd, p.flag, o.whole, help);
        } else if (std::holds_alternative<Vec3*>(r)) {
            cmd->add_option(p.flag, o.vec, help)->delimiter(',')->capture_default_str();
        } else {
            cmd->add_option(p.flag, o.number, help)->capture_default_str();
        }
    }
}

std::string check_param_options(const SceneOptions& opts) {
    for (const ParamOption& o : opts.params) {
        const ParamSpec& p = *o.spec;
        if (!opts.given(p.flag)) continue;
        if (p.cli == ParamCli::OnOff && o.on_off != "on" && o.on_off != "off")
            return std::string(p.flag) + ": expected on or off, got " + drape::quoted(o.on_off, 40);
        if (std::holds_alternative<Vec3*>(param_ref(p, SceneDesc())) && o.vec.size() != 3)
            return std::string(p.flag) + " wants 3 numbers: X,Y,Z (" + p.unit + ")";
    }
    return "";
}

void add_param_settings(const SceneOptions& opts, std::vector<SceneSetting>& out) {
    for (const ParamOption& o : opts.params) {
        const ParamSpec* p = o.spec;
        if (!opts.given(p->flag)) continue;
        out.push_back({p->flag, [p, o](SceneDesc& s) {
                           const ParamRef r = p->ref(s);
                           if (auto* f = std::get_if<float*>(&r)) **f = as_float(o.number);
                           if (auto* i = std::get_if<int*>(&r)) **i = o.whole;
                           auto* v = std::get_if<Vec3*>(&r);
                           if (v && o.vec.size() == 3) **v = Vec3{o.vec[0], o.vec[1], o.vec[2]};  // (checked)
                           if (auto* b = std::get_if<bool*>(&r))  // --flag=false is CLI11's too
                               **b = p->cli == ParamCli::OnOff ? o.on_off == "on"
                                                               : (p->cli == ParamCli::Flag) == o.flag;
                           if (p->air) s.params.air.on = true;
                       }});
    }
}

}  // namespace drape
