// The solve modes' names: what commands take and panels show (drape/plan.h).
#include <string>
#include <vector>

#include "drape/plan.h"

namespace drape {

const char* to_string(SolveMode m) {
    switch (m) {
        case SolveMode::Jacobi: return "jacobi";
        case SolveMode::Coloring: return "coloring";
        case SolveMode::Hybrid: return "hybrid";
        case SolveMode::SeedSplit: return "seed";
        case SolveMode::Tiled: return "tiled";
        case SolveMode::Auto: return "auto";
    }
    return "unknown";
}

const std::vector<SolveMode>& solve_modes() {
    static const std::vector<SolveMode> modes = {SolveMode::Jacobi, SolveMode::Coloring, SolveMode::Hybrid,
                                                 SolveMode::SeedSplit, SolveMode::Tiled};
    return modes;
}

const char* mode_label(SolveMode m) {
    switch (m) {
        case SolveMode::Jacobi: return "Jacobi";
        case SolveMode::Coloring: return "Coloring";
        case SolveMode::Hybrid: return "Hybrid";
        case SolveMode::SeedSplit: return "Seed split";
        case SolveMode::Tiled: return "Tiled";
        case SolveMode::Auto: return "Auto";
    }
    return "unknown";
}

const std::vector<std::string>& mode_names() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> out;
        for (SolveMode m : solve_modes()) out.push_back(to_string(m));
        out.push_back(to_string(SolveMode::Auto));
        return out;
    }();
    return names;
}

std::string mode_choices() { return choice_list(mode_names()); }

Result<SolveMode> parse_mode(const std::string& name) {
    for (SolveMode m : solve_modes())
        if (name == to_string(m)) return m;
    if (name == to_string(SolveMode::Auto)) return SolveMode::Auto;
    return Result<SolveMode>::failure("unknown mode '" + name + "' (choose " + mode_choices() + ")");
}

SolveMode resolve_mode(SolveMode mode, const std::string& backend) {
    if (mode != SolveMode::Auto) return mode;
    return backend == "cuda" ? SolveMode::Tiled : SolveMode::Hybrid;
}

}  // namespace drape
