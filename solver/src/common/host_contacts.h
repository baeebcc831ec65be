// Contacts of a CPU backend after the constraint passes of each substep: self-collision
// through the spatial hash (common/self_collision_math.h) and the colliders
// (common/collider_math.h). Shared by `serial` and `omp`: apply() is written with orphaned
// OpenMP work-sharing: the CPU executor (cpu/cpu_solver.cpp) calls it from every thread of
// its parallel region, or outside any region on one thread (`serial`), where the same loops
// run on that thread.
// Every loop is per particle and gathers, and the bucket fill is one ordered loop,
// so the result is bitwise the same for any thread count.
#pragma once

#include <cstdint>
#include <vector>

#include "common/collider_math.h"
#include "common/self_collision_math.h"
#include "drape/model.h"
#include "drape/params.h"

namespace drape {

/// Counters of the self-collision stage since load().
struct SelfCollisionStats {
    long long rebuilds = 0;    ///< hash and list rebuilds
    long long overflows = 0;   ///< particles whose last list dropped partners (kSelfMaxNeighbours)
    long long listed = 0;      ///< partners in the last lists (sum over particles)
};

/// A cloth's particles as the contact stage reads them: positions and the substep's start
/// positions, `stride` floats per particle with xyz first (3: arrays of Vec3; 4: the vector
/// kernels' arrays, cpu/cpu_kernels.h), and the inverse masses (one float each).
struct ContactArrays {
    float* x = nullptr;          ///< positions (read and written)
    const float* prev = nullptr;  ///< positions at the substep's start
    int stride = 3;               ///< floats per particle in x and prev
    const float* w = nullptr;     ///< inverse masses
};

/// Self-collision and collider state of one CPU cloth.
class HostContacts {
public:
    /// Takes the model's rest positions and the parameters.
    void load(const ClothModel& model, const SimParams& params);
    /// New parameters (switch, radius, friction, colliders); lists are rebuilt next substep.
    void set_params(const SimParams& params);
    /// The particle state was replaced: rebuild the lists next substep.
    void invalidate() { force_ = true; }
    /// True when apply() does anything.
    bool active() const { return self_on_ || !set_.items.empty(); }
    /// Runs the contacts on positions x (prev: the substep's start, w: inverse masses). Call
    /// from every thread of an OpenMP team, or from outside any parallel region (never from
    /// one thread inside a region: its work-sharing would wait for the others).
    void apply(const ContactArrays& a, int n);
    /// apply() on arrays of Vec3.
    void apply(Vec3* x, const Vec3* prev, const float* w, int n) { apply(ContactArrays{&x[0].x, &prev[0].x, 3, w}, n); }
    /// Counters (lists as of the last rebuild).
    SelfCollisionStats stats() const;
    /// The radius in use (m).
    float radius() const { return radius_; }

private:
    void self_collide(const ContactArrays& a, int n);
    void rebuild(const float* x, int stride, int n);
    void fill_buckets(int n);

    std::vector<Vec3> rest_;      // rest positions (what "close at rest" is measured in)
    float model_radius_ = 0.0f;   // default radius of the model (half its mean edge)
    float radius_ = 0.0f;
    bool self_on_ = false;
    bool force_ = true;
    SelfConsts self_;
    ColliderSet set_;
    float reach_ = 0.0f;
    float friction_ = 0.0f;
    long long rebuilds_ = 0;

    std::vector<Vec3> built_;            // positions at the last rebuild
    std::vector<int32_t> cells_;         // 3 per particle
    std::vector<uint32_t> bucket_of_;    // per particle
    std::vector<int32_t> bucket_start_;  // table + 1
    std::vector<int32_t> bucket_entries_;  // particles by bucket, ascending within
    std::vector<int32_t> cursor_;        // fill position per bucket
    std::vector<int32_t> entry_cells_;   // 3 per entry: cell of the entry's particle
    std::vector<Vec3> entry_x_;          // position of the entry's particle
    std::vector<int32_t> list_;          // kSelfMaxNeighbours per particle
    std::vector<int32_t> list_count_;    // per particle (may exceed the capacity)
    std::vector<Vec3> out_;              // gathered positions
    std::vector<DisplacementBox> thread_box_;  // per thread: displacements since the rebuild
};

}  // namespace drape
