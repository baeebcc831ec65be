// The air's command-line options (scene_options.h): wind, gusts and the aerodynamic
// coefficients. Their values are checked by validate_scene like the scene file's air keys.
#include <cfloat>
#include <cmath>

#include "cli/scene_options.h"

namespace drape {

namespace {

float as_float(double d) { return d > FLT_MAX ? INFINITY : d < -FLT_MAX ? -INFINITY : static_cast<float>(d); }


}  // namespace

void add_air_options(CLI::App* cmd, SceneOptions& o) {
    cmd->add_flag("--air", o.air, "air drag and lift on the cloth, in still air unless --wind says otherwise");
    cmd->add_option("--wind", o.wind, "wind velocity X,Y,Z in m/s (turns the air on)")->delimiter(',');
    cmd->add_option("--gust", o.gust, "gust strength in [0, 1]: the wind's speed varies by +-this fraction")
        ->capture_default_str();
    cmd->add_option("--gust-period", o.gust_period, "gust time scale in s")->capture_default_str();
    cmd->add_option("--gust-seed", o.gust_seed, "seed of the gusts (same seed, same gusts)")->capture_default_str();
    cmd->add_option("--air-drag", o.air_drag, "drag coefficient of the cloth face-on")->capture_default_str();
    cmd->add_option("--air-lift", o.air_lift, "lift coefficient of the cloth (peak at 45 degrees)")
        ->capture_default_str();
    cmd->add_option("--cloth-density", o.cloth_density, "the cloth's mass per area in kg/m^2 (for the air)")
        ->capture_default_str();
}

std::string check_air_options(const SceneOptions& o) {
    if (o.given("--wind") && (o.wind.size() != 3 || !std::isfinite(o.wind[0]) || !std::isfinite(o.wind[1]) ||
                              !std::isfinite(o.wind[2])))
        return "--wind wants 3 finite numbers: X,Y,Z (m/s)";
    return "";
}

void add_air_settings(const SceneOptions& o, std::vector<SceneSetting>& out) {
    auto add = [&](const char* name, std::function<void(AirParams&)> apply) {
        if (o.given(name)) out.push_back({name, [apply](SceneDesc& s) { s.params.air.on = true; apply(s.params.air); }});
    };
    add("--air", [](AirParams&) {});
    add("--wind", [w = o.wind](AirParams& a) { a.wind = w.size() == 3 ? Vec3{w[0], w[1], w[2]} : Vec3{}; });
    add("--gust", [v = as_float(o.gust)](AirParams& a) { a.gust = v; });
    add("--gust-period", [v = as_float(o.gust_period)](AirParams& a) { a.gust_period = v; });
    add("--gust-seed", [v = o.gust_seed](AirParams& a) { a.seed = v; });
    add("--air-drag", [v = as_float(o.air_drag)](AirParams& a) { a.drag = v; });
    add("--air-lift", [v = as_float(o.air_lift)](AirParams& a) { a.lift = v; });
    add("--cloth-density", [v = as_float(o.cloth_density)](AirParams& a) { a.cloth_density = v; });
}

}  // namespace drape
