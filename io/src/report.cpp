#include "drape/report.h"

#include <algorithm>
#include <chrono>

#include "drape/collision.h"
#include "drape/metrics.h"
#include "drape/scene_colliders.h"
#include "drape/scene_file.h"

namespace drape {

Status run_frames(Simulation& sim, int frames, std::vector<double>& frame_ms, const FrameHooks& hooks,
                  std::vector<double>* wall_ms) {
    frame_ms.clear();
    if (wall_ms) wall_ms->clear();
    for (int f = 0; f < frames; ++f) {
        const auto t0 = std::chrono::steady_clock::now();
        Status st = sim.step(1);
        if (!st.ok()) return st;
        frame_ms.push_back(sim.solver().stage_times().total_ms);
        if (hooks.after_frame) {
            st = hooks.after_frame(sim);
            if (!st.ok()) return st;
        }
        if (hooks.progress) hooks.progress(f + 1);
        if (wall_ms)
            wall_ms->push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
        if (hooks.stop && hooks.stop()) break;
    }
    return Status::success();
}

namespace {

double median(std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    const size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double mean(const std::vector<double>& v) {
    double sum = 0.0;
    for (double x : v) sum += x;
    return v.empty() ? 0.0 : sum / static_cast<double>(v.size());
}

// Particles inside a collider (closer than no distance at all; the thickness not counted).
long long inside_colliders(const std::vector<Collider>& colliders, const std::vector<Vec3>& x) {
    long long n = 0;
    for (const Vec3& p : x)
        for (const Collider& c : colliders)
            if (collider_distance(c, p) < 0.0f) {
                ++n;
                break;
            }
    return n;
}

// The scene's colliders (scene_colliders: the sphere and ground among them): name, type and
// when in the substep each acts.
nlohmann::json collider_list(const SimParams& p) {
    const std::vector<Collider> list = scene_colliders(p);
    const std::vector<std::string> names = scene_collider_names(p);
    nlohmann::json out = nlohmann::json::array();
    for (size_t k = 0; k < list.size(); ++k)
        out.push_back({{"name", names[k]}, {"type", to_string(list[k].type)}, {"resolve", to_string(list[k].resolve)}});
    return out;
}

// The air and what it did: the wind now (gusts included), the cloth's centre and mean velocity.
void add_air_report(nlohmann::json& r, const Simulation& sim, const std::vector<Vec3>& x) {
    const AirParams& a = sim.params().air;
    const Vec3 now = wind_at(a, static_cast<double>(sim.frame()) * sim.params().frame_dt);
    r["air"] = {{"on", a.on},       {"wind", {a.wind.x, a.wind.y, a.wind.z}}, {"wind_now", {now.x, now.y, now.z}},
                {"gust", a.gust},   {"drag", a.drag},                          {"lift", a.lift},
                {"cloth_density", a.cloth_density}};
    double c[3] = {0.0, 0.0, 0.0}, v[3] = {0.0, 0.0, 0.0};
    const ParticleState st = sim.solver().get_state();
    for (size_t i = 0; i < x.size(); ++i) {
        c[0] += x[i].x, c[1] += x[i].y, c[2] += x[i].z;
        v[0] += st.v[i].x, v[1] += st.v[i].y, v[2] += st.v[i].z;
    }
    const double n = x.empty() ? 1.0 : static_cast<double>(x.size());
    r["mean_position"] = {c[0] / n, c[1] / n, c[2] / n};
    r["mean_velocity"] = {v[0] / n, v[1] / n, v[2] / n};
}

// The tethers: on or off, how many particles have one with the current pins, and the stretch
// they bound (at the pins).
void add_tether_report(nlohmann::json& r, const Simulation& sim, const std::vector<Vec3>& x) {
    const std::vector<float> w = sim.solver().get_state().inv_mass;
    r["tethers"] = sim.params().tethers;
    r["tethered_particles"] = sim.params().tethers ? tethered_particles(sim.model(), w) : 0;
    r["pin_stretch_max"] = pin_stretch_max(sim.model(), x, w);
}

// The plan's passes: each one's size and independence, and a tiled pass's tiles and their
// colors (segments).
nlohmann::json passes_report(const PassPlan& plan) {
    nlohmann::json passes = nlohmann::json::array();
    for (const Pass& p : plan.passes) {
        nlohmann::json pass = {{"size", p.size()}, {"independent", p.independent}};
        if (p.tiled()) {
            pass["tiles"] = plan.tilings[p.tiling].num_tiles();
            pass["tile_colors"] = plan.tilings[p.tiling].num_segments();
        }
        passes.push_back(pass);
    }
    return passes;
}

// What runs: the backend, the cloth's size and the solve plan (mode, colors, passes, substeps).
nlohmann::json plan_report(const Simulation& sim) {
    const BackendInfo info = sim.solver().info();
    const PassPlan& plan = sim.plan();
    const int independent = static_cast<int>(
        std::count_if(plan.passes.begin(), plan.passes.end(), [](const Pass& p) { return p.independent; }));
    return {
        {"backend", info.name},
        {"device", info.device},
        {"threads", info.threads},
        {"mode", to_string(plan.mode)},
        {"scene", sim.model().name},
        {"particles", sim.model().num_particles()},
        {"constraints", sim.model().num_constraints()},
        {"colors", sim.coloring().num_colors},
        {"coloring_order", sim.coloring().order},
        {"max_valence", sim.max_valence()},
        {"plan_colors", plan.num_colors},
        {"hybrid_fraction", sim.hybrid_fraction()},
        {"tile_size", sim.tile_size()},
        {"passes", passes_report(plan)},
        {"independent_passes", independent},
        {"substeps", sim.params().substeps},
        {"dt", sim.params().frame_dt},
        {"frames", sim.frame()},
    };
}

// The frame times: the median frame, the constraint solves a second it gives, the last frame's
// stages.
void add_timing_report(nlohmann::json& r, const Simulation& sim, const std::vector<double>& frame_ms) {
    const double ms = median(frame_ms);
    const double solves_per_frame = static_cast<double>(sim.model().num_constraints()) * sim.params().substeps;
    nlohmann::json stages = nlohmann::json::object();
    const StageTimes st = sim.solver().stage_times();
    for (int s = 0; s < static_cast<int>(Stage::Count); ++s) stages[to_string(static_cast<Stage>(s))] = st.ms[s];
    r["ms_per_frame"] = ms;
    r["constraint_solves_per_s"] = ms > 0.0 ? solves_per_frame / (ms * 1e-3) : 0.0;
    r["last_frame_stage_ms"] = stages;
    r["stages_fused"] = st.fused;
}

// The cloth's state: its stretch, height, depth in the sphere, finiteness and state hash.
void add_state_report(nlohmann::json& r, const Simulation& sim, const std::vector<Vec3>& x) {
    const StretchError se = stretch_error(sim.model(), x);
    const PositionStats ps = position_stats(x, sim.params());
    r["stretch_error_mean"] = se.mean;
    r["stretch_error_max"] = se.max;
    r["min_y"] = ps.min_y;
    r["mean_y"] = ps.mean_y;
    r["max_sphere_depth"] = ps.max_sphere_depth;
    r["finite"] = ps.finite;
    r["state_hash"] = hash_hex(state_hash(x));
}

}  // namespace

nlohmann::json make_report(const Simulation& sim, const std::vector<double>& frame_ms, const std::string& note) {
    const std::vector<Vec3> x = sim.positions();
    nlohmann::json r = plan_report(sim);
    add_timing_report(r, sim, frame_ms);
    add_state_report(r, sim, x);
    r["self_collision"] = sim.params().self_collision;
    r["collision_radius"] = effective_collision_radius(sim.model(), sim.params().collision_radius);
    r["collider_list"] = collider_list(sim.params());
    r["colliders"] = r["collider_list"].size();
    add_air_report(r, sim, x);
    add_tether_report(r, sim, x);
    r["tear"] = {{"strain", sim.params().tear_strain}, {"torn_particles", sim.torn_particles()},
                 {"pieces", cloth_pieces(sim.model())}};
    if (!note.empty()) r["note"] = note;
    return r;
}

void add_contact_report(nlohmann::json& r, const Simulation& sim) {
    const std::vector<Vec3> x = sim.positions();
    const float radius = effective_collision_radius(sim.model(), sim.params().collision_radius);
    r["close_pairs"] = count_close_pairs(sim.model(), x, radius, radius);
    r["inside_colliders"] = inside_colliders(scene_colliders(sim.params()), x);
}

nlohmann::json run_report(const Simulation& sim, const std::vector<double>& frame_ms,
                          const std::vector<double>& wall_ms, const std::string& note, const SceneDesc& scene,
                          long long frames_requested, bool interrupted) {
    SceneDesc ran = scene;
    ran.solve.backend = sim.solver().info().name;  // what ran: "auto" resolved, so it replays the bits
    ran.solve.mode = sim.mode();
    nlohmann::json r = make_report(sim, frame_ms, note);
    r["wall_ms_per_frame"] = mean(wall_ms);
    add_contact_report(r, sim);
    r["frames_requested"] = frames_requested;
    r["interrupted"] = interrupted;
    r["scene_file"] = nlohmann::json::parse(write_scene_file(ran));
    return r;
}

}  // namespace drape
