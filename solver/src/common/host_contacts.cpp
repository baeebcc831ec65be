#include "common/host_contacts.h"

#include <omp.h>

#include <algorithm>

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
    self_ = make_self_consts(radius_, params.friction, n);
    set_ = make_collider_set(params.colliders);
    reach_ = params.thickness;
    friction_ = params.friction;
    force_ = true;
    if (self_on_) {  // scratch sized once here, never inside the parallel region
        built_.resize(n);
        cells_.resize(3 * static_cast<size_t>(n));
        bucket_of_.resize(n);
        bucket_start_.assign(static_cast<size_t>(self_.table) + 1, 0);
        bucket_entries_.resize(n);
        entry_cells_.resize(3 * static_cast<size_t>(n));
        entry_x_.resize(n);
        list_.resize(static_cast<size_t>(n) * kSelfMaxNeighbours);
        list_count_.assign(n, 0);
        out_.resize(n);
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

namespace {

void store3(float* base, int stride, int j, Vec3 v) {
    float* p = base + static_cast<int64_t>(j) * stride;
    p[0] = v.x;
    p[1] = v.y;
    p[2] = v.z;
}

}  // namespace

void HostContacts::apply(const ContactArrays& a, int n) {
    if (self_on_) self_collide(a, n);
    if (!set_.items.empty()) {
        ColliderView v;
        v.items = set_.items.data();
        v.count = static_cast<int>(set_.items.size());
        v.sdf = set_.sdf.data();
        v.reach = reach_;
        v.friction = friction_;
#pragma omp for schedule(static)
        for (int i = 0; i < n; ++i) {
            Vec3 x = load3(a.x, a.stride, i);
            collide_particle(v, a.w[i], load3(a.prev, a.stride, i), x);
            store3(a.x, a.stride, i, x);
        }
    }
}

void HostContacts::self_collide(const ContactArrays& a, int n) {
    // Have the particles moved apart by more than the margin? Each thread boxes its share.
#pragma omp single
    thread_box_.assign(static_cast<size_t>(omp_get_num_threads()), DisplacementBox{});
    DisplacementBox mine;
#pragma omp for schedule(static) nowait
    for (int i = 0; i < n; ++i) grow_box(mine, load3(a.x, a.stride, i), built_[i]);
    thread_box_[static_cast<size_t>(omp_get_thread_num())] = mine;
#pragma omp barrier
    DisplacementBox all;
    for (const DisplacementBox& b : thread_box_)
        for (int k = 0; k < 3; ++k) {
            all.k[k] = std::min(all.k[k], b.k[k]);
            all.k[3 + k] = std::max(all.k[3 + k], b.k[3 + k]);
        }
    if (force_ || lists_stale(all.k, self_)) rebuild(a.x, a.stride, n);

#pragma omp for schedule(static)
    for (int i = 0; i < n; ++i)
        out_[i] = self_contact_position(i, self_, a.x, a.prev, a.stride, a.w, 1,
                                        &list_[static_cast<size_t>(i) * kSelfMaxNeighbours], list_count_[i]);
#pragma omp for schedule(static)
    for (int i = 0; i < n; ++i) store3(a.x, a.stride, i, out_[i]);
}

// Called by every thread of the team (or one thread outside a region).
void HostContacts::rebuild(const float* x, int stride, int n) {
#pragma omp for schedule(static)
    for (int i = 0; i < n; ++i) {
        const Vec3 xi = load3(x, stride, i);
        const Cell c = cell_of(xi, self_.inv_cell);
        cells_[3 * static_cast<size_t>(i)] = c.x;
        cells_[3 * static_cast<size_t>(i) + 1] = c.y;
        cells_[3 * static_cast<size_t>(i) + 2] = c.z;
        bucket_of_[i] = cell_bucket(c.x, c.y, c.z, self_.table);
        built_[i] = xi;
    }
#pragma omp single
    {
        fill_buckets(n);
        force_ = false;
        ++rebuilds_;
    }
#pragma omp for schedule(static)
    for (int k = 0; k < n; ++k) {  // copies next to the entries: a bucket is one sweep
        const int j = bucket_entries_[k];
        for (int a = 0; a < 3; ++a) entry_cells_[3 * static_cast<size_t>(k) + a] = cells_[3 * static_cast<size_t>(j) + a];
        entry_x_[k] = load3(x, stride, j);
    }
    BucketView bv;
    bv.start = bucket_start_.data();
    bv.entries = bucket_entries_.data();
    bv.cells = entry_cells_.data();
    bv.x = &entry_x_[0].x;
    bv.stride = 3;
#pragma omp for schedule(static)
    for (int i = 0; i < n; ++i) {
        const int32_t* c = &cells_[3 * static_cast<size_t>(i)];
        list_count_[i] = self_query(i, load3(x, stride, i), Cell{c[0], c[1], c[2]}, self_, rest_.data(), bv,
                                    &list_[static_cast<size_t>(i) * kSelfMaxNeighbours]);
    }
}

// Counting sort of the particles by bucket: counts, exclusive prefix sums, then one ordered
// pass, so each bucket lists its particles in ascending order (the order the GPU sorts to).
void HostContacts::fill_buckets(int n) {
    std::fill(bucket_start_.begin(), bucket_start_.end(), 0);
    for (int i = 0; i < n; ++i) ++bucket_start_[bucket_of_[i] + 1];
    for (size_t b = 1; b < bucket_start_.size(); ++b) bucket_start_[b] += bucket_start_[b - 1];
    // bucket_start_[b] is now where bucket b begins; advance a cursor per bucket.
    cursor_.assign(bucket_start_.begin(), bucket_start_.end() - 1);
    for (int i = 0; i < n; ++i) bucket_entries_[cursor_[bucket_of_[i]]++] = i;
}

}  // namespace drape
