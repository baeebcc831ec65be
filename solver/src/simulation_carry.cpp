// Simulation's side of colliders handled by hand. A collider moved (move_collider): each frame
// it goes at most kMaxColliderDragSpeed toward where it is asked to be, and the solver gets that
// frame's start and end poses as a two-key motion (collider_motion.h), so its substeps move it
// on smoothly, the contacts see its velocity and friction carries the cloth resting on it
// (collide_particle). No backend knows about it: a keyframed collider is what they all run.
// Particles attached (attach_particles): a Listed attach region with their places in the
// collider's frame where they were picked.
#include <algorithm>
#include <cmath>
#include <string>

#include "common/collider_frames.h"
#include "drape/collider_motion.h"
#include "drape/simulation.h"
#include "drape/tunables.h"

namespace drape {

namespace {

bool in_scene(Vec3 v) {
    const float c[3] = {v.x, v.y, v.z};
    for (float f : c)
        if (!std::isfinite(f) || std::fabs(f) > kMaxSceneExtent) return false;
    return true;
}

// Key times inside the frame [t0, t1] (float keys of a double clock): the first at or after t0
// and the last at or before t1, so the frame starts exactly at the start pose and ends exactly
// at the end pose, and the next frame finds the collider resting at its end.
float at_or_after(double t) {
    const float f = static_cast<float>(t);
    return static_cast<double>(f) < t ? std::nextafter(f, INFINITY) : f;
}
float at_or_before(double t) {
    const float f = static_cast<float>(t);
    return static_cast<double>(f) > t ? std::nextafter(f, -INFINITY) : f;
}

// A key placing `c` (no motion of its own) where its fields do: a box's or mesh's rotation is its
// own, a capsule's and sphere's none (their fields place them).
MotionKey key_of(const Collider& c, float time, Vec3 center) {
    MotionKey k;
    k.time = time;
    k.center = center;
    if (c.type == ColliderType::Box || c.type == ColliderType::Mesh) k.rotation_deg = c.rotation_deg;
    return k;
}

// `c` with its centre (a capsule's: mid a-b) moved by d.
void shift(Collider& c, Vec3 d) {
    if (c.type == ColliderType::Capsule) {
        c.a += d;
        c.b += d;
    } else {
        c.center += d;
    }
}

// A collider whose held particles keep their places in its frame wherever it is placed: none,
// or a list of places picked (a region's places are chosen where it starts).
bool holds_by_places(const ColliderAttach& a) {
    return a.region == ColliderAttach::Region::None ||
           (a.region == ColliderAttach::Region::Listed && a.local.size() == a.particles.size());
}

}  // namespace

std::string attach_range_error(const std::vector<Collider>& colliders, int particles) {
    for (size_t k = 0; k < colliders.size(); ++k) {
        const ColliderAttach& a = colliders[k].attach;
        if (a.region == ColliderAttach::Region::Listed && !a.particles.empty() && a.particles.back() >= particles)
            return "collider " + std::to_string(k + 1) + ": attach: particle " + std::to_string(a.particles.back()) +
                   " is beyond the cloth's " + std::to_string(particles) + " particles";
    }
    return "";
}

Status Simulation::attach_particles(int index, const std::vector<int>& particles) {
    if (index < 0 || index >= static_cast<int>(params_.colliders.size()))
        return Status::failure("no collider " + std::to_string(index + 1) + " to attach particles to");
    SimParams next = params_;
    Collider& c = next.colliders[static_cast<size_t>(index)];
    ColliderAttach& a = c.attach;
    if (a.region != ColliderAttach::Region::None && a.region != ColliderAttach::Region::Listed)
        return Status::failure("collider " + std::to_string(index + 1) + " holds the particles of its region");
    for (int p : particles)
        if (p < 0 || p >= model_.num_particles())
            return Status::failure("particle " + std::to_string(p) + " is not one of the cloth's");
    if (a.region == ColliderAttach::Region::Listed && a.local.empty()) {  // a file's list: where they start
        for (const ColliderAttachment& h : collider_attachments({c}, model_.start_positions()))
            a.local.push_back(h.local);
    }
    a.region = ColliderAttach::Region::Listed;
    // Their places in the collider's frame where it is now (a carry: where this frame begins).
    const ColliderItem it = posed_item(c, collider_pose(c, time()));
    const std::vector<Vec3> x = positions();
    for (int p : particles) {
        const auto at = std::lower_bound(a.particles.begin(), a.particles.end(), p);
        if (at != a.particles.end() && *at == p) continue;  // held already
        const Vec3 d = x[static_cast<size_t>(p)] - it.center;
        a.local.insert(a.local.begin() + (at - a.particles.begin()), Vec3{dot(d, it.u), dot(d, it.v), dot(d, it.w)});
        a.particles.insert(at, p);
    }
    Status s = set_params(next);
    if (s.ok()) set_pinned(particles, true);  // no mass of their own while held
    return s;
}

bool Simulation::move_collider(int index, Vec3 center) {
    if (index < 0 || index >= static_cast<int>(params_.colliders.size()) || !in_scene(center)) return false;
    const Collider& c = params_.colliders[static_cast<size_t>(index)];
    if (c.motion.kind != MotionKind::None || !holds_by_places(c.attach)) return false;
    for (ColliderCarry& m : carries_)
        if (m.index == index) {
            m.goal = center;
            return true;
        }
    ColliderCarry m;
    m.index = index;
    m.goal = center;
    carries_.push_back(m);
    return true;
}

Vec3 Simulation::collider_goal(int index) const {
    for (const ColliderCarry& m : carries_)
        if (m.index == index) return m.goal;
    if (index < 0 || index >= static_cast<int>(params_.colliders.size())) return Vec3{};
    return collider_center(params_.colliders[static_cast<size_t>(index)]);
}

bool Simulation::begin_carry(double t0) {
    if (carries_.empty()) {
        if (solver_carrying_) solver_->set_params(params_);  // the last carry has arrived: at rest there
        solver_carrying_ = false;
        return false;
    }
    // The frame's end as the colliders' substeps reach it (ColliderFrames::fill).
    const int n = params_.substeps;
    const double t1 = t0 + n * (static_cast<double>(params_.frame_dt) / n);
    const float k0 = at_or_after(t0), k1 = at_or_before(t1);
    const float reach = kMaxColliderDragSpeed * params_.frame_dt;
    SimParams carried = params_;
    for (ColliderCarry& m : carries_) {
        Collider& c = carried.colliders[static_cast<size_t>(m.index)];
        const Vec3 from = collider_center(c);
        Vec3 d = m.goal - from;
        const float len = length(d);
        m.arrives = len <= reach;
        if (!m.arrives) d = d * (reach / len);
        m.next = from + d;
        if (!(k1 > k0)) continue;  // a clock too far on to key one frame in floats: placed at its end
        c.motion.kind = MotionKind::Keyframes;
        c.motion.keys = {key_of(c, k0, from), key_of(c, k1, m.next)};
    }
    solver_->set_params(carried);
    solver_carrying_ = true;
    return true;
}

void Simulation::end_carry() {
    std::vector<ColliderCarry> left;
    for (const ColliderCarry& m : carries_) {
        Collider& c = params_.colliders[static_cast<size_t>(m.index)];
        shift(c, m.next - collider_center(c));
        if (!m.arrives) left.push_back(m);
    }
    carries_.swap(left);
}

}  // namespace drape
