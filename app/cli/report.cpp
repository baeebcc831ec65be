#include "cli/report.h"

#include <sstream>

#include "cli/commands.h"

namespace drape {

std::string version_text() {
#ifdef DRAPE_HAS_CUDA
    const char* cuda = "built";
#else
    const char* cuda = "not built";
#endif
#ifdef DRAPE_HAS_VIEWER
    const char* viewer = "built";
#else
    const char* viewer = "not built";
#endif
    return std::string("drape ") + DRAPE_VERSION + " (CUDA backend: " + cuda + "; viewer: " + viewer + ")";
}

std::string format_report(const nlohmann::json& r) {
    std::ostringstream o;
    const bool interrupted = r.value("interrupted", false);
    o << "drape run" << (interrupted ? " (interrupted)" : "") << ": " << r["scene"].get<std::string>() << ", "
      << r["particles"] << " particles, " << r["constraints"] << " constraints\n"
      << "  backend " << r["backend"].get<std::string>() << " (" << r["device"].get<std::string>() << ", "
      << r["threads"] << " threads), mode " << r["mode"].get<std::string>() << "\n"
      << "  colors " << r["colors"] << " (max valence " << r["max_valence"] << "), passes "
      << r["passes"].size() << " (" << r["independent_passes"] << " independent)\n"
      << "  " << r["frames"] << " frames x " << r["substeps"] << " substeps, " << r["ms_per_frame"].get<double>()
      << " ms/frame (median)\n"
      << "  stretch error mean " << r["stretch_error_mean"].get<double>() << ", max "
      << r["stretch_error_max"].get<double>() << "\n"
      << "  min y " << r["min_y"].get<double>() << ", mean y " << r["mean_y"].get<double>() << ", hash "
      << r["state_hash"].get<std::string>() << "\n";
    if (r.contains("close_pairs"))
        o << "  self-collision " << (r["self_collision"].get<bool>() ? "on" : "off") << " (radius "
          << r["collision_radius"].get<double>() << " m), " << r["close_pairs"] << " pairs closer than the radius; "
          << r["colliders"] << " colliders, " << r["inside_colliders"] << " particles inside them\n";
    if (r.contains("exported")) {
        const nlohmann::json& x = r["exported"];
        o << "  exported " << x["frames"] << " frames (" << x["first_frame"] << " to " << x["last_frame"] << ")";
        if (x.contains("obj_dir")) o << " to " << x["obj_dir"].get<std::string>() << "/";
        if (x.contains("obj_dir") && x.contains("usd")) o << " and";
        if (x.contains("usd")) o << " to " << x["usd"].get<std::string>();
        o << "\n";
    }
    return o.str();
}

}  // namespace drape
