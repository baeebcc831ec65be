#include "common/host_cloth.h"
#include "common/host_normals.h"
#include "tearing.h"

#include <cmath>
#include <stdexcept>

#include "drape/scene_colliders.h"

namespace drape {

void HostCloth::load(const ClothModel& model, const PassPlan& new_plan, const SimParams& new_params) {
    x = model.start_positions();
    v.assign(x.size(), Vec3{});
    prev = x;
    w = model.inv_mass;
    rate.assign(x.size(), 0.0f);
    triangles = model.triangles;
    vertex_tris = vertex_triangles(model);
    face_n.assign(triangles.size(), Vec3{});
    tri_force.assign(triangles.size(), Vec3{});
    inputs = FrameInputs{};
    rest_area = cloth_rest_area(model);
    mass_units = model.mass_units();
    compute_normals();
    ck_x_.clear();  // a checkpoint belongs to the cloth it was taken of
    handed_ = HandedReach{};
    set_plan(new_plan);
    contacts.load(model, new_params);
    start = x;
    set_params(new_params);
    for (const ColliderAttachment& a : attached) w[static_cast<size_t>(a.particle)] = 0.0f;
}

void HostCloth::load_torn(const ClothModel& model, const PassPlan& new_plan, const SimParams& new_params,
                          const ParticleState& s, const std::vector<int>& source, const std::vector<int>& changed) {
    // The old tethers still stand for the pins the torn cloth carries (a copy of a pin is one).
    const bool carried = params.tethers && new_params.tethers && !tethers_stale_ &&
                         tethers_outlast_tear(tether_w_, w, s.inv_mass, source);
    Tethers old = std::move(tethers);
    const size_t n = model.positions.size();
    const bool same_faces = triangles.size() == model.triangles.size() && vertex_tris.offsets.size() == x.size() + 1 &&
                            source.size() == n && s.x.size() == n && s.v.size() == n && s.inv_mass.size() == n;
    if (same_faces) {
        reload_torn(model, new_plan, new_params, s, source);
    } else {
        load(model, new_plan, new_params);
        set_state(s);
    }
    if (!carried) return;  // built at the next step (refresh_tethers)
    tethers = repair_tethers(std::move(old), source, changed, plan.constraints, w);
    tether_w_ = w;
    tethers_stale_ = false;
    reach_stale_ = true;  // fitted to the positions at the next step, as a new build is
}

// What load() then set_state() leave, without what the tear keeps: the triangles per particle
// are patched (torn_vertex_triangles) and the rest area kept (the same triangles, re-pointed at
// copies at the same rest positions, summed in the same order), the normals made once.
void HostCloth::reload_torn(const ClothModel& model, const PassPlan& new_plan, const SimParams& new_params,
                            const ParticleState& s, const std::vector<int>& source) {
    x = s.x;
    v = s.v;
    w = s.inv_mass;
    prev = x;
    rate.assign(x.size(), 0.0f);
    triangles = model.triangles;
    vertex_tris = torn_vertex_triangles(vertex_tris, triangles, source);
    face_n.assign(triangles.size(), Vec3{});
    tri_force.assign(triangles.size(), Vec3{});
    inputs = FrameInputs{};
    mass_units = model.mass_units();
    ck_x_.clear();
    handed_ = HandedReach{};  // as set_state with a state of no reach: fitted at the next step
    set_plan(new_plan);
    contacts.load(model, new_params);
    start = model.start_positions();
    set_params(new_params);
    contacts.invalidate();
    compute_normals();
}

void HostCloth::set_plan(const PassPlan& new_plan) {
    plan = new_plan;
    tethers_stale_ = true;
    const size_t m = plan.constraints.size();
    con_a.resize(m);
    con_b.resize(m);
    con_rest.resize(m);
    for (size_t k = 0; k < m; ++k) {
        con_a[k] = plan.constraints[k].a;
        con_b[k] = plan.constraints[k].b;
        con_rest[k] = plan.constraints[k].rest;
    }
    fill_alpha();
}

void HostCloth::set_params(const SimParams& new_params) {
    params = new_params;
    consts = make_substep_consts(params);
    contacts.set_params(params);
    attached = collider_attachments(after_solve_colliders(params), start);
    fill_alpha();
    air = make_air_consts(params.air, consts.dt, air_mass_unit(params.air, rest_area, mass_units));
}

void HostCloth::fill_alpha() {
    con_alpha.resize(plan.constraints.size());
    for (size_t k = 0; k < con_alpha.size(); ++k)
        con_alpha[k] = consts.alpha[static_cast<int>(plan.constraints[k].type)];
}

ParticleState HostCloth::get_state() const {
    ParticleState s{x, v, w, {}};
    if (!handed_.pending(w, s.tether_reach) && params.tethers && !tethers_stale_ && !reach_stale_ &&
        !pins_differ(w, tether_w_))
        s.tether_reach = tethers.reach;
    return s;
}

void HostCloth::set_state(const ParticleState& s) {
    if (s.x.size() != x.size() || s.v.size() != x.size() || s.inv_mass.size() != x.size())
        throw std::invalid_argument("set_state: particle count differs from the loaded cloth");
    x = s.x;
    v = s.v;
    w = s.inv_mass;
    prev = x;
    if (handed_.keep(s.tether_reach, s.inv_mass, x.size())) reach_stale_ = true;  // taken where the pins are the same
    contacts.invalidate();
    compute_normals();  // a renderer may draw before the next step
}

void HostCloth::pack() {
    const size_t m = x.size();
    xw.resize(4 * m);
    v4.resize(4 * m);
    p4.assign(4 * m, 0.0f);
    for (size_t i = 0; i < m; ++i) {
        const int k = static_cast<int>(i);
        cpu::set3(xw.data(), k, x[i]);
        xw[4 * i + 3] = w[i];
        cpu::set3(v4.data(), k, v[i]);
        v4[4 * i + 3] = 0.0f;
    }
}

void HostCloth::unpack_x(int begin, int end) {
    for (int i = begin; i < end; ++i) x[i] = cpu::get3(xw.data(), i);
}

void HostCloth::unpack_v(int begin, int end) {
    for (int i = begin; i < end; ++i) {
        v[i] = cpu::get3(v4.data(), i);
        prev[i] = cpu::get3(p4.data(), i);
    }
}

void HostCloth::compute_normals() { host_vertex_normals(triangles, x, normals); }

void HostCloth::set_particle(int i, Vec3 pos, float inv_mass) {
    if (i < 0 || i >= n()) throw std::out_of_range("set_particle: index out of range");
    x[i] = pos;
    prev[i] = pos;
    v[i] = Vec3{};
    w[i] = inv_mass;
}

void HostCloth::set_inputs(const FrameInputs& in) {
    if (in.attached < -1 || in.attached >= n()) throw std::out_of_range("set_inputs: attached index out of range");
    inputs = in;
}

bool HostCloth::finite() const {
    auto ok = [](Vec3 a) { return std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z); };
    for (size_t i = 0; i < x.size(); ++i)
        if (!ok(x[i]) || !ok(v[i])) return false;
    return true;
}

void HostCloth::save_checkpoint() {
    ck_x_ = x;
    ck_v_ = v;
    ck_w_ = w;
    ck_normals_ = normals;
}

void HostCloth::restore_checkpoint() {
    if (ck_x_.size() != x.size()) return;  // none taken for this cloth
    x = ck_x_;
    v = ck_v_;
    w = ck_w_;
    normals = ck_normals_;
    prev = x;
}

bool HostCloth::refresh_tethers() {
    const bool had = tethered();
    if (!params.tethers) {
        reach_stale_ = true;  // not kept while off
        handed_ = HandedReach{};
        return false;         // no stage while off, before or now
    }
    if (tethers_stale_ || pins_differ(w, tether_w_)) {
        tethers = build_tethers(n(), plan.constraints, w);
        tether_w_ = w;
        tethers_stale_ = false;
        reach_stale_ = true;
    }
    if (reach_stale_) settle_reach(tethers, x, tether_w_, handed_);
    reach_stale_ = false;
    return had != tethered();
}

}  // namespace drape
