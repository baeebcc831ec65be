#include "common/collider_frames.h"

namespace drape {

namespace {

Vec3 rounded(const double v[3]) {
    return Vec3{static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2])};
}

Vec3 column(const RigidPose& p, int j) { return Vec3{static_cast<float>(p.r[0][j]), static_cast<float>(p.r[1][j]),
                                                     static_cast<float>(p.r[2][j])}; }

// p.r v (+ p.center when `point`), in double, of a float vector.
void transform(const RigidPose& p, Vec3 v, bool point, double out[3]) {
    const double d[3] = {v.x, v.y, v.z};
    for (int i = 0; i < 3; ++i)
        out[i] = (point ? p.center[i] : 0.0) + p.r[i][0] * d[0] + p.r[i][1] * d[1] + p.r[i][2] * d[2];
}

}  // namespace

ColliderItem posed_item(const Collider& c, const RigidPose& p) {
    ColliderItem it = make_collider_item(c);
    it.u = column(p, 0);
    it.v = column(p, 1);
    it.w = column(p, 2);
    if (c.type != ColliderType::Capsule) {
        it.center = rounded(p.center);
        return it;
    }
    // A capsule's rest frame is the world's, centred at mid a-b: its ends turn about it.
    const Vec3 mid = collider_center(c);
    double a[3], ab[3];
    transform(p, c.a - mid, true, a);
    transform(p, c.b - c.a, false, ab);
    it.center = rounded(a);
    it.ab = rounded(ab);
    const float ab2 = dot(it.ab, it.ab);
    it.inv_ab2 = ab2 > 0.0f ? 1.0f / ab2 : 0.0f;
    return it;
}

void ColliderFrames::set(const std::vector<Collider>& colliders, const ColliderSet& set, int substeps,
                         double frame_dt) {
    colliders_ = colliders;
    still_ = set.items;
    count_ = static_cast<int>(set.items.size());
    substeps_ = substeps;
    dt_ = frame_dt / substeps;
    moving_ = any_motion(colliders);
    frame_.assign(moving_ ? static_cast<size_t>(substeps) * count_ : 0, ColliderItem{});
    poses_.resize(static_cast<size_t>(substeps) + 1);
}

void ColliderFrames::fill(double t0) {
    if (!moving_) return;
    for (int k = 0; k < count_; ++k) {
        const Collider& c = colliders_[static_cast<size_t>(k)];
        if (c.motion.kind == MotionKind::None) {
            for (int s = 0; s < substeps_; ++s) frame_[static_cast<size_t>(s) * count_ + k] = still_[k];
            continue;
        }
        for (int s = 0; s <= substeps_; ++s) poses_[s] = collider_pose(c, t0 + s * dt_);
        ColliderItem start = posed_item(c, poses_[0]);
        for (int s = 0; s < substeps_; ++s) {
            ColliderItem it = posed_item(c, poses_[s + 1]);
            it.sdf_offset = still_[k].sdf_offset;
            it.moving = 1;
            it.center0 = start.center;
            it.u0 = start.u;
            it.v0 = start.v;
            it.w0 = start.w;
            start = it;
            frame_[static_cast<size_t>(s) * count_ + k] = it;
        }
    }
}

}  // namespace drape
