// The one table of a scene's parameters (param_table.cpp): each entry gives a parameter's
// scene-file key, command-line flag, kind, valid range, help text and viewer label, and where
// its value lives in a SceneDesc. The scene-file reader and writer, the command-line options,
// the range checks (validate_params, validate_scene), `drape params --markdown` (the README's
// table) and the viewer's sliders all read it; a new parameter is one entry there.
// Defaults are not repeated here: an entry's default is its field's in a fresh SceneDesc.
#pragma once

#include <string>
#include <variant>
#include <vector>

#include "drape/scene_desc.h"

namespace drape {

/// A file path (a mesh): written relative to the scene file, read relative to it.
struct ParamPath {
    std::string* path;  ///< the SceneDesc's field
};
/// The self-collision radius: a number > 0 (m), or "auto" for 0 (from the cloth's edges).
struct ParamRadius {
    float* value;  ///< SimParams::collision_radius
};
/// The colliders: an array of objects, each its "type" and that type's fields.
struct ParamColliders {
    std::vector<Collider>* list;  ///< SimParams::colliders
};
/// The pins: "none", "corners", or a list of particle indices (Pins::Listed and the list).
struct ParamPins {
    Pins* pins;              ///< SceneDesc::pins
    std::vector<int>* list;  ///< SceneDesc::pin_list
};
/// Where a parameter's value lives in a SceneDesc; its type says how it is read and written.
using ParamRef = std::variant<float*, int*, bool*, Vec3*, std::string*, ParamPath, SolveMode*, ParamPins, GridSpec*,
                              ParamRadius, ParamColliders>;

/// Which cloths a parameter belongs to: written for (and range-checked on) grids, meshes or both.
enum class ParamCloth { Any, Grid, Mesh };

/// How a parameter is given on the command line.
enum class ParamCli {
    None,    ///< scene files only
    Value,   ///< --flag VALUE (a number; a vector as X,Y,Z)
    Flag,    ///< --flag alone sets it true
    NoFlag,  ///< --flag alone sets it false (--no-sphere)
    OnOff,   ///< --flag on|off
    Custom,  ///< parsed by hand in app/cli/scene_options.cpp (its own syntax); `flag` names it
};

/// The valid values of a number (a vector's: each component's absolute value, or its length).
struct ParamRange {
    double lo = -1e300;    ///< lowest value (-1e300: none)
    double hi = 1e300;     ///< highest value (1e300: none)
    bool lo_open = false;  ///< lo itself is refused
    bool hi_open = false;  ///< hi itself is refused
    bool length = false;   ///< a vector's length is bounded by hi, not each component
};

/// One parameter. Every field but `flag` and `label` is required (test_param_table checks).
struct ParamSpec {
    const char* key;                 ///< scene-file key, dotted: "sphere.radius" is {"sphere": {"radius": ...}}
    ParamRef (*ref)(SceneDesc& s);   ///< where its value lives
    const char* what;                ///< the subject of its messages: "the fold gap"
    const char* unit;                ///< "m", "s", ... ("" for none)
    const char* help;                ///< one line for --help and the README
    ParamRange range;                ///< numbers: what validation accepts (always finite)
    ParamCloth cloth = ParamCloth::Any;  ///< grids, meshes or both
    const char* flag = nullptr;      ///< command-line option ("--fold-gap"), or null
    ParamCli cli = ParamCli::None;   ///< how `flag` is given
    bool air = false;                ///< giving it on the command line turns the air on
    const char* label = nullptr;     ///< the viewer's slider label, or null where no slider shows it
    float slider_lo = 0.0f;          ///< the slider's range (inside `range`)
    float slider_hi = 0.0f;
    /// The default as the README gives it, where a fresh SceneDesc's is not what a user gets
    /// (the cloth: default_grid picks it by backend); null: the fresh SceneDesc's.
    const char* default_doc = nullptr;
};

/// Every parameter, in scene-file order.
const std::vector<ParamSpec>& param_table();

/// The parameter with that scene key, or null.
const ParamSpec* find_param(const std::string& key);
/// The parameter with that command-line flag ("--friction"), or null.
const ParamSpec* find_param_flag(const std::string& flag);
/// The parameter with that key; it must exist (an unknown key is a programming error: throws).
const ParamSpec& param(const char* key);

/// The value's place in `s` (a const scene: the place is only read).
ParamRef param_ref(const ParamSpec& p, const SceneDesc& s);

/// "" when `p`'s value in `s` is a number or vector inside its range (other kinds: ""), else
/// one line: "the fold gap must be a finite number in (0, 1000] m".
std::string check_param(const ParamSpec& p, const SceneDesc& s);

/// check_param for every numeric parameter of `s.params` (SimParams), in table order.
std::string check_sim_param_ranges(const SimParams& params);
/// check_param for every numeric parameter outside `s.params` that applies to s's cloth.
std::string check_scene_param_ranges(const SceneDesc& s);

/// The range as text, as its messages say it: "[0, 1]", "(0, 1000]", ">= 0", "4..64" (whole
/// numbers), "within +-1000" or "at most 100" (vectors), "finite" (any finite number), "" for
/// values that are not numbers.
std::string range_text(const ParamSpec& p);
/// The value in a fresh SceneDesc as text ("0.4", "[0, 0.3, 0]", "true", "hybrid").
std::string default_text(const ParamSpec& p);

/// "" for a complete entry, else what it lacks: a key, ref, subject, unit or help; a flag
/// without its ParamCli (or the reverse); a range with lo above hi, a vector without a bound;
/// a slider outside the range; a default outside it. test_param_table checks every entry.
std::string param_spec_problem(const ParamSpec& p);

/// The README's parameter table (Markdown): key, option, range, default, meaning, one row each.
std::string param_table_markdown();

}  // namespace drape
