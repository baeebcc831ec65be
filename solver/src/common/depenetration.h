// How fast a collider may push a particle out of a penetration it already had when the substep
// began (written once for every backend; CUDA compiles it as __host__ __device__). The velocity
// is (x - p) / dt, so a deep penetration resolved in one substep (a collider placed into a
// resting cloth) turns into a throw. A contact
// made during the substep is resolved fully, as before; one that already was deeper than a
// lift at the substep's start loses one lift of depth per substep, so the particle leaves it at
// no more than kMaxDepenetrationSpeed (as PhysX's maximum depenetration velocity bounds a
// body's). Positions that were just resolved start the next substep at (or rounding-close to)
// the surface, so ordinary contacts never meet the bound.
#pragma once

#include "drape/math.h"
#include "drape/tunables.h"

namespace drape {

/// The lift (m per substep) for a frame of `frame_dt` seconds in `substeps` substeps.
inline float contact_lift(float frame_dt, int substeps) {
    return kMaxDepenetrationSpeed * (frame_dt / static_cast<float>(substeps));
}

/// Depth a contact leaves in place this substep when its penetration at the substep's start
/// was `start_depth` (m): all of it less one lift, or nothing when it was at most one lift.
DRAPE_HD float allowed_depth(float start_depth, float lift) {
    return start_depth > lift ? start_depth - lift : 0.0f;
}

}  // namespace drape
