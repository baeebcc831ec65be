#include "drape/simulation.h"

#include <cmath>
#include <cstdio>
#include <exception>
#include <new>
#include <string>

#include "drape/collider_motion.h"
#include "drape/collision.h"
#include "drape/out_of_memory.h"
#include "drape/scene_colliders.h"
#include "drape/tunables.h"
#include "common/constraint_math.h"
#include "tearing.h"

namespace drape {

using SimResult = Result<std::unique_ptr<Simulation>>;

namespace {

// The mass a particle gets when unpinned. A particle pinned in the model has lost its own
// (apply_pins overwrites it), so it takes the mean of its constraint neighbours' (1 on grids).
std::vector<float> free_masses(const ClothModel& m) {
    std::vector<float> out = m.inv_mass;
    std::vector<double> sum(m.positions.size(), 0.0);
    std::vector<int> count(m.positions.size(), 0);
    for (const DistanceConstraint& c : m.constraints) {
        if (m.inv_mass[c.b] > 0.0f) { sum[c.a] += m.inv_mass[c.b]; ++count[c.a]; }
        if (m.inv_mass[c.a] > 0.0f) { sum[c.b] += m.inv_mass[c.a]; ++count[c.b]; }
    }
    for (size_t i = 0; i < out.size(); ++i)
        if (out[i] == 0.0f) out[i] = count[i] > 0 ? static_cast<float>(sum[i] / count[i]) : 1.0f;
    return out;
}

bool finite_ray(const Ray& r) {
    const float v[6] = {r.origin.x, r.origin.y, r.origin.z, r.dir.x, r.dir.y, r.dir.z};
    for (float f : v)
        if (!std::isfinite(f)) return false;
    return length(r.dir) > 0.0f;
}

}  // namespace

/// "" or why a collider's attach list names a particle the cloth does not have (simulation_carry.cpp).
std::string attach_range_error(const std::vector<Collider>& colliders, int particles);

std::string out_of_memory_message(long long particles, long long constraints) {
    const double gb = static_cast<double>(constraints * kBytesPerConstraint) / 1e9;
    char size[32];
    std::snprintf(size, sizeof size, "%.2g", gb);
    return "out of memory: a cloth of " + std::to_string(particles) + " particles and " +
           std::to_string(constraints) + " constraints needs about " + size + " GB";
}

Simulation::~Simulation() = default;

SimResult Simulation::create(ClothModel model, const SimParams& params, const std::string& backend,
                             SolveMode mode, const SolverOptions& options, float hybrid_fraction,
                             int tile_size) {
    std::string err = validate_model(model);
    if (err.empty()) err = validate_params(params);
    if (err.empty()) err = attach_range_error(params.colliders, model.num_particles());
    if (err.empty() && params.collision_radius > 0.0f) err = validate_collision_radius(model, params.collision_radius);
    if (!err.empty()) return SimResult::failure(err);
    if (hybrid_fraction < 0.0f) hybrid_fraction = kDefaultHybridFraction;
    if (!(hybrid_fraction <= 1.0f)) return SimResult::failure("the hybrid fraction must be in [0, 1]");
    if (tile_size == 0) tile_size = kDefaultTileSize;
    if (tile_size < kMinTileSize || tile_size > kMaxTileSize)
        return SimResult::failure("the tile size must be in " + std::to_string(kMinTileSize) + ".." +
                                  std::to_string(kMaxTileSize));

    Result<std::unique_ptr<Solver>> solver = create_solver(backend, options);
    if (!solver) return SimResult::failure(solver.error());
    mode = resolve_mode(mode, solver.value()->info().name);  // auto: the backend's fastest

    const long long particles = model.num_particles(), constraints = model.num_constraints();
    try {
        return setup(std::move(model), params, solver.take(), backend, mode, hybrid_fraction, tile_size);
    } catch (const std::bad_alloc&) {  // not an error result: the same cloth fits a bigger machine
        throw OutOfMemory(out_of_memory_message(particles, constraints));
    }
}

SimResult Simulation::setup(ClothModel model, const SimParams& params, std::unique_ptr<Solver> solver,
                            const std::string& backend, SolveMode mode, float hybrid_fraction, int tile_size) {
    std::unique_ptr<Simulation> sim(new Simulation());
    sim->model_ = std::move(model);
    // Particles held by a collider have no mass of their own while held (as pins).
    for (const ColliderAttachment& a : collider_attachments(after_solve_colliders(params), sim->model_.start_positions()))
        sim->model_.inv_mass[static_cast<size_t>(a.particle)] = 0.0f;
    sim->params_ = params;
    sim->hybrid_fraction_ = hybrid_fraction;
    sim->tile_size_ = tile_size;
    sim->coloring_ = color_constraints(sim->model_);
    sim->max_valence_ = drape::max_valence(sim->model_);
    sim->plan_ = make_plan(sim->model_, sim->coloring_, mode, hybrid_fraction, tile_size);
    sim->solver_ = std::move(solver);
    try {
        sim->solver_->load(sim->model_, sim->plan_, sim->params_);
    } catch (const std::bad_alloc&) {
        throw;  // out of memory is create()'s to report
    } catch (const std::exception& e) {  // e.g. a GPU out of memory
        return SimResult::failure("the " + backend + " backend could not load the cloth: " + e.what());
    }
    sim->inv_mass_ = sim->model_.inv_mass;
    sim->free_mass_ = free_masses(sim->model_);
    return SimResult(std::move(sim));
}

Status Simulation::step(int frames) {
    for (int f = 0; f < frames; ++f) {
        if (pending_tear_) {  // found at the end of the frame before
            Status torn = apply_tear();
            if (!torn.ok()) return torn;
        }
        if (grabbed_ >= 0 && held_pinned_) solver_->set_particle(grabbed_, grab_target_, 0.0f);
        const double time = static_cast<double>(frame_) * params_.frame_dt;
        const bool carrying = begin_carry(time);  // colliders moved by hand (simulation_carry.cpp)
        // The gusts and colliders move on; a drag's anchor still on its way is sent as the
        // host follows it (the solver moves it the same way, but after a refused frame it is here).
        if (params_.air.on || carrying || any_motion(params_.colliders) || anchor_moving()) {
            if (params_.air.on) inputs_.wind = wind_at(params_.air, time);
            inputs_.time = time;
            solver_->set_inputs(inputs_);
        }
        solver_->save_checkpoint();
        solver_->step(1);
        if (!solver_->finite()) {
            solver_->restore_checkpoint();
            return Status::failure("the simulation became non-finite (NaN or infinity) at frame " +
                                   std::to_string(frame_ + 1) + " (mode " + to_string(plan_.mode) + ", backend " +
                                   solver_->info().name + "); the state of frame " + std::to_string(frame_) +
                                   " is kept");
        }
        if (carrying) end_carry();
        ++frame_;
        follow_anchor();
        if (params_.tear_strain > 0.0f) find_tear();  // at the frame boundary, on the host
    }
    return Status::success();
}

void Simulation::reset() {
    if (untorn_) {  // the whole cloth again
        model_ = std::move(*untorn_);
        untorn_.reset();
        free_mass_ = free_masses(model_);
        rebuild_topology();
    }
    torn_particles_ = 0;
    pending_tear_.reset();
    for (Collider& c : params_.colliders)  // particles attached by hand: held where they start
        if (c.attach.region == ColliderAttach::Region::Listed) c.attach.local.clear();
    solver_->load(model_, plan_, params_);  // clears the solver's inputs
    carries_.clear();  // a collider moved by hand stays where it has got to
    solver_carrying_ = false;
    inv_mass_ = model_.inv_mass;
    for (const Collider& c : params_.colliders)
        if (c.attach.region == ColliderAttach::Region::Listed)
            for (int p : c.attach.particles) inv_mass_[static_cast<size_t>(p)] = 0.0f;
    grabbed_ = -1;
    inputs_ = FrameInputs{};
    frame_ = 0;
}

ParticleState Simulation::state() const {
    ParticleState s = solver_->get_state();
    s.inv_mass = inv_mass_;
    return s;
}

Status Simulation::restore(const ParticleState& state, long long frame) {
    const size_t n = model_.positions.size();
    if (state.x.size() != n || state.v.size() != n || state.inv_mass.size() != n)
        return Status::failure("the state has " + std::to_string(state.x.size()) + " particles, the cloth " +
                               std::to_string(n));
    if (!state.tether_reach.empty() && state.tether_reach.size() != n)
        return Status::failure("the state has " + std::to_string(state.tether_reach.size()) +
                               " tether reaches, the cloth " + std::to_string(n) + " particles");
    grabbed_ = -1;
    inputs_.attached = -1;
    pending_tear_.reset();  // found in the frames left
    carries_.clear();       // (the next frame gives the solver params_ again)
    solver_->set_inputs(inputs_);
    solver_->set_state(state);
    inv_mass_ = state.inv_mass;
    frame_ = frame;
    return Status::success();
}

void Simulation::rebuild_plan() {
    plan_ = make_plan(model_, coloring_, plan_.mode, hybrid_fraction_, tile_size_);
    solver_->set_plan(plan_);
}

void Simulation::set_mode(SolveMode mode) {
    plan_.mode = resolve_mode(mode, solver_->info().name);
    rebuild_plan();
}

void Simulation::set_hybrid_fraction(float fraction) {
    if (!(fraction >= 0.0f && fraction <= 1.0f)) return;
    hybrid_fraction_ = fraction;
    if (plan_.mode == SolveMode::Hybrid) rebuild_plan();
}

void Simulation::set_tile_size(int tile_size) {
    if (tile_size < kMinTileSize || tile_size > kMaxTileSize) return;
    tile_size_ = tile_size;
    if (plan_.mode == SolveMode::Tiled) rebuild_plan();
}

Status Simulation::set_backend(const std::string& backend, const SolverOptions& options) {
    Result<std::unique_ptr<Solver>> next = create_solver(backend, options);
    if (!next) return Status::failure(next.error());
    ParticleState state = solver_->get_state();
    std::unique_ptr<Solver> s = next.take();
    try {
        s->load(model_, plan_, params_);
        s->set_state(state);
        s->set_inputs(inputs_);
    } catch (const std::bad_alloc&) {  // the old solver stays in charge
        return Status::failure(out_of_memory_message(model_.num_particles(), model_.num_constraints()));
    } catch (const std::exception& e) {
        return Status::failure(std::string("the ") + backend + " backend could not take the cloth: " + e.what());
    }
    solver_ = std::move(s);
    solver_carrying_ = false;  // it has params_ (a carry goes on next frame)
    return Status::success();
}

Status Simulation::set_params(const SimParams& params) {
    std::string err = validate_params(params);
    if (err.empty()) err = attach_range_error(params.colliders, model_.num_particles());
    if (err.empty() && params.collision_radius > 0.0f) err = validate_collision_radius(model_, params.collision_radius);
    if (!err.empty()) return Status::failure(err);
    params_ = params;
    solver_->set_params(params_);
    carries_.clear();  // the list may be another: a collider moved by hand stops where it is
    solver_carrying_ = false;
    return Status::success();
}

std::vector<Vec3> Simulation::positions() const {
    std::vector<Vec3> x;
    solver_->get_positions(x);
    return x;
}

void Simulation::set_pinned(int particle, bool pinned) {
    if (particle < 0 || particle >= model_.num_particles()) return;
    inv_mass_[particle] = pinned ? 0.0f : free_mass_[particle];
    if (particle == grabbed_) return;  // applied on release
    solver_->set_particle(particle, positions()[particle], inv_mass_[particle]);
}

void Simulation::set_pinned(const std::vector<int>& particles, bool pinned) {
    const std::vector<Vec3> x = positions();
    for (int p : particles) {
        if (p < 0 || p >= model_.num_particles()) continue;
        inv_mass_[p] = pinned ? 0.0f : free_mass_[p];
        if (p != grabbed_) solver_->set_particle(p, x[p], inv_mass_[p]);  // the held one: on release
    }
}

bool Simulation::grab(const Ray& ray) {
    release();
    if (!finite_ray(ray)) return false;
    const std::vector<Vec3> x = positions();
    PickHit hit = pick(model_.triangles, x, ray);
    if (hit.particle < 0) return false;
    hold(hit.particle, ray_point(ray, hit.t));
    grab_depth_ = hit.t * length(ray.dir);
    return true;
}

bool Simulation::grab_particle(int particle) {
    release();
    if (particle < 0 || particle >= model_.num_particles()) return false;
    hold(particle, positions()[particle]);
    grab_depth_ = 0.0f;  // no ray: drag() then holds it at the ray's origin
    return true;
}

// A free particle is attached to the target (the solver's drag stage, a compliant XPBD
// attachment: it keeps its mass and its velocity). A pinned one has no mass to pull: it is
// moved with the target, as a pin is placed, and stays pinned where it is let go.
void Simulation::hold(int particle, Vec3 target) {
    grabbed_ = particle;
    grab_target_ = target;
    inputs_.anchor = target;  // where it is held: the anchor starts there and follows drag_to()
    held_mass_ = inv_mass_[particle];
    held_pinned_ = held_mass_ == 0.0f;
    apply_hold();
}

void Simulation::apply_hold() {
    if (held_pinned_) {
        solver_->set_particle(grabbed_, grab_target_, 0.0f);
        return;
    }
    inputs_.attached = grabbed_;
    inputs_.target = grab_target_;
    solver_->set_inputs(inputs_);
}

// The drag's anchor as the solver moved it over one frame: the same steps, the same bits.
void Simulation::follow_anchor() {
    if (inputs_.attached < 0) return;
    const SubstepConsts c = make_substep_consts(params_);
    for (int k = 0; k < params_.substeps; ++k) inputs_.anchor = drag_anchor_step(c, inputs_.anchor, inputs_.target);
}

bool Simulation::anchor_moving() const {
    const Vec3 a = inputs_.anchor, t = inputs_.target;
    return inputs_.attached >= 0 && !(a.x == t.x && a.y == t.y && a.z == t.z);
}

void Simulation::drag(const Ray& ray) {
    if (grabbed_ < 0 || !finite_ray(ray)) return;
    drag_to(ray_point(ray, grab_depth_ / length(ray.dir)));
}

void Simulation::drag_to(Vec3 x) {
    if (grabbed_ < 0) return;
    // Bounded to the scene: the box of the rest shape and of the colliders resolved before the
    // solve (the sphere, the ground), grown by its largest side (at least 1 m) all round, and
    // outside those colliders, which a held particle does not collide with. A target far away
    // (a ray from 1e30 m) squares past float range.
    Vec3 lo = model_.positions[0], hi = lo;
    auto include = [&](Vec3 p) {
        lo = Vec3{std::fmin(lo.x, p.x), std::fmin(lo.y, p.y), std::fmin(lo.z, p.z)};
        hi = Vec3{std::fmax(hi.x, p.x), std::fmax(hi.y, p.y), std::fmax(hi.z, p.z)};
    };
    for (const Vec3& p : model_.positions) include(p);
    std::vector<Collider> before;
    for (const Collider& c : scene_colliders(params_))
        if (c.resolve == ColliderResolve::BeforeSolve) before.push_back(c);
    for (const Collider& c : before) {
        const Vec3 r{c.radius, c.radius, c.radius};
        if (c.type == ColliderType::Sphere) { include(c.center - r); include(c.center + r); }
        else include(Vec3{lo.x, c.center.y, lo.z});
    }
    const float m = std::fmax(std::fmax(hi.x - lo.x, 1.0f), std::fmax(hi.y - lo.y, hi.z - lo.z));
    if (std::isnan(x.x) || std::isnan(x.y) || std::isnan(x.z)) return;
    x = Vec3{std::fmin(std::fmax(x.x, lo.x - m), hi.x + m), std::fmin(std::fmax(x.y, lo.y - m), hi.y + m),
             std::fmin(std::fmax(x.z, lo.z - m), hi.z + m)};
    for (const Collider& c : before) {  // in the order integrate_particle resolves them
        if (c.type != ColliderType::Sphere) {
            x.y = std::fmax(x.y, c.center.y + params_.thickness);
            continue;
        }
        const float reach = c.radius + params_.thickness, len = length(x - c.center);
        if (len < reach) x = len > kMinConstraintLength ? c.center + (x - c.center) * (reach / len) : c.center + Vec3{0.0f, reach, 0.0f};
    }
    grab_target_ = x;
    apply_hold();
}

// Letting go removes the attachment and nothing else: the particle keeps its velocity, so the
// cloth goes on with the momentum the drag gave it and no more. A particle held as a pin, or
// pinned or unpinned while held, gets its mass now (and stays where it is).
void Simulation::release() {
    if (grabbed_ < 0) return;
    const int i = grabbed_;
    grabbed_ = -1;
    if (inputs_.attached >= 0) {
        inputs_.attached = -1;
        solver_->set_inputs(inputs_);
    }
    if (held_pinned_ || held_mass_ != inv_mass_[i]) solver_->set_particle(i, positions()[i], inv_mass_[i]);
}

}  // namespace drape
