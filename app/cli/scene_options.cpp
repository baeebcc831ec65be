#include "cli/scene_options.h"

#include <cfloat>
#include <climits>
#include <cmath>
#include <string>

#include "cli/int_option.h"
#include "drape/printable.h"
#include "drape/scene_file.h"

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

// A grid side: 1 up to a billion (the particle limit is checked on the product).
bool parse_positive_int(const std::string& s, long long& out) { return parse_decimal(s, 1, 999999999, out).empty(); }

// A double option as the float the scene holds; out-of-range values become infinities (which
// the scene refuses) rather than an undefined conversion.
float to_float(double d) {
    if (d > FLT_MAX) return INFINITY;
    if (d < -FLT_MAX) return -INFINITY;
    return static_cast<float>(d);
}

// What only the command line has (the scene's own values are checked by validate_scene).
std::string check_options(const SceneOptions& o) {
    if (o.frames < 0) return "--frames must be >= 0";
    if (o.frames > kMaxFrames) return "--frames must be at most " + std::to_string(kMaxFrames);
    if (o.given("--pins") && !parse_pins(o.pins)) return "--pins: " + parse_pins(o.pins).error();
    if (o.given("--pins") && o.given("--pin")) return "--pins and --pin exclude each other";
    long long index = 0;
    for (const std::string& p : o.pin_list)
        if (!parse_decimal(p, 0, INT_MAX, index).empty())
            return "--pin wants particle indices I,J,... (whole numbers >= 0), got " + drape::quoted(p, 40);
    if (o.given("--grid") && o.given("--mesh")) return "--grid and --mesh exclude each other";
    if (o.given("--mesh") && o.given("--spacing")) return "--spacing applies to grids, not to --mesh";
    if (!parse_cuda_variant(o.cuda_variant))
        return "--cuda-variant: unknown variant " + drape::quoted(o.cuda_variant) + " (choose " +
               choice_list(cuda_variant_names()) + ")";
    return "";
}

bool all_finite(const std::vector<float>& v) {
    for (float f : v)
        if (!std::isfinite(f)) return false;
    return true;
}

// The contact options' shapes (how many numbers), which only the command line has; their
// values are the scene's to check (validate_scene).
std::string check_contact_options(const SceneOptions& o) {
    if (o.given("--compliance") && o.compliance.size() != static_cast<size_t>(kNumConstraintTypes))
        return "--compliance wants 3 numbers: STRETCH,SHEAR,BENDING (m/N)";
    if (o.collision_radius && (!std::isfinite(*o.collision_radius) || !(*o.collision_radius > 0.0)))
        return "--collision-radius must be a finite number > 0 (m)";
    for (const std::string& f : o.colliders)
        if (f.empty()) return "--collider wants an OBJ file";
    for (const std::vector<float>& b : o.boxes)
        if ((b.size() != 6 && b.size() != 9) || !all_finite(b))
            return "--box wants 6 or 9 finite numbers: CX,CY,CZ,HX,HY,HZ[,RX,RY,RZ] (m, degrees)";
    for (const std::vector<float>& c : o.capsules)
        if (c.size() != 7 || !all_finite(c)) return "--capsule wants 7 finite numbers: AX,AY,AZ,BX,BY,BZ,R (m)";
    return "";
}

// The given compliance and collider options as settings. --collider, --box and --capsule add to
// the scene's colliders (in that order); the others replace its values.
void add_contact_settings(const SceneOptions& o, std::vector<SceneSetting>& out) {
    auto add = [&](const char* name, std::function<void(SceneDesc&)> apply) {
        if (o.given(name)) out.push_back({name, std::move(apply)});
    };
    add("--compliance", [v = o.compliance](SceneDesc& s) {
        for (int t = 0; t < kNumConstraintTypes; ++t) s.params.compliance[t] = v[static_cast<size_t>(t)];
    });
    add("--collision-radius", [v = to_float(o.collision_radius.value_or(0.0))](SceneDesc& s) {
        s.params.collision_radius = v;
    });
    add("--collider", [files = o.colliders](SceneDesc& s) {
        for (const std::string& f : files) {
            Collider c;  // read by load_colliders
            c.type = ColliderType::Mesh;
            c.mesh_file = f;
            s.params.colliders.push_back(c);
        }
    });
    add("--box", [boxes = o.boxes](SceneDesc& s) {
        for (const std::vector<float>& b : boxes) {
            const Vec3 rot = b.size() == 9 ? Vec3{b[6], b[7], b[8]} : Vec3{};
            s.params.colliders.push_back(box_collider(Vec3{b[0], b[1], b[2]}, Vec3{b[3], b[4], b[5]}, rot));
        }
    });
    add("--capsule", [caps = o.capsules](SceneDesc& s) {
        for (const std::vector<float>& c : caps)
            s.params.colliders.push_back(capsule_collider(Vec3{c[0], c[1], c[2]}, Vec3{c[3], c[4], c[5]}, c[6]));
    });
}

