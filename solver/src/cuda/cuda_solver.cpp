// CudaSolver: state on the device; a frame is the stage list (common/stage_plan.h) walked into
// launches, issued one by one or as one CUDA graph (SolverOptions::cuda_variant). Every
// variant enqueues the same kernels in the same order (enqueue_frame, cuda_frame.cpp), so all
// give the same bits.
#include "cuda/cuda_solver.h"

#include "common/tethers.h"
#include "drape/collider_motion.h"
#include "drape/scene_colliders.h"

#include <algorithm>
#include <chrono>
#include <stdexcept>

namespace drape {
namespace cuda {

CudaSolver::CudaSolver(int device, CudaVariant variant) : binding_(device), requested_(variant) {
    cudaDeviceProp prop{};
    CUDA_CHECK(cudaGetDeviceProperties(&prop, device));
    device_name_ = prop.name;
    sms_ = prop.multiProcessorCount;
    major_ = prop.major;
    flag_.resize(1);
    resolve_variant();
}

// Auto by size; overlapped launches need sm_90 (elsewhere the plain graph, and info() says so).
void CudaSolver::resolve_variant() {
    active_ = requested_;
    if (active_ == CudaVariant::Auto)
        active_ = np_ <= kAutoPdlMaxParticles ? CudaVariant::GraphPdl : CudaVariant::Graph;
    if (active_ == CudaVariant::GraphPdl && major_ < 9) active_ = CudaVariant::Graph;
}

void CudaSolver::bind() const { CUDA_CHECK(cudaSetDevice(binding_.device)); }

void CudaSolver::require_loaded(const char* what) const {
    if (!loaded_) throw std::logic_error(std::string("cuda solver: ") + what + " before load()");
}

BackendInfo CudaSolver::info() const {
    BackendInfo i;
    i.name = "cuda";
    i.device = device_name_ + " (" + to_string(active_) + ")";
    i.threads = sms_;
    return i;
}

DeviceView CudaSolver::view() const {
    DeviceView d;
    d.x = x_.get();
    d.prev = prev_.get();
    d.v = v_.get();
    d.normals = normals_.get();
    d.g = g_.get();
    d.rate = rate_.get();
    d.cons = cons_.get();
    d.tris = tris_.get();
    d.vt_offsets = vt_offsets_.get();
    d.vt_entries = vt_entries_.get();
    d.tri_force = tri_force_.get();
    d.inputs = inputs_dev_.get();
    d.drag_anchor = inputs_dev_.get() + 2;
    d.tether_pin = tether_pin_.get();
    d.tether_rest = tether_rest_.get();
    d.tether_reach = tether_reach_.get();
    d.dashpot = dashpot_.get();
    d.num_particles = np_;
    d.num_constraints = nc_;
    d.num_triangles = static_cast<int>(host_tris_.size());
    return d;
}

void CudaSolver::load(const ClothModel& model, const PassPlan& plan, const SimParams& params) {
    bind();
    loaded_ = false;
    try {
        load_unchecked(model, plan, params);
    } catch (...) {
        loaded_ = false;
        throw;
    }
}

void CudaSolver::load_unchecked(const ClothModel& model, const PassPlan& plan, const SimParams& params) {
    ck_valid_ = false;
    np_ = model.num_particles();
    if (model.inv_mass.size() != static_cast<size_t>(np_))
        throw std::invalid_argument("cuda solver: model masses do not match its positions");
    x_.resize(np_);
    prev_.resize(np_);
    v_.resize(np_);
    normals_.resize(np_);
    tris_.upload(model.triangles);
    host_tris_ = model.triangles;
    tri_force_.resize(model.triangles.size());
    dashpot_.resize(static_cast<size_t>(dashpot_chunks(np_)) + 1);  // the chunks' sums, then the shift
    rest_area_ = cloth_rest_area(model);
    mass_units_ = model.mass_units();
    Csr vt = vertex_triangles(model);
    vt_offsets_.upload(vt.offsets);
    vt_entries_.upload(vt.entries);
    loaded_ = true;

    ParticleState s;
    s.x = model.start_positions();
    s.v.assign(np_, Vec3{0.0f, 0.0f, 0.0f});
    s.inv_mass = model.inv_mass;
    for (const ColliderAttachment& a : collider_attachments(after_solve_colliders(params), s.x))  // held: no mass
        s.inv_mass[static_cast<size_t>(a.particle)] = 0.0f;
    set_state(s);  // also the normals of the initial positions, as in the CPU backends
    if (np_ > 0) CUDA_CHECK(cudaMemset(prev_.get(), 0, sizeof(float4) * prev_.size()));
    params_ = params;
    consts_ = make_substep_consts(params);
    air_ = make_air_consts(params.air, consts_.dt, air_mass_unit(params.air, rest_area_, mass_units_));
    inputs_ = FrameInputs{};
    upload_inputs();
    contacts_.load(model, params);
    set_plan(plan);
}

void CudaSolver::set_plan(const PassPlan& plan) {
    require_loaded("set_plan");
    bind();
    graph_.reset();
    nc_ = static_cast<int>(plan.constraints.size());
    cons_.upload(plan.constraints);
    host_cons_ = plan.constraints;
    tethers_stale_ = true;
    tilings_.load(plan, np_);
    adj_offsets_.clear();
    adj_entries_.clear();
    for (const Csr& csr : plan.adjacency) {
        if (csr.offsets.size() != static_cast<size_t>(np_) + 1)
            throw std::invalid_argument("cuda solver: plan adjacency does not match the particle count");
        adj_offsets_.emplace_back();
        adj_offsets_.back().upload(csr.offsets);
        adj_entries_.emplace_back();
        adj_entries_.back().upload(csr.entries);
    }
    bool any_jacobi = false;
    for (const Pass& p : plan.passes) {
        if (p.begin < 0 || p.end > nc_ || p.begin > p.end)
            throw std::invalid_argument("cuda solver: pass range outside the plan");
        if (p.tiled()) {
            if (p.tiling >= static_cast<int>(plan.tilings.size()))
                throw std::invalid_argument("cuda solver: tiled pass without tiling");
        } else if (!p.independent) {
            if (p.adjacency < 0 || p.adjacency >= static_cast<int>(adj_offsets_.size()))
                throw std::invalid_argument("cuda solver: Jacobi pass without adjacency");
            any_jacobi = true;
        }
    }
    g_.resize(any_jacobi ? static_cast<size_t>(nc_) : 0);
    rate_.resize(any_jacobi ? static_cast<size_t>(np_) : 0);
    passes_ = plan.passes;
    restage();
    resolve_variant();
}

void CudaSolver::set_params(const SimParams& params) {
    require_loaded("set_params");
    params_ = params;
    consts_ = make_substep_consts(params);
    air_ = make_air_consts(params.air, consts_.dt, air_mass_unit(params.air, rest_area_, mass_units_));
    graph_.reset();
    contacts_.set_params(params);
    restage();
}

// The stages of the current passes and parameters (the contact stage may come or go). A first
// pass tiled over every particle integrates its tiles itself (one kernel less a substep).
void CudaSolver::restage() {
    StageOptions o;
    o.contacts = contacts_.active();
    o.integrate_in_tiles = !passes_.empty() && passes_[0].tiled() && tilings_.covers_all(passes_[0].tiling);
    o.attached = inputs_.attached >= 0;
    o.tethered = params_.tethers && tethers_.count > 0;
    o.carried = contacts_.carries();
    stages_ = make_stage_plan(passes_, params_, o);
}

void CudaSolver::upload_inputs() {
    const float4 in[3] = {make_float4(inputs_.wind.x, inputs_.wind.y, inputs_.wind.z, 0.0f),
                          make_float4(inputs_.target.x, inputs_.target.y, inputs_.target.z, 0.0f),
                          make_float4(inputs_.anchor.x, inputs_.anchor.y, inputs_.anchor.z, 0.0f)};
    inputs_dev_.resize(3);
    CUDA_CHECK(cudaMemcpy(inputs_dev_.get(), in, sizeof in, cudaMemcpyHostToDevice));
}

// The wind and target are read from device memory by the captured graph; a new attached
// particle (or none) changes the launches, so the graph is captured again.
void CudaSolver::set_inputs(const FrameInputs& inputs) {
    require_loaded("set_inputs");
    if (inputs.attached < -1 || inputs.attached >= np_)
        throw std::out_of_range("cuda solver: set_inputs attached index out of range");
    bind();
    const bool replan = inputs.attached != inputs_.attached;
    inputs_ = inputs;
    upload_inputs();
    if (replan) {
        graph_.reset();
        restage();
    }
}

// The tethers of the current pins, built on the host as the CPU backends build them (same
// function, same bits); a new stage list and graph where they changed.
void CudaSolver::refresh_tethers() {
    if (!params_.tethers) {
        reach_stale_ = true;  // not kept while off
        handed_ = HandedReach{};
        return;
    }
    std::vector<float4> x4;  // the state as it is now, read only where needed
    if (!host_w_valid_) {    // after a checkpoint restore: its masses
        x_.download(x4);
        for (int i = 0; i < np_; ++i) host_w_[i] = x4[i].w;
        host_w_valid_ = true;
    }
    const bool rebuild = tethers_stale_ || pins_differ(host_w_, tether_w_);
    if (!rebuild && !reach_stale_) return;
    if (x4.empty()) x_.download(x4);
    std::vector<Vec3> x(np_);
    for (int i = 0; i < np_; ++i) x[i] = Vec3{x4[i].x, x4[i].y, x4[i].z};
    if (rebuild) {
        const bool had = tethers_.count > 0;
        tethers_ = build_tethers(np_, host_cons_, host_w_);
        tether_pin_.upload(tethers_.pin);
        tether_rest_.upload(tethers_.rest);
        tether_w_ = host_w_;
        tethers_stale_ = false;
        graph_.reset();  // the buffers may have moved
        if (had != (tethers_.count > 0)) restage();
    }
    settle_reach(tethers_, x, tether_w_, handed_);  // as the CPU backends fit it: the same bits
    tether_reach_.upload(tethers_.reach);  // the size of the cloth: the buffer stays where it is
    reach_stale_ = false;
}

double CudaSolver::frame_time(int f) const {
    return inputs_.time + f * static_cast<double>(params_.frame_dt);
}

void CudaSolver::step(int frames) {
    require_loaded("step");
    bind();
    times_ = StageTimes{};
    if (frames <= 0 || np_ == 0) return;
    refresh_tethers();
    auto t0 = std::chrono::steady_clock::now();
    if (active_ == CudaVariant::Launch) {
        step_launch(frames);
    } else {
        step_graph(frames);
        float ms = 0.0f;
        CUDA_CHECK(cudaEventElapsedTime(&ms, start_.get(), stop_.get()));
        times_.ms[static_cast<int>(Stage::Integrate)] = ms;
        times_.fused = true;
    }
    CUDA_CHECK(cudaGetLastError());  // faults inside kernels surface at the sync
    inputs_.time = frame_time(frames);
    times_.total_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace cuda
}  // namespace drape
