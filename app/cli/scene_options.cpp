#include "cli/scene_options.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <string>

#include "drape/mesh.h"
#include "drape/tunables.h"

namespace drape {

void add_scene_options(CLI::App* cmd, SceneOptions& o, bool with_frames) {
    const CLI::Validator non_empty([](std::string& v) { return v.empty() ? std::string("must not be empty") : ""; },
                                   "NONEMPTY");
    cmd->add_option("--backend", o.backend, "auto | serial | omp | cuda (auto: cuda where usable, else omp)")
        ->capture_default_str();
    cmd->add_option("--mode", o.mode, "jacobi | coloring | hybrid | seed")->capture_default_str();
    cmd->add_option("--grid", o.grid, "grid cells: N or NXxNY (cells of --spacing)")->check(non_empty);
    cmd->add_option("--spacing", o.spacing, "grid cell size in m")->capture_default_str();
    cmd->add_option("--mesh", o.mesh, "Wavefront OBJ cloth instead of a grid")->check(non_empty);
    cmd->add_option("--pins", o.pins, "none | corners (grid: two corners; mesh: highest vertices)")
        ->capture_default_str();
    if (with_frames) cmd->add_option("--frames", o.frames, "frames to simulate")->capture_default_str();
    cmd->add_option("--substeps", o.substeps, "substeps per frame")->capture_default_str();
    cmd->add_option("--dt", o.dt, "frame step in seconds, split into the substeps")->capture_default_str();
    cmd->add_option("--threads", o.threads, "omp threads (0 = automatic: up to all cores, fewer while measured faster)")->capture_default_str();
    cmd->add_option("--jacobi-scale", o.jacobi_scale, "Jacobi scale s in (0, 1]")->capture_default_str();
    cmd->add_option("--hybrid-fraction", o.hybrid_fraction,
                    "hybrid: colors holding at least this fraction of all constraints stay colored")
        ->capture_default_str();
    cmd->add_flag("--no-sphere", o.no_sphere, "remove the sphere");
}

static bool parse_positive_int(const std::string& s, long long& out) {
    if (s.empty() || s.size() > 9) return false;
    for (char ch : s)
        if (ch < '0' || ch > '9') return false;
    out = std::strtoll(s.c_str(), nullptr, 10);
    return out >= 1;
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
    if (!ok) return Result<GridSpec>::failure("--grid '" + text + "': expected N or NXxNY with whole numbers >= 1");
    if ((nx + 1) * (ny + 1) > kMaxParticles)
        return Result<GridSpec>::failure("--grid " + text + ": " + std::to_string((nx + 1) * (ny + 1)) +
                                         " particles is above the limit of " + std::to_string(kMaxParticles));
    g.nx = static_cast<int>(nx);
    g.ny = static_cast<int>(ny);
    return g;
}

static std::string check_numbers(const SceneOptions& o) {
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
    if (o.backend != "auto" && o.backend != "serial" && o.backend != "omp" && o.backend != "cuda")
        return "unknown backend '" + o.backend + "' (choose auto, serial, omp or cuda)";
    if (o.pins != "none" && o.pins != "corners") return "unknown --pins '" + o.pins + "' (choose none or corners)";
    if (!o.grid.empty() && !o.mesh.empty()) return "--grid and --mesh exclude each other";
    if (!std::isfinite(o.spacing) || !(o.spacing >= 1e-4) || o.spacing > 1.0)
        return "--spacing must be a finite number in [0.0001, 1] m";
    if (!o.mesh.empty() && o.spacing != 0.01) return "--spacing applies to grids, not to --mesh";
    return "";
}

Result<SceneSetup> build_scene(const SceneOptions& o, int default_grid) {
    using R = Result<SceneSetup>;
    std::string err = check_numbers(o);
    if (!err.empty()) return R::failure(err);
    Result<SolveMode> mode = parse_mode(o.mode);
    if (!mode) return R::failure(mode.error());

    SceneSetup s;
    s.mode = mode.value();
    const Pins pins = o.pins == "corners" ? Pins::TopCorners : Pins::None;
    if (!o.mesh.empty()) {
        MeshOptions mo;
        mo.pins = pins;
        Result<ClothModel> m = load_obj_cloth(o.mesh, mo, &s.warnings);
        if (!m) return R::failure(m.error());
        s.model = m.take();
    } else {
        Result<GridSpec> g = parse_grid(o.grid, default_grid);
        if (!g) return R::failure(g.error());
        g.value().spacing = static_cast<float>(o.spacing);
        Result<ClothModel> m = build_grid(g.value());
        if (!m) return R::failure(m.error());
        s.model = m.take();
        apply_pins(s.model, pins);
    }
    s.params.frame_dt = static_cast<float>(o.dt);
    s.params.substeps = o.substeps;
    s.params.jacobi_scale = static_cast<float>(o.jacobi_scale);
    s.params.sphere = !o.no_sphere;
    err = validate_params(s.params);
    if (!err.empty()) return R::failure(err);
    s.backend = o.backend == "auto" ? auto_backend(&s.backend_note) : o.backend;
    return s;
}

Result<std::unique_ptr<Simulation>> make_simulation(SceneSetup& s, const SceneOptions& o, std::string* note) {
    SolverOptions so;
    so.threads = o.threads;
    const float frac = static_cast<float>(o.hybrid_fraction);
    auto sim = Simulation::create(s.model, s.params, s.backend, s.mode, so, frac);
    if (!sim && o.backend == "auto" && s.backend == "cuda") {
        // auto chose cuda but it failed to start: fall back and say so.
        if (note) *note = "cuda failed (" + sim.error() + "); using OpenMP";
        s.backend = "omp";
        sim = Simulation::create(s.model, s.params, s.backend, s.mode, so, frac);
    } else if (note) {
        *note = s.backend_note;
    }
    return sim;
}

}  // namespace drape
