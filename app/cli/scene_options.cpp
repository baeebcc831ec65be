#include "cli/scene_options.h"

#include "cli/int_option.h"
#include "drape/printable.h"

#include <cmath>
#include <string>

namespace drape {

namespace {

std::string joined(const std::vector<std::string>& names, const char* separator) {
    std::string out;
    for (const std::string& n : names) out += (out.empty() ? "" : separator) + n;
    return out;
}

std::vector<std::string> backend_choices() {
    std::vector<std::string> names = {"auto"};
    for (const std::string& b : backend_names()) names.push_back(b);
    return names;
}

std::vector<std::string> mode_names() {
    std::vector<std::string> names;
    for (SolveMode m : solve_modes()) names.push_back(to_string(m));
    return names;
}

// A grid side: 1 up to a billion (the particle limit is checked on the product).
bool parse_positive_int(const std::string& s, long long& out) { return parse_decimal(s, 1, 999999999, out).empty(); }

std::string check_numbers(const SceneOptions& o) {
    if (o.frames < 0) return "--frames must be >= 0";
    if (o.frames > kMaxFrames) return "--frames must be at most " + std::to_string(kMaxFrames);
    if (o.substeps < 1) return "--substeps must be >= 1";
    if (o.substeps > 10000) return "--substeps must be <= 10000";
    if (!std::isfinite(o.dt) || !(o.dt > 0.0) || o.dt > 1.0) return "--dt must be a finite number in (0, 1] seconds";
    if (o.threads < 0 || o.threads > 1024) return "--threads must be in 0..1024";
    if (!std::isfinite(o.jacobi_scale) || !(o.jacobi_scale > 0.0) || o.jacobi_scale > 1.0)
        return "--jacobi-scale must be a finite number in (0, 1]";
    if (!std::isfinite(o.hybrid_fraction) || o.hybrid_fraction > 1.0 || o.hybrid_fraction < 0.0)
        return "--hybrid-fraction must be a finite number in [0, 1]";
    const std::string backend = check_backend_option(o.backend);
    if (!backend.empty()) return backend;
    if (o.pins != "none" && o.pins != "corners") return "unknown --pins " + drape::quoted(o.pins) + " (choose none or corners)";
    if (!o.grid.empty() && !o.mesh.empty()) return "--grid and --mesh exclude each other";
    if (!std::isfinite(o.spacing) || !(o.spacing >= 1e-4) || o.spacing > 1.0)
        return "--spacing must be a finite number in [0.0001, 1] m";
    if (!o.mesh.empty() && !o.default_spacing()) return "--spacing applies to grids, not to --mesh";
    return "";
}

}  // namespace

std::string check_backend_option(const std::string& name) {
    for (const std::string& b : backend_choices())
        if (name == b) return "";
    return "unknown backend " + drape::quoted(name) + " (choose " + choice_list(backend_choices()) + ")";
}

std::string check_mode_option(const std::string& name) {
    for (const std::string& m : mode_names())
        if (name == m) return "";
    return "unknown mode " + drape::quoted(name) + " (choose " + choice_list(mode_names()) + ")";
}

void add_scene_options(CLI::App* cmd, SceneOptions& o) {
    const CLI::Validator non_empty([](std::string& v) { return v.empty() ? std::string("must not be empty") : ""; },
                                   "NONEMPTY");
    cmd->add_option("--backend", o.backend, joined(backend_choices(), " | ") + " (auto: cuda where usable, else omp)")
        ->capture_default_str();
    cmd->add_option("--mode", o.mode, joined(mode_names(), " | "))->capture_default_str();
    cmd->add_option("--grid", o.grid, "grid cells: N or NXxNY (cells of --spacing)")->check(non_empty);
    cmd->add_option("--spacing", o.spacing, "grid cell size in m")->capture_default_str();
    cmd->add_option("--mesh", o.mesh, "Wavefront OBJ cloth instead of a grid")->check(non_empty);
    cmd->add_option("--pins", o.pins, "none | corners (grid: two corners; mesh: highest vertices)")
        ->capture_default_str();
    add_int_option(cmd, "--frames", o.frames, "frames to simulate");
    add_int_option(cmd, "--substeps", o.substeps, "substeps per frame");
    cmd->add_option("--dt", o.dt, "frame step in seconds, split into the substeps")->capture_default_str();
    add_int_option(cmd, "--threads", o.threads, "omp threads (0 = automatic: up to all cores, fewer while measured faster)");
    cmd->add_option("--jacobi-scale", o.jacobi_scale, "Jacobi scale s in (0, 1]")->capture_default_str();
    cmd->add_option("--hybrid-fraction", o.hybrid_fraction,
                    "hybrid: colors holding at least this fraction of all constraints stay colored")
        ->capture_default_str();
    cmd->add_flag("--no-sphere", o.no_sphere, "remove the sphere");
}

Result<GridSpec> parse_grid(const std::string& text, int default_n) {
    GridSpec g;
    g.nx = g.ny = default_n;
    if (text.empty()) return g;
    const size_t x = text.find_first_of("xX");
    long long nx = 0, ny = 0;
    bool ok = x == std::string::npos ? parse_positive_int(text, nx) && (ny = nx, true)
                                     : parse_positive_int(text.substr(0, x), nx) &&
                                           parse_positive_int(text.substr(x + 1), ny);
    if (!ok) return Result<GridSpec>::failure("--grid " + drape::quoted(text) + ": expected N or NXxNY with whole numbers >= 1");
    if ((nx + 1) * (ny + 1) > kMaxParticles)
        return Result<GridSpec>::failure("--grid " + drape::quoted(text) + ": " + std::to_string((nx + 1) * (ny + 1)) +
                                         " particles is above the limit of " + std::to_string(kMaxParticles));
    g.nx = static_cast<int>(nx);
    g.ny = static_cast<int>(ny);
    return g;
}

Result<SceneDesc> scene_from_options(const SceneOptions& o, int default_grid) {
    using R = Result<SceneDesc>;
    std::string err = check_numbers(o);
    if (err.empty()) err = check_mode_option(o.mode);
    if (!err.empty()) return R::failure(err);
    Result<SolveMode> mode = parse_mode(o.mode);
    Result<GridSpec> grid = parse_grid(o.grid, default_grid);
    if (!grid) return R::failure(grid.error());

    SceneDesc s;
    s.grid = grid.value();
    s.grid.spacing = static_cast<float>(o.spacing);
    s.mesh_path = o.mesh;
    s.pins = o.pins == "corners" ? Pins::TopCorners : Pins::None;
    s.params.frame_dt = static_cast<float>(o.dt);
    s.params.substeps = o.substeps;
    s.params.jacobi_scale = static_cast<float>(o.jacobi_scale);
    s.params.sphere = !o.no_sphere;
    err = validate_params(s.params);
    if (!err.empty()) return R::failure(err);
    s.solve.mode = mode.value();
    s.solve.hybrid_fraction = static_cast<float>(o.hybrid_fraction);
    s.solve.backend = o.backend;
    s.solve.options.threads = o.threads;
    return s;
}

}  // namespace drape