// The given scene options as settings, in a fixed order (later ones win where they overlap).
Result<std::vector<SceneSetting>> option_settings(const SceneOptions& o) {
    using R = Result<std::vector<SceneSetting>>;
    std::vector<SceneSetting> out;
    auto add = [&](const char* name, std::function<void(SceneDesc&)> apply) {
        if (o.given(name)) out.push_back({name, std::move(apply)});
    };
    if (o.given("--mode") && !check_mode_option(o.mode).empty()) return R::failure(check_mode_option(o.mode));
    Result<SolveMode> mode = parse_mode(o.mode);
    Result<GridSpec> grid = parse_grid(o.grid, 1);
    if (o.given("--grid") && !grid) return R::failure(grid.error());
    add("--backend", [b = o.backend](SceneDesc& s) { s.solve.backend = b; });
    add("--mode", [m = mode ? mode.value() : SolveMode::Auto](SceneDesc& s) { s.solve.mode = m; });
    add("--grid", [g = grid ? grid.value() : GridSpec()](SceneDesc& s) {
        s.mesh_path.clear();
        s.grid.nx = g.nx;
        s.grid.ny = g.ny;
    });
    add("--mesh", [m = o.mesh](SceneDesc& s) { s.mesh_path = m; });
    add("--pins", [p = o.pins](SceneDesc& s) { s.pins = parse_pins(p) ? parse_pins(p).value() : Pins::None; });
    add("--pin", [list = o.pin_list](SceneDesc& s) {
        s.pins = Pins::Listed;
        s.pin_list.clear();
        long long i = 0;
        for (const std::string& p : list)
            if (parse_decimal(p, 0, INT_MAX, i).empty()) s.pin_list.push_back(static_cast<int>(i));
    });
    add_contact_settings(o, out);
    add_param_settings(o, out);  // the table's: --spacing, --substeps, --friction, --wind, ...
    // Not in scene files: always the command line's.
    out.push_back({"--threads", [v = o.threads](SceneDesc& s) { s.solve.options.threads = v; }});
    const Result<CudaVariant> variant = parse_cuda_variant(o.cuda_variant);  // checked by check_options
    out.push_back({"--cuda-variant", [v = variant ? variant.value() : CudaVariant::Auto](SceneDesc& s) {
                       s.solve.options.cuda_variant = v;
                   }});
    return out;
}

// The cloth when nothing names one, and what to say about it.
GridSpec default_cloth(int default_grid, const std::string& backend, std::string& note) {
    if (default_grid == kBackendAwareGrid) return drape::default_grid(backend, &note);
    GridSpec g;
    g.nx = g.ny = default_grid;
    return g;
}

bool has(const std::vector<std::string>& keys, const char* key) {
    for (const std::string& k : keys)
        if (k == key) return true;
    return false;
}

}  // namespace

bool SceneOptions::given(const std::string& name) const {
    if (also_given.count(name)) return true;
    const CLI::Option* opt = command ? command->get_option_no_throw(name) : nullptr;
    return opt && opt->count() > 0;
}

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

