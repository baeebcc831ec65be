// CudaSolver's state in and out: reading and setting particles, a torn cloth's state carried,
// checkpoints on the device, the arrays the viewer and Python share, and the finite check. The
// frame itself (the stage list walked into launches) is in cuda_frame.cpp.
#include "cuda/cuda_solver.h"

#include "common/host_normals.h"

#include <stdexcept>
#include <utility>

namespace drape {
namespace cuda {

ParticleState CudaSolver::get_state() const {
    require_loaded("get_state");
    bind();
    std::vector<float4> x, v;
    x_.download(x);
    v_.download(v);
    ParticleState s;
    s.x.resize(np_);
    s.v.resize(np_);
    s.inv_mass.resize(np_);
    for (int i = 0; i < np_; ++i) {
        s.x[i] = Vec3{x[i].x, x[i].y, x[i].z};
        s.inv_mass[i] = x[i].w;
        s.v[i] = Vec3{v[i].x, v[i].y, v[i].z};
    }
    if (!handed_.pending(s.inv_mass, s.tether_reach) && params_.tethers && !tethers_stale_ && !reach_stale_ &&
        !pins_differ(s.inv_mass, tether_w_))
        tether_reach_.download(s.tether_reach);
    return s;
}

void CudaSolver::set_state(const ParticleState& state) {
    require_loaded("set_state");
    const size_t n = static_cast<size_t>(np_);
    if (state.x.size() != n || state.v.size() != n || state.inv_mass.size() != n)
        throw std::invalid_argument("cuda solver: set_state sizes do not match the loaded model");
    bind();
    std::vector<float4> x(n), v(n);
    for (size_t i = 0; i < n; ++i) {
        x[i] = make_float4(state.x[i].x, state.x[i].y, state.x[i].z, state.inv_mass[i]);
        v[i] = make_float4(state.v[i].x, state.v[i].y, state.v[i].z, 0.0f);
    }
    x_.upload(x);
    v_.upload(v);
    host_w_ = state.inv_mass;
    host_w_valid_ = true;
    if (handed_.keep(state.tether_reach, state.inv_mass, n)) reach_stale_ = true;  // taken where the pins are the same
    contacts_.invalidate();
    // A renderer may draw before the next step: normals of the new positions (host formula,
    // same order and bits as the normals kernel's gather).
    std::vector<Vec3> n_host;
    host_vertex_normals(host_tris_, state.x, n_host);
    normals_.upload(n_host);
}

// As the CPU backends take a torn cloth (HostCloth::load_torn): the whole cloth uploaded anew,
// but the tethers repaired on the host from the old cloth's where they outlast the tear, not
// built anew at the next step (repair_tethers gives build_tethers' result: the same bits).
void CudaSolver::load_torn(const ClothModel& model, const PassPlan& plan, const SimParams& params,
                           const ParticleState& state, const std::vector<int>& source,
                           const std::vector<int>& changed) {
    const bool carried = loaded_ && params_.tethers && params.tethers && !tethers_stale_ && host_w_valid_ &&
                         tethers_outlast_tear(tether_w_, host_w_, state.inv_mass, source);
    Tethers old = std::move(tethers_);
    tethers_ = Tethers{};
    load(model, plan, params);
    set_state(state);
    if (!carried) return;  // built at the next step (refresh_tethers)
    tethers_ = repair_tethers(std::move(old), source, changed, host_cons_, host_w_);
    tether_pin_.upload(tethers_.pin);
    tether_rest_.upload(tethers_.rest);
    tether_w_ = host_w_;
    tethers_stale_ = false;
    reach_stale_ = true;  // fitted to the positions at the next step, as a new build is
    graph_.reset();       // the buffers may have moved
    restage();            // with the tethers' stage where they have one
}

void CudaSolver::get_positions(std::vector<Vec3>& out) const {
    require_loaded("get_positions");
    bind();
    std::vector<float4> x;
    x_.download(x);
    out.resize(x.size());
    for (size_t i = 0; i < x.size(); ++i) out[i] = Vec3{x[i].x, x[i].y, x[i].z};
}

void CudaSolver::get_normals(std::vector<Vec3>& out) const {
    require_loaded("get_normals");
    bind();
    normals_.download(out);
}

void CudaSolver::set_particle(int index, Vec3 position, float inv_mass) {
    require_loaded("set_particle");
    if (index < 0 || index >= np_) throw std::out_of_range("cuda solver: set_particle index out of range");
    bind();
    const float4 x = make_float4(position.x, position.y, position.z, inv_mass);
    if (host_w_valid_) host_w_[index] = inv_mass;  // else read back whole at the next step
    const float4 zero = make_float4(0.0f, 0.0f, 0.0f, 0.0f);
    CUDA_CHECK(cudaMemcpy(x_.get() + index, &x, sizeof(float4), cudaMemcpyHostToDevice));
    CUDA_CHECK(cudaMemcpy(v_.get() + index, &zero, sizeof(float4), cudaMemcpyHostToDevice));
}

bool CudaSolver::finite() const {
    require_loaded("finite");
    bind();
    launch_finite(view(), flag_.get(), stream_.get());
    int bad = 0;
    CUDA_CHECK(cudaMemcpyAsync(&bad, flag_.get(), sizeof(int), cudaMemcpyDeviceToHost, stream_.get()));
    CUDA_CHECK(cudaStreamSynchronize(stream_.get()));
    return bad == 0;
}

void CudaSolver::save_checkpoint() {
    require_loaded("save_checkpoint");
    bind();
    ck_x_.resize(x_.size());
    ck_v_.resize(v_.size());
    ck_normals_.resize(normals_.size());
    cudaStream_t st = stream_.get();
    if (np_ > 0) {
        CUDA_CHECK(cudaMemcpyAsync(ck_x_.get(), x_.get(), sizeof(float4) * x_.size(), cudaMemcpyDeviceToDevice, st));
        CUDA_CHECK(cudaMemcpyAsync(ck_v_.get(), v_.get(), sizeof(float4) * v_.size(), cudaMemcpyDeviceToDevice, st));
        CUDA_CHECK(cudaMemcpyAsync(ck_normals_.get(), normals_.get(), sizeof(Vec3) * normals_.size(),
                                   cudaMemcpyDeviceToDevice, st));
    }
    ck_valid_ = true;
}

void CudaSolver::restore_checkpoint() {
    require_loaded("restore_checkpoint");
    if (!ck_valid_ || np_ == 0) return;
    bind();
    host_w_valid_ = false;  // the checkpoint's pins may differ: refresh_tethers reads them
    cudaStream_t st = stream_.get();
    CUDA_CHECK(cudaMemcpyAsync(x_.get(), ck_x_.get(), sizeof(float4) * x_.size(), cudaMemcpyDeviceToDevice, st));
    CUDA_CHECK(cudaMemcpyAsync(v_.get(), ck_v_.get(), sizeof(float4) * v_.size(), cudaMemcpyDeviceToDevice, st));
    CUDA_CHECK(cudaMemcpyAsync(normals_.get(), ck_normals_.get(), sizeof(Vec3) * normals_.size(),
                               cudaMemcpyDeviceToDevice, st));
    CUDA_CHECK(cudaStreamSynchronize(st));
}

StageTimes CudaSolver::stage_times() const { return times_; }

DeviceArrays CudaSolver::device_arrays() {
    require_loaded("device_arrays");
    return DeviceArrays{reinterpret_cast<float*>(x_.get()), reinterpret_cast<float*>(v_.get()),
                        reinterpret_cast<const float*>(normals_.get()), np_, binding_.device, stream_.get()};
}

bool CudaSolver::write_vertices_to_device(void* device_ptr) {
    require_loaded("write_vertices_to_device");
    if (device_ptr == nullptr) return false;
    bind();
    launch_write_vertices(view(), static_cast<float*>(device_ptr), stream_.get());
    CUDA_CHECK(cudaStreamSynchronize(stream_.get()));
    return true;
}

}  // namespace cuda
}  // namespace drape
