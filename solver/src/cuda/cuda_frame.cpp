// Issuing a frame: the stage list (common/stage_plan.h) walked into launches, one by one with
// events between stages (Launch) or captured once into a CUDA graph (the other variants).
// Every variant enqueues the same kernels in the same order, so all give the same bits.
#include <algorithm>

#include "cuda/cuda_solver.h"

namespace drape {
namespace cuda {

// One frame: the stage list, substep by substep, then the frame's stages (the last
// substep's velocity, the normals), so every frame ends with a complete state. With `timed`,
// CUDA events mark where the reported stage changes.
void CudaSolver::enqueue_frame(bool timed, bool pdl) {
    const DeviceView d = view();
    cudaStream_t st = stream_.get();
    size_t next = event_stage_.size();  // timed frames append after this step's earlier ones
    Stage current = Stage::Count;
    auto mark = [&](Stage s) {
        if (!timed || s == current) return;
        if (next == events_.size()) events_.emplace_back();
        CUDA_CHECK(cudaEventRecord(events_[next].get(), st));
        event_stage_.resize(std::max(event_stage_.size(), next + 1));
        event_stage_[next++] = s;
        current = s;
    };
    for (int s = 0; s < stages_.substeps; ++s)
        for (const StageOp& op : stages_.substep) {
            mark(op.timer);
            enqueue_stage(op, s, d, st, pdl);
        }
    for (const StageOp& op : stages_.frame) {
        mark(op.timer);
        enqueue_stage(op, 0, d, st, pdl);
    }
    mark(Stage::Count);  // end marker
}

// One stage's launches at substep `substep` (0 for the frame's stages).
void CudaSolver::enqueue_stage(const StageOp& op, int substep, const DeviceView& d, cudaStream_t st,
                               bool pdl) const {
    switch (op.kind) {
        case StageKind::Integrate:
            launch_integrate(d, consts_, folds(op, substep), st, pdl);
            return;
        case StageKind::Colored:
            launch_independent(d, consts_, op.begin, op.end, st, pdl);
            return;
        case StageKind::Air:
            launch_air(d, air_, st, pdl);
            return;
        case StageKind::Dashpot:
            launch_dashpot(d, consts_, inputs_.attached, st, pdl);
            return;
        case StageKind::Attach:
            launch_attach(d, consts_, inputs_.attached, st, pdl);
            return;
        case StageKind::Carry:
            contacts_.enqueue_carry(d, st, substep);
            return;
        case StageKind::Jacobi:
            launch_jacobi(d, consts_, op.begin, op.end, adj_offsets_[op.adjacency].get(),
                          adj_entries_[op.adjacency].get(), st, pdl);
            return;
        case StageKind::Tiled:
            tilings_.enqueue(op.tiling, d, consts_, op.integrate, folds(op, substep), st, pdl);
            return;
        case StageKind::Tether:
            launch_tether(d, st, pdl);
            return;
        case StageKind::Contacts:
            contacts_.enqueue(d, st, substep);
            return;
        case StageKind::Velocity:
            launch_velocity(d, consts_, st, pdl);
            return;
        case StageKind::Normals:
            launch_normals(d, st, pdl);
            return;
    }
}

void CudaSolver::step_launch(int frames) {
    event_stage_.clear();
    for (int f = 0; f < frames; ++f) {
        contacts_.begin_frame(frame_time(f), stream_.get());
        enqueue_frame(true, false);
    }
    CUDA_CHECK(cudaStreamSynchronize(stream_.get()));
    for (size_t k = 0; k + 1 < event_stage_.size(); ++k) {
        if (event_stage_[k] == Stage::Count) continue;  // a frame's end marker
        float ms = 0.0f;
        CUDA_CHECK(cudaEventElapsedTime(&ms, events_[k].get(), events_[k + 1].get()));
        times_.ms[static_cast<int>(event_stage_[k])] += ms;
    }
    times_.fused = false;
}

void CudaSolver::step_graph(int frames) {
    cudaStream_t st = stream_.get();
    if (!graph_.ready()) {
        CUDA_CHECK(cudaStreamBeginCapture(st, cudaStreamCaptureModeThreadLocal));
        try {
            enqueue_frame(false, active_ == CudaVariant::GraphPdl);
        } catch (...) {
            cudaGraph_t broken = nullptr;
            log_error(cudaStreamEndCapture(st, &broken), "cudaStreamEndCapture");
            if (broken != nullptr) log_error(cudaGraphDestroy(broken), "cudaGraphDestroy");
            throw;
        }
        cudaGraph_t graph = nullptr;
        CUDA_CHECK(cudaStreamEndCapture(st, &graph));
        graph_.instantiate(graph);
    }
    CUDA_CHECK(cudaEventRecord(start_.get(), st));
    for (int f = 0; f < frames; ++f) {
        contacts_.begin_frame(frame_time(f), st);  // the captured launches read these items
        CUDA_CHECK(cudaGraphLaunch(graph_.get(), st));
    }
    CUDA_CHECK(cudaEventRecord(stop_.get(), st));
    CUDA_CHECK(cudaEventSynchronize(stop_.get()));
}

}  // namespace cuda
}  // namespace drape
