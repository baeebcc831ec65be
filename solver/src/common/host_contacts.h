// Contacts of a CPU backend after the constraint passes of each substep: self-collision
// through the spatial hash (common/self_collision_math.h) and the colliders
// (common/collider_math.h). Shared by `serial` and `omp`: apply() is written with orphaned
// OpenMP work-sharing: the CPU executor (cpu/cpu_solver.cpp) calls it from every thread of
// its parallel region, or outside any region on one thread (`serial`), where the same loops
// run on that thread.
// Every loop is per particle and gathers, and the bucket fill is one ordered loop,
// so the result is bitwise the same for any thread count. On the kernels' 4-float arrays the
// per-substep loops are the vector kernels of cpu/cpu_contacts.h; the lists are rebuilt a
// cell at a time (cpu/contact_lists.cpp).
#pragma once

#include <cstdint>
#include <vector>

#include "common/collider_frames.h"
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
    /// `substep`: which of the frame's substeps (where colliders move: their pose then).
    void apply(const ContactArrays& a, int n, int substep = 0);
    /// apply() on arrays of Vec3.
    void apply(Vec3* x, const Vec3* prev, const float* w, int n) { apply(ContactArrays{&x[0].x, &prev[0].x, 3, w}, n); }
    /// Before each frame (outside any parallel region): the moving colliders' poses of the
    /// frame that starts at time t0 (s).
    void begin_frame(double t0) { frames_.fill(t0); }
    /// The colliders' items per substep (attachments read them too).
    const ColliderFrames& frames() const { return frames_; }
    /// Counters (lists as of the last rebuild).
    SelfCollisionStats stats() const;
    /// Particle i's partners as of the last rebuild (for tests).
    std::vector<int32_t> partners(int i) const;
    /// The radius in use (m).
    float radius() const { return radius_; }

private:
    static constexpr int kChunk = 8;  // entries a candidate copy moves at once
    struct Candidates {               // the entries of the cells around a cell (padded)
        std::vector<float> c4;        // 4 per entry, as entry4_
    };
    struct ThreadScratch {            // one per thread of the rebuild
        Candidates candidates;        // kSelfMaxCandidates + 1, padded
        std::vector<int32_t> near;    // candidates within the query distance (+ a vector of room)
        std::vector<int32_t> firsts;  // first entry of each cell of a bucket (hash)
    };
    struct CellBounds {  // of the cells of a thread's particles
        int32_t lo[3] = {INT32_MAX, INT32_MAX, INT32_MAX};
        int32_t hi[3] = {INT32_MIN, INT32_MIN, INT32_MIN};
    };
    struct Grid {             // how a rebuild indexes the cells
        bool dense = false;   // a grid over the cells' bounds (else the hash)
        int64_t buckets = 0;  // grid cells or hash buckets
        int32_t lo[3] = {0, 0, 0};  // grid: the lowest cell (1 cell of margin below it)
        int64_t dim[3] = {0, 0, 0}; // grid: cells along each axis
    };
    struct Range {
        int begin = 0;
        int end = 0;
    };
    static Range thread_range(int n);
    void self_collide(const ContactArrays& a, int n, Range mine);
    void size_scratch(int threads, int n);
    // cpu/contact_lists.cpp
    static size_t max_grid_cells(int n);
    Grid grid_of(int n) const;
    uint32_t bucket_in(const Grid& g, const int32_t* cell) const;
    void rebuild(const float* x, int stride, int n);
    void fill_buckets(int n, int buckets);
    void lists_by_grid(const Grid& g, int n);
    void lists_by_hash();
    int append_candidates(int begin, int end, Candidates& c, int count) const;
    static void pad_candidates(Candidates& c, int count);
    void list_from_candidates(int i, int e, ThreadScratch& t, int count);

    std::vector<Vec3> rest_;      // rest positions (what "close at rest" is measured in)
    float model_radius_ = 0.0f;   // default radius of the model (half its mean edge)
    float radius_ = 0.0f;
    bool self_on_ = false;
    bool force_ = true;
    SelfConsts self_;
    ColliderSet set_;
    ColliderFrames frames_;      // the items per substep where colliders move
    float reach_ = 0.0f;
    float friction_ = 0.0f;
    float lift_ = 0.0f;          // ColliderView::lift
    long long rebuilds_ = 0;

    std::vector<float> built_;           // 4 per particle: positions at the last rebuild
    std::vector<int32_t> cells_;         // 3 per particle
    std::vector<uint32_t> bucket_of_;    // per particle
    std::vector<int32_t> bucket_start_;  // buckets + 1 (room for the hash's and the largest grid's)
    std::vector<int32_t> bucket_entries_;  // particles by bucket, ascending within
    std::vector<int32_t> entry_cells_;   // 3 per entry: cell of the entry's particle
    std::vector<float> entry4_;          // 4 per entry: its particle's position and index (bits)
    std::vector<int32_t> list_;          // kSelfMaxNeighbours per particle (cpu::list_slot)
    std::vector<int32_t> list_count_;    // per particle (may exceed the capacity)
    std::vector<float> out_;             // 4 per particle: positions after the solve
    std::vector<int32_t> moved_;         // the particles the solve moved (each thread: its share)
    std::vector<DisplacementBox> thread_box_;  // per thread: displacements since the rebuild
    std::vector<ThreadScratch> scratch_;       // per thread of the rebuild
    std::vector<CellBounds> thread_cells_;     // per thread of the rebuild
};

}  // namespace drape
