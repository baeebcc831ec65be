// libFuzzer target: any bytes as a command line (arguments split at NUL bytes, as argv cannot
// hold one) through the scene options every command shares: CLI11's parse with the decimal
// integer options, then scene_from_options. Beyond the sanitizers it checks what the parser
// promises: only CLI11 parse errors are thrown; every message is one printable line of bounded
// length once main has made it printable (CLI11's) or as it comes (scene_from_options'); an
// integer option reads a decimal spelling of its value and nothing else; an accepted scene
// holds values inside every documented range.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

#include "cli/scene_options.h"
#include "drape/printable.h"
#include "fuzz_checks.h"

namespace {

using drape::SceneOptions;

constexpr const char* kTarget = "fuzz_cli";

void require(bool ok, const char* what, const std::string& detail) {
    drape::fuzz::require(ok, kTarget, what, detail);
}

void check_message(const std::string& m) { drape::fuzz::check_message(kTarget, m); }

// The reference reading of a decimal int, written apart from parse_decimal.
bool reference_decimal(const std::string& s, long long& out) {
    const size_t from = !s.empty() && s[0] == '-' ? 1 : 0;
    if (s.size() == from || s.size() - from > 30) return false;
    long long v = 0;
    for (size_t i = from; i < s.size(); ++i) {
        if (s[i] < '0' || s[i] > '9') return false;
        v = v * 10 + (s[i] - '0');
        if (v > (1LL << 40)) return false;  // far outside int either way
    }
    out = from ? -v : v;
    return out >= INT32_MIN && out <= INT32_MAX;
}

// The integer options: two of the commands' own, the rest the parameter table's.
const char* const kIntOptions[] = {"--frames", "--substeps", "--threads", "--folds", "--copies"};
int int_value(const SceneOptions& o, const std::string& name) {
    if (name == "--frames") return o.frames;
    if (name == "--threads") return o.threads;
    return o.param(name).whole;
}

// The values the command line gives each option, read as CLI11 reads them: "--name=V", or
// "--name" (and "--name=") taking the next argument whatever it is; "--" ends the options.
std::vector<std::pair<std::string, std::string>> option_values(const std::vector<std::string>& args,
                                                                const CLI::App& app) {
    std::vector<std::pair<std::string, std::string>> out;
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        if (a == "--") break;
        const size_t eq = a.find('=');
        if (a.rfind("--", 0) == 0 && eq != std::string::npos && eq + 1 < a.size()) {
            out.emplace_back(a.substr(0, eq), a.substr(eq + 1));
            continue;
        }
        const std::string name = a.substr(0, eq);
        const CLI::Option* o = a.rfind("--", 0) == 0 ? app.get_option_no_throw(name) : nullptr;
        if (o && o->get_type_size() > 0 && i + 1 < args.size()) out.emplace_back(name, args[++i]);
    }
    return out;
}

// Each integer option that left its default was given a decimal spelling of its value, and a
// value that is not decimal never parses.
void check_int_options(const std::vector<std::pair<std::string, std::string>>& given, const SceneOptions& parsed,
                       bool ok) {
    const SceneOptions defaults;
    for (const char* option : kIntOptions) {
        bool spelled = false;
        for (const auto& [name, value] : given) {
            if (name != option) continue;
            long long v = 0;
            const bool decimal = reference_decimal(value, v);
            require(!ok || decimal, "a non-decimal value was accepted", name + " " + value);
            spelled = spelled || (decimal && v == int_value(parsed, option));
        }
        if (ok && int_value(parsed, option) != int_value(defaults, option))
            require(spelled, "an integer option holds a value nobody spelled", option);
    }
}

void check_scene(const SceneOptions& o, const drape::SceneDesc& s) {
    // validate_scene, not validate_params: a --collider mesh is read later (load_colliders).
    require(drape::validate_scene(s).empty(), "accepted an invalid scene", drape::validate_scene(s));
    require(s.grid.nx >= 1 && s.grid.ny >= 1, "grid side below 1", o.grid);
    require((s.grid.nx + 1LL) * (s.grid.ny + 1LL) <= drape::kMaxParticles, "grid above the particle limit", o.grid);
    require(s.grid.spacing >= 1e-4f && s.grid.spacing <= 1.0f, "spacing out of range", std::to_string(o.param("--spacing").number));
    require(o.frames >= 0 && o.frames <= drape::kMaxFrames, "frames out of range", std::to_string(o.frames));
    require(s.solve.options.threads >= 0 && s.solve.options.threads <= 1024, "threads out of range",
            std::to_string(o.threads));
    require(s.solve.hybrid_fraction >= 0.0f && s.solve.hybrid_fraction <= 1.0f, "hybrid fraction out of range",
            std::to_string(o.param("--hybrid-fraction").number));
    require(drape::check_backend_option(s.solve.backend).empty(), "accepted an unknown backend", s.solve.backend);
    require(o.mesh.empty() || s.mesh_path == o.mesh, "mesh path changed", o.mesh);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    std::vector<std::string> args(1);
    for (size_t i = 0; i < size; ++i) {
        if (data[i] == 0) args.emplace_back();
        else args.back().push_back(static_cast<char>(data[i]));
    }
    if (args.size() > 64) return 0;  // a command line, not a file
    std::vector<const char*> argv = {"drape"};
    for (const std::string& a : args) argv.push_back(a.c_str());

    CLI::App app{"fuzz"};
    SceneOptions opts;
    drape::add_scene_options(&app, opts);
    bool parsed = true;
    try {
        app.parse(static_cast<int>(argv.size()), argv.data());
    } catch (const CLI::ParseError& e) {  // --help included; main prints these through printable()
        check_message(drape::printable(e.what(), 300));
        parsed = false;
    }
    check_int_options(option_values(args, app), opts, parsed);
    if (!parsed) return 0;
    drape::Result<drape::SceneDesc> scene = drape::scene_from_options(opts, 8);
    if (!scene) check_message(scene.error());
    else check_scene(opts, scene.value());
    return 0;
}
