#include "common/host_contacts.h"

#include <omp.h>

#include <algorithm>

#include "cpu/cpu_contacts.h"
#include "cpu/cpu_kernels.h"
#include "drape/scene_colliders.h"

namespace drape {

void HostContacts::load(const ClothModel& model, const SimParams& params) {
    rest_ = model.positions;
    model_radius_ = effective_collision_radius(model, 0.0f);
    rebuilds_ = 0;
    set_params(params);
}

void HostContacts::set_params(const SimParams& params) {
    const int n = static_cast<int>(rest_.size());
    radius_ = params.collision_radius > 0.0f ? params.collision_radius : model_radius_;
    self_on_ = params.self_collision && n > 1;
    self_ = make_self_consts(radius_, params.friction, n, contact_lift(params.frame_dt, params.substeps));
    const std::vector<Collider> after = after_solve_colliders(params);  // the integrate has the rest
    set_ = make_collider_set(after);
    frames_.set(after, set_, params.substeps, params.frame_dt);
    reach_ = params.thickness;
    lift_ = contact_lift(params.frame_dt, params.substeps);
    friction_ = params.friction;
    force_ = true;
    if (self_on_) {  // scratch sized once here, never inside the parallel region
        const size_t blocks = (static_cast<size_t>(n) + cpu::kSelfListBlock - 1) / cpu::kSelfListBlock;
        built_.assign(4 * static_cast<size_t>(n), 0.0f);
        cells_.resize(3 * static_cast<size_t>(n));
        bucket_of_.resize(n);
        bucket_start_.assign(std::max<size_t>(self_.table, max_grid_cells(n)) + 1, 0);
        const size_t entries = static_cast<size_t>(n) + kChunk;  // room for a chunk past the end
        bucket_entries_.assign(entries, 0);
        entry_cells_.resize(3 * static_cast<size_t>(n));
        entry4_.assign(4 * entries, 0.0f);
        list_.assign(blocks * cpu::kSelfListBlock * kSelfMaxNeighbours, 0);
        list_count_.assign(n, 0);
        out_.resize(4 * static_cast<size_t>(n));
        moved_.resize(n);
        thread_box_.resize(kMaxThreads);
        size_scratch(omp_get_max_threads(), n);
    }
}

void HostContacts::size_scratch(int threads, int n) {
    if (scratch_.size() < static_cast<size_t>(threads)) scratch_.resize(static_cast<size_t>(threads));
    thread_cells_.resize(scratch_.size());
    for (ThreadScratch& t : scratch_) {
        const size_t room = kSelfMaxCandidates + 1 + cpu::kSelfListBlock + kChunk;  // padded, a chunk past
        t.candidates.c4.resize(4 * room);
        t.near.resize(kSelfMaxCandidates + 1 + cpu::kSelfListBlock);
        t.firsts.resize(static_cast<size_t>(n));
    }
}

SelfCollisionStats HostContacts::stats() const {
    SelfCollisionStats s;
    s.rebuilds = rebuilds_;
    for (int32_t c : list_count_) {
        s.overflows += c > kSelfMaxNeighbours ? 1 : 0;
        s.listed += std::min(c, kSelfMaxNeighbours);
    }
    return s;
}

std::vector<int32_t> HostContacts::partners(int i) const {
    std::vector<int32_t> p;
    if (!self_on_ || i < 0 || i >= static_cast<int>(list_count_.size())) return p;
    for (int k = 0; k < std::min(list_count_[i], kSelfMaxNeighbours); ++k) p.push_back(list_[cpu::list_slot(i, k)]);
    return p;
}

namespace {

void store3(float* base, int stride, int j, Vec3 v) {
    float* p = base + static_cast<int64_t>(j) * stride;
    p[0] = v.x;
    p[1] = v.y;
    p[2] = v.z;
}

}  // namespace

// This thread's particles: whole list blocks (vectors of the kernels never straddle two
// threads' shares), the same split in every loop of a substep.
HostContacts::Range HostContacts::thread_range(int n) {
    const int t = omp_get_thread_num(), count = omp_get_num_threads();
    const int64_t blocks = (n + cpu::kSelfListBlock - 1) / cpu::kSelfListBlock;
    Range r;
    r.begin = static_cast<int>(std::min<int64_t>(n, blocks * t / count * cpu::kSelfListBlock));
    r.end = static_cast<int>(std::min<int64_t>(n, blocks * (t + 1) / count * cpu::kSelfListBlock));
    return r;
}

void HostContacts::apply(const ContactArrays& a, int n, int substep) {
    const Range mine = thread_range(n);
    if (self_on_) self_collide(a, n, mine);
    if (!set_.items.empty()) {
        ColliderView v;
        v.items = frames_.items(substep);
        v.count = static_cast<int>(set_.items.size());
        v.sdf = set_.sdf.data();
        v.reach = reach_;
        v.friction = friction_;
        v.lift = lift_;
        for (int i = mine.begin; i < mine.end; ++i) {  // the particles self_collide wrote: no barrier
            Vec3 x = load3(a.x, a.stride, i);
            collide_particle(v, a.w[i], load3(a.prev, a.stride, i), x);
            store3(a.x, a.stride, i, x);
        }
    }
}

void HostContacts::self_collide(const ContactArrays& a, int n, Range mine) {
    // Have the particles moved apart by more than the margin? Each thread boxes its share.
    const int team = omp_get_num_threads();  // (thread_box_ holds kMaxThreads: no resize here)
    DisplacementBox box;
    if (a.stride == 4) {
        cpu::displacement_box(a.x, built_.data(), mine.begin, mine.end, box);
    } else {
        for (int i = mine.begin; i < mine.end; ++i) grow_box(box, load3(a.x, a.stride, i), cpu::get3(built_.data(), i));
    }
    thread_box_[static_cast<size_t>(omp_get_thread_num())] = box;
#pragma omp barrier
    DisplacementBox all;
    for (int t = 0; t < team; ++t)  // this team's boxes only (a larger team's are stale)
        for (int k = 0; k < 3; ++k) {
            const DisplacementBox& b = thread_box_[static_cast<size_t>(t)];
            all.k[k] = std::min(all.k[k], b.k[k]);
            all.k[3 + k] = std::max(all.k[3 + k], b.k[3 + k]);
        }
    if (force_ || lists_stale(all.k, self_)) rebuild(a.x, a.stride, n);

    int32_t* moved = moved_.data() + mine.begin;  // the particles that moved, of this thread's share
    int count = 0;
    if (a.stride == 4) {
        const cpu::SelfSolveArrays s{a.x, a.prev, a.w, list_.data(), list_count_.data()};
        count = cpu::self_solve(self_, s, out_.data(), moved, mine.begin, mine.end);
    } else {
        for (int i = mine.begin; i < mine.end; ++i) {
            cpu::set3(out_.data(), i,
                      self_contact_position(i, self_, a.x, a.prev, a.stride, a.w, 1, &list_[cpu::list_slot(i, 0)],
                                            cpu::kSelfListBlock, list_count_[i]));
            moved[count++] = i;
        }
    }
#pragma omp barrier  // every position read before any is replaced
    for (int k = 0; k < count; ++k) store3(a.x, a.stride, moved[k], cpu::get3(out_.data(), moved[k]));
}

}  // namespace drape
