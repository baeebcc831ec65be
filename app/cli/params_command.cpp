// `drape params`: the parameter table (param_table.h) as the user sees it: every scene-file
// key with its option, range, default and meaning; --markdown prints the README's table,
// --json the same for tools.
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "drape/param_table.h"

namespace drape {

namespace {

// One line a parameter: key (option): meaning; range, default.
std::string plain_table() {
    std::string out;
    for (const ParamSpec& p : param_table()) {
        out += p.key;
        if (p.flag) out += std::string(" (") + p.flag + ")";
        out += std::string(": ") + p.help;
        const std::string range = range_text(p);
        if (!range.empty()) out += "; " + range + (*p.unit ? std::string(" ") + p.unit : "");
        out += "; default " + default_text(p) + "\n";
    }
    return out;
}

const char* kind_name(const ParamRef& r) {
    if (std::holds_alternative<float*>(r)) return "float";
    if (std::holds_alternative<int*>(r)) return "int";
    if (std::holds_alternative<bool*>(r)) return "bool";
    if (std::holds_alternative<Vec3*>(r)) return "vec3";
    return "other";
}

const char* cli_name(ParamCli c) {
    switch (c) {
        case ParamCli::None: break;
        case ParamCli::Value: return "value";
        case ParamCli::Flag: return "flag";
        case ParamCli::NoFlag: return "no-flag";
        case ParamCli::OnOff: return "on-off";
        case ParamCli::Custom: return "custom";
    }
    return "none";
}

// One JSON object a parameter, for tools and tests (what the checks accept).
std::string json_table() {
    nlohmann::json out = nlohmann::json::array();
    const SceneDesc s;
    for (const ParamSpec& p : param_table()) {
        const ParamRange& r = p.range;
        nlohmann::json e = {{"key", p.key},       {"kind", kind_name(param_ref(p, s))}, {"cli", cli_name(p.cli)},
                            {"unit", p.unit},     {"range", range_text(p)},            {"default", default_text(p)},
                            {"help", p.help},     {"lo_open", r.lo_open},              {"hi_open", r.hi_open},
                            {"length", r.length}, {"mesh_only", p.cloth == ParamCloth::Mesh}};
        e["flag"] = p.flag ? nlohmann::json(p.flag) : nlohmann::json();
        e["lo"] = r.lo > -1e300 ? nlohmann::json(r.lo) : nlohmann::json();
        e["hi"] = r.hi < 1e300 ? nlohmann::json(r.hi) : nlohmann::json();
        out.push_back(e);
    }
    return out.dump(1) + "\n";
}

}  // namespace

void register_params_command(CLI::App& root, int& exit_code) {
    auto markdown = std::make_shared<bool>(false), json = std::make_shared<bool>(false);
    CLI::App* cmd = root.add_subcommand("params", "list every scene parameter: key, option, range, default, meaning");
    cmd->add_flag("--markdown", *markdown, "as the README's Markdown table");
    cmd->add_flag("--json", *json, "as JSON, one object a parameter (lo and hi: what its checks accept)");
    cmd->callback([markdown, json, &exit_code]() {
        std::cout << (*json ? json_table() : *markdown ? param_table_markdown() : plain_table());
        exit_code = 0;
    });
}

}  // namespace drape
