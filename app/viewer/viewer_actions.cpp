// Applying what the panels, keys and mouse asked for. Runs only while the solver is idle.
#include <algorithm>
#include <cmath>

#include "drape/pick.h"
#include "drape/scene.h"
#include "viewer/viewer_app_impl.h"

namespace drape {

void ViewerApp::Impl::apply_pointer(const InputState& in) {
    if (pointer.grab) {
        pointer.grab = false;
        const std::vector<Vec3> x = sim->positions();
        const PickHit hit = pick(sim->model().triangles, x, pointer.grab_ray);
        if (sim->grab(pointer.grab_ray)) {
            grab_t = hit.t;
            ui.view.marked = sim->grabbed();
            ui.view.marked_at = ray_point(pointer.grab_ray, grab_t);
        } else {
            left_grabbing = false;
            // A left drag that misses the cloth orbits, unless Shift asked for a grab only.
            left_orbiting = in.mouse_down[kMouseLeft] && !in.shift;
        }
    }
    if (pointer.drag) {
        pointer.drag = false;
        if (sim->grabbed() >= 0) {
            sim->drag(pointer.drag_ray);
            ui.view.marked_at = ray_point(pointer.drag_ray, grab_t);
        }
    }
    if (pointer.release) {
        pointer.release = false;
        sim->release();
        ui.view.marked = -1;
    }
}

void ViewerApp::Impl::apply_actions() {
    std::vector<Action> todo;
    todo.swap(actions);
    for (const Action& a : todo) apply(a);
}

void ViewerApp::Impl::apply(const Action& a) {
    switch (a.kind) {
        case Action::Kind::TogglePause:
            ui.paused = !ui.paused;
            break;
        case Action::Kind::Step:
            if (ui.paused) ++step_requests;
            break;
        case Action::Kind::Reset:
            sim->reset();
            ui.view.marked = -1;
            left_grabbing = false;
            owed_frames = 0.0;
            stats.error.clear();
            stats.frame = 0;
            break;
        case Action::Kind::SetMode:
            if (sim->mode() != a.mode) {
                sim->set_mode(a.mode);
                renderer.set_cloth(sim->model(), sim->plan());
            }
            break;
        case Action::Kind::SetHybrid:
            sim->set_hybrid_fraction(a.fraction);
            renderer.set_cloth(sim->model(), sim->plan());
            break;
        case Action::Kind::SetBackend: {
            if (a.backend == sim->solver().info().name) break;
            Status s = sim->set_backend(a.backend, config.scene.solve.options);
            if (!s.ok()) {
                stats.error = "backend " + a.backend + ": " + s.error;
            } else {
                stats.backend_note = "chosen in the Solver panel";
                stats.error.clear();
            }
            refresh_backend();
            renderer.set_cloth(sim->model(), sim->plan());  // the interop buffer re-registers
            break;
        }
        case Action::Kind::SetParams: {
            Status s = sim->set_params(a.params);
            if (!s.ok()) stats.error = s.error;
            break;
        }
        case Action::Kind::Rebuild: {
            Status s = rebuild(a.scene);
            if (!s.ok()) stats.error = s.error;
            break;
        }
    }
    update_title();
}

Status ViewerApp::Impl::rebuild(const SceneDesc& scene) {
    // The new cloth runs with the running parameters, mode and backend.
    SceneDesc next_scene = scene;
    next_scene.params = sim->params();
    next_scene.solve.mode = sim->mode();
    next_scene.solve.hybrid_fraction = sim->hybrid_fraction();
    next_scene.solve.backend = sim->solver().info().name;
    next_scene.solve.options = config.scene.solve.options;
    std::vector<std::string> warnings;
    Result<ClothModel> cloth = build_cloth(next_scene, &warnings);
    if (!cloth) return Status::failure(cloth.error());
    auto next = create_simulation(next_scene, cloth.take());
    if (!next) return Status::failure(next.error());
    sim = next.take();
    ui.scene = next_scene;
    ui.view.marked = -1;
    left_grabbing = false;
    owed_frames = 0.0;
    stats.error = warnings.empty() ? "" : "mesh: " + warnings.front();
    stats.frame = 0;
    refresh_backend();
    on_new_cloth();
    ui.view.camera = ui.view.home;
    upload_vertices(last_time);
    return Status::success();
}

void ViewerApp::Impl::on_new_cloth() {
    renderer.set_cloth(sim->model(), sim->plan());
    for (int t = 0; t < kNumConstraintTypes; ++t)  // counted once: a pass over all constraints
        stats.type_counts[t] = sim->model().count(static_cast<ConstraintType>(t));
    float extent = 0.0f;
    for (const Vec3& p : sim->model().positions)
        extent = std::max({extent, std::fabs(p.x), std::fabs(p.z)});
    const SimParams& prm = sim->params();
    if (prm.sphere) extent = std::max(extent, prm.sphere_radius);
    Camera home;
    // Looking at the space between the ground and the sphere, from far enough that the
    // cloth's half-width, the sphere and the ground under it fit the field of view.
    home.target = Vec3{0.0f, prm.sphere ? std::max(0.3f, prm.sphere_center.y - 0.5f) : 0.5f, 0.0f};
    home.distance = std::max(3.8f, 2.6f * extent + 1.2f);
    home.pitch = 0.45f;  // from above the cloth's start height: never edge-on at frame 0
    ui.view.home = home;
}

void ViewerApp::Impl::refresh_backend() {
    stats.backend = sim->solver().info();
    if (config.reproducible) {  // goldens must not name this machine's CPU or GPU
        stats.backend.device = "this machine";
        stats.backend.threads = 0;
    }
}

void ViewerApp::Impl::update_title() {
    std::string t = "drape - " + sim->model().name + " - " + std::string(to_string(sim->mode())) + " - " +
                    stats.backend.name;
    if (!stats.backend_note.empty()) t += " (" + stats.backend_note + ")";
    platform.set_title(t);
}

}  // namespace drape
