// The Contacts tab's collider actions, applied while the solver is idle: a new collider under the
// cloth, and a collider moved by its position field.
#include "drape/collider_motion.h"
#include "drape/pick.h"
#include "drape/scene.h"
#include "viewer/viewer_app_impl.h"

namespace drape {

int ViewerApp::Impl::chosen_collider() const {
    const int n = static_cast<int>(sim->params().colliders.size());
    return ui.collider_chosen >= 0 && ui.collider_chosen < n ? ui.collider_chosen : n - 1;
}

void ViewerApp::Impl::attach_picked(const Ray& ray) {
    const int k = chosen_collider();
    if (k < 0) {
        stats.error = "Alt+click attaches a particle to a collider: add one first (Contacts tab)";
        return;
    }
    const PickHit hit = pick(sim->model().triangles, sim->positions(), ray);
    if (hit.particle < 0) return;
    Status s = sim->attach_particles(k, {hit.particle});
    stats.error = s.ok() ? "" : s.error;
    refresh_pins();  // held particles are drawn as pins
}

// Touching: within the contact thickness and a particle's radius of the surface, where a cloth
// resting on it or wrapped round it lies.
void ViewerApp::Impl::attach_touching(int index) {
    const std::vector<Collider>& list = sim->params().colliders;
    if (index < 0 || index >= static_cast<int>(list.size())) return;
    const Collider c = collider_at(list[static_cast<size_t>(index)], sim->time());
    const float reach = sim->params().thickness +
                        effective_collision_radius(sim->model(), sim->params().collision_radius);
    const std::vector<Vec3> x = sim->positions();
    std::vector<int> touching;
    for (size_t i = 0; i < x.size(); ++i)
        if (collider_distance(c, x[i]) <= reach) touching.push_back(static_cast<int>(i));
    if (touching.empty()) {
        stats.error = "no particle touches that collider";
        return;
    }
    Status s = sim->attach_particles(index, touching);
    stats.error = s.ok() ? "" : s.error;
    refresh_pins();
}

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
    if (a.kind == Action::Kind::AttachTouching) {
        attach_touching(a.index);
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