namespace {

// The cloth and how it is solved: what has its own syntax (choices, N or NXxNY, lists).
void add_cloth_options(CLI::App* cmd, SceneOptions& o) {
    const CLI::Validator non_empty([](std::string& v) { return v.empty() ? std::string("must not be empty") : ""; },
                                   "NONEMPTY");
    cmd->add_option("--scene", o.scene_file, "scene file (JSON, see assets/scenes/); the options below override it")
        ->check(non_empty);
    cmd->add_option("--backend", o.backend, joined(backend_choices(), " | ") + " (auto: cuda where usable, else omp)")
        ->capture_default_str();
    cmd->add_option("--mode", o.mode, joined(mode_names(), " | "))->capture_default_str();
    cmd->add_option("--grid", o.grid, "grid cells: N or NXxNY (cells of --spacing)")->check(non_empty);
    cmd->add_option("--mesh", o.mesh, "Wavefront OBJ cloth instead of a grid")->check(non_empty);
    cmd->add_option("--pins", o.pins, "none | corners (grid: two corners; mesh: highest vertices)")
        ->capture_default_str();
    cmd->add_option("--pin", o.pin_list, "pin these particles instead: indices I,J,... (as scene files' cloth.pins)")
        ->delimiter(',')
        ->type_name("I,J,...");
}

// How long and on what: not scene-file keys (a scene says what, the command line how long).
void add_run_options(CLI::App* cmd, SceneOptions& o) {
    add_int_option(cmd, "--frames", o.frames, "frames to simulate");
    add_int_option(cmd, "--threads", o.threads, "omp threads (0 = automatic: up to all cores, fewer while measured faster)");
    cmd->add_option("--cuda-variant", o.cuda_variant,
                    joined(cuda_variant_names(), " | ") + ": how cuda issues a frame (auto: graph-pdl for small "
                                                          "cloths on sm_90, else graph; launch: per-stage times)")
        ->capture_default_str();
}

// The compliance triple and the colliders: several numbers or repeated options each.
void add_collider_options(CLI::App* cmd, SceneOptions& o) {
    cmd->add_option("--compliance", o.compliance, "XPBD compliance STRETCH,SHEAR,BENDING in m/N (0 = hard)")
        ->delimiter(',')
        ->capture_default_str();
    cmd->add_option("--collision-radius", o.collision_radius,
                    "self-collision particle radius in m (default: half the cloth's mean edge)");
    cmd->add_option("--collider", o.colliders, "a closed OBJ mesh as a collider, at its file's coordinates (repeatable)");
    cmd->add_option("--box", o.boxes, "box collider CX,CY,CZ,HX,HY,HZ[,RX,RY,RZ]: centre, half sizes (m), rotation "
                                      "about x, y, z (degrees) (repeatable)")
        ->delimiter(',');
    cmd->add_option("--capsule", o.capsules, "capsule collider AX,AY,AZ,BX,BY,BZ,R: segment ends and radius (m) "
                                             "(repeatable)")
        ->delimiter(',');
}

}  // namespace

void add_scene_options(CLI::App* cmd, SceneOptions& o) {
    o.command = cmd;
    add_cloth_options(cmd, o);
    add_run_options(cmd, o);
    add_param_options(cmd, o);  // the table's (param_table.h)
    add_collider_options(cmd, o);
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

Result<SceneDesc> scene_from_options(const SceneOptions& o, int default_grid, std::string* default_note) {
    using R = Result<SceneDesc>;
    std::string err = check_options(o);
    if (err.empty()) err = check_contact_options(o);
    if (err.empty()) err = check_param_options(o);
    if (!err.empty()) return R::failure(err);
    Result<std::vector<SceneSetting>> settings = option_settings(o);
    if (!settings) return R::failure(settings.error());

    // The file's keys and backend decide the default cloth, which is the base the file reads over.
    SceneDesc base;
    std::vector<std::string> keys;
    if (!o.scene_file.empty()) {
        R file = load_scene_file(o.scene_file, base, &keys);
        if (!file) return R::failure("--scene " + file.error());
        base.solve.backend = file.value().solve.backend;
    }
    const bool grid = has(keys, "cloth.grid") || o.given("--grid");
    const bool mesh = has(keys, "cloth.mesh") || o.given("--mesh");
    const bool spacing = has(keys, "cloth.spacing") || o.given("--spacing");
    std::string note;
    if (!grid && !mesh) {
        const GridSpec d = default_cloth(default_grid, o.given("--backend") ? o.backend : base.solve.backend, note);
        base.grid.nx = d.nx;
        base.grid.ny = d.ny;
        if (!spacing) base.grid.spacing = d.spacing;
        if (spacing) note.clear();
    }
    if (default_note) *default_note = note;
    if (!o.scene_file.empty()) {
        R file = load_scene_file(o.scene_file, base);
        if (!file) return R::failure("--scene " + file.error());
        base = file.value();
    }
    if (!base.mesh_path.empty() && o.given("--spacing") && !o.given("--grid"))
        return R::failure("--spacing applies to grids, not to the scene file's mesh");
    return apply_settings(base, settings.value());
}

}  // namespace drape
