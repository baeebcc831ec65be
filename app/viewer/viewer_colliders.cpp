// The Contacts tab's collider actions, applied while the solver is idle: a new collider under the
// cloth, and a collider moved by its position field.
#include "drape/collider_motion.h"
#include "drape/scene.h"
#include "viewer/viewer_app_impl.h"

namespace drape {

void ViewerApp::Impl::apply_collider(const Action& a) {
    if (a.kind == Action::Kind::AddCollider) {
        // Under the cloth's centre as it is now: the panels must not read the positions while
        // the worker steps, so the action comes placed at the origin and is moved here.
        Box cloth;
        for (const Vec3& p : sim->positions()) cloth.add(p);
        const Vec3 mid = cloth.empty() ? Vec3{} : (cloth.lo + cloth.hi) * 0.5f;
        SimParams with = sim->params();
        with.colliders.push_back(translated(a.collider, Vec3{mid.x, 0.0f, mid.z}));
        Status s = set_params(with);
        stats.error = s.ok() ? "" : s.error;
        ui.collider_chosen = -1;  // the Contacts tab shows the new one's size and turn
        return;
    }
    // Running: carried there at a bounded speed, so friction takes the cloth resting on it along
    // and a jerk of the mouse cannot throw it (Simulation::move_collider). Paused, or a collider
    // it does not carry (one that moves by itself or holds particles): placed there at once, as
    // a collider put into a resting cloth lifts it out at a bounded speed (collide_particle).
    const std::vector<Collider>& list = sim->params().colliders;
    if (a.index < 0 || a.index >= static_cast<int>(list.size())) return;
    if (!ui.paused && sim->move_collider(a.index, a.point)) return;
    SimParams p = sim->params();
    Collider& c = p.colliders[static_cast<size_t>(a.index)];
    c = translated(c, a.point - collider_center(c));
    Status s = set_params(p);
    if (!s.ok()) stats.error = s.error;
}

}  // namespace drape
