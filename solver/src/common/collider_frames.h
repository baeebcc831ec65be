// The colliders of one frame as the backends read them: for a scene with moving colliders,
// one ColliderItem per collider per substep (the pose at the substep's end, and at its start
// for the friction and the depth at the start, collide_particle), computed on the host from
// collider_pose (drape/collider_motion.h) and handed to every backend, so each sees the same
// bits; and the particles the colliders hold (attached_position places them).
#pragma once

#include <vector>

#include "common/collider_math.h"
#include "drape/collider_motion.h"

namespace drape {

/// The item of `c` at pose `p`: `center` (a capsule's end a) and the axes moved there, a
/// capsule's segment turned; SDF offset 0, not moving (no start pose).
ColliderItem posed_item(const Collider& c, const RigidPose& p);

/// Per-substep collider items of the frame being stepped.
class ColliderFrames {
public:
    /// Takes the colliders and their items (make_collider_set: SDF offsets) and the substeps.
    void set(const std::vector<Collider>& colliders, const ColliderSet& set, int substeps, double frame_dt);
    /// True when some collider moves: then fill() before each frame and items(s) per substep.
    bool moving() const { return moving_; }
    /// The items of the frame that starts at time t0 (s): substep s spans
    /// [t0 + s dt, t0 + (s + 1) dt]. Does nothing unless moving().
    void fill(double t0);
    /// Substep s's items (moving), else the still items; count() of them.
    const ColliderItem* items(int s) const {
        return moving_ ? frame_.data() + static_cast<size_t>(s) * count_ : still_.data();
    }
    /// Every substep's items of the frame, substep by substep (moving; for an upload).
    const std::vector<ColliderItem>& frame_items() const { return frame_; }
    /// Colliders.
    int count() const { return count_; }

private:
    std::vector<Collider> colliders_;
    std::vector<ColliderItem> still_;  // the set's items
    std::vector<ColliderItem> frame_;  // substeps x count
    std::vector<RigidPose> poses_;     // scratch: substeps + 1 poses of one collider
    int substeps_ = 0;
    double dt_ = 0.0;
    int count_ = 0;
    bool moving_ = false;
};

/// Where an attached particle goes at substep s: its local point at that substep's items.
inline Vec3 attachment_at(const ColliderFrames& f, int s, const ColliderAttachment& a) {
    return attached_position(f.items(s)[a.collider], a.local);
}

}  // namespace drape
