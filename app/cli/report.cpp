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

std::string counted(long long n, const std::string& noun) {
    return std::to_string(n) + " " + noun + (n == 1 ? "" : "s");
}

namespace {
long long count_of(const nlohmann::json& v) { return v.get<long long>(); }
}  // namespace

std::string format_report(const nlohmann::json& r) {
    std::ostringstream o;
    const bool interrupted = r.value("interrupted", false);
    o << "drape run" << (interrupted ? " (interrupted)" : "") << ": " << r["scene"].get<std::string>() << ", "
      << counted(count_of(r["particles"]), "particle") << ", " << counted(count_of(r["constraints"]), "constraint")
      << "\n"
      << "  backend " << r["backend"].get<std::string>() << " (" << r["device"].get<std::string>() << ", "
      << counted(count_of(r["threads"]), "thread") << "), mode " << r["mode"].get<std::string>() << "\n"
      << "  colors " << r["colors"] << " (max valence " << r["max_valence"] << "), passes "
      << r["passes"].size() << " (" << r["independent_passes"] << " independent)\n"
      << "  " << counted(count_of(r["frames"]), "frame") << " x " << counted(count_of(r["substeps"]), "substep")
      << ", " << r["ms_per_frame"].get<double>() << " ms/frame (the median solver step)";
    // The progress line's figure: the mean wall time of whole frames (slow frames on a busy
    // machine, the simulation's checks and the exports count there, not in the median).
    if (r.contains("wall_ms_per_frame"))
        o << ", " << r["wall_ms_per_frame"].get<double>() << " ms/frame wall (mean, as the progress line)";
    o << "\n"
      << "  stretch error mean " << r["stretch_error_mean"].get<double>() << ", max "
      << r["stretch_error_max"].get<double>() << "\n"
      << "  min y " << r["min_y"].get<double>() << ", mean y " << r["mean_y"].get<double>() << ", hash "
      << r["state_hash"].get<std::string>() << "\n";
    if (r.contains("tethers"))
        o << "  tethers " << (r["tethers"].get<bool>() ? "on" : "off") << " ("
          << counted(count_of(r["tethered_particles"]), "particle") << " tethered), max stretch at the pins "
          << r["pin_stretch_max"].get<double>() << "\n";
    if (r.contains("close_pairs"))
        o << "  self-collision " << (r["self_collision"].get<bool>() ? "on" : "off") << " (radius "
          << r["collision_radius"].get<double>() << " m), " << counted(count_of(r["close_pairs"]), "pair")
          << " closer than the radius; " << counted(count_of(r["colliders"]), "collider") << ", "
          << counted(count_of(r["inside_colliders"]), "particle") << " inside them\n";
    if (r.contains("tear") && r["tear"]["strain"].get<double>() > 0.0)
        o << "  tearing at " << r["tear"]["strain"].get<double>() << " strain: "
          << counted(count_of(r["tear"]["torn_particles"]), "particle") << " split, "
          << counted(count_of(r["tear"]["pieces"]), "piece") << "\n";
    if (r.contains("exported")) {
        const nlohmann::json& x = r["exported"];
        o << "  exported " << counted(count_of(x["frames"]), "frame") << " (" << x["first_frame"] << " to " << x["last_frame"] << ")";
        if (x.contains("obj_dir")) o << " to " << x["obj_dir"].get<std::string>() << "/";
        if (x.contains("obj_dir") && x.contains("usd")) o << " and";
        if (x.contains("usd")) o << " to " << x["usd"].get<std::string>();
        o << "\n";
    }
    return o.str();
}

}  // namespace drape
