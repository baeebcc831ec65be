// Applying what the panels, keys and mouse asked for. Runs only while the solver is idle.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <new>

#include "drape/collider_motion.h"
#include "drape/out_of_memory.h"
#include "drape/pick.h"
#include "drape/scene.h"
#include "drape/scene_file.h"
#include "render/collider_meshes.h"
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
            // A left drag that misses the cloth orbits, unless Shift or Ctrl asked for the cloth only.
            left_orbiting = in.mouse_down[kMouseLeft] && !in.shift && !in.ctrl;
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
        if (pointer.pin_on_release && sim->grabbed() >= 0) sim->set_pinned(sim->grabbed(), true);
        sim->release();
        ui.view.marked = -1;
        refresh_pins();
    }
    if (pointer.attach) {
        pointer.attach = false;
        attach_picked(pointer.attach_ray);
    }
    if (pointer.toggle_pin) {
        pointer.toggle_pin = false;
        const PickHit hit = pick(sim->model().triangles, sim->positions(), pointer.pin_ray);
        if (hit.particle >= 0) {
            sim->set_pinned(hit.particle, sim->inv_masses()[hit.particle] != 0.0f);
            refresh_pins();
        }
    }
}

void ViewerApp::Impl::apply_actions() {
    std::vector<Action> todo;
    todo.swap(actions);
    for (const Action& a : todo) apply(a);
}

void ViewerApp::Impl::apply(const Action& a) {
    switch (a.kind) {
        case Action::Kind::SetMode:
        case Action::Kind::SetHybrid:
        case Action::Kind::SetBackend:
        case Action::Kind::SetParams:
            apply_solver(a);
            break;
        case Action::Kind::AddCollider:
        case Action::Kind::MoveCollider:
        case Action::Kind::AttachTouching:
            apply_collider(a);  // viewer_colliders.cpp
            break;
        case Action::Kind::Rebuild:
            apply_rebuild(a);
            break;
        case Action::Kind::OpenScene:
        case Action::Kind::SaveScene:
        case Action::Kind::ExportObj:
        case Action::Kind::ExportUsd:
            apply_file(a);
            break;
        default:
            apply_control(a);
            break;
    }
    update_title();
}

void ViewerApp::Impl::apply_control(const Action& a) {
    switch (a.kind) {
        case Action::Kind::TogglePause:
            toggle_pause();
            break;
        case Action::Kind::TogglePlayback:
            toggle_playback();
            break;
        case Action::Kind::Step:
            ui.playing_back = false;
            if (ui.paused) ++step_requests;
            break;
        case Action::Kind::Reset:
            reset();
            break;
        case Action::Kind::Frame:
            frame_camera(false);
            break;
        case Action::Kind::Seek:
            ui.playing_back = false;
            seek(a.frame);
            break;
        case Action::Kind::Quit:
            quit = true;
            break;
        default:
            break;
    }
}

void ViewerApp::Impl::apply_solver(const Action& a) {
    if (a.kind == Action::Kind::SetMode) {
        if (sim->mode() == a.mode) return;
        sim->set_mode(a.mode);
        renderer.set_cloth(sim->model(), sim->plan());
    } else if (a.kind == Action::Kind::SetHybrid) {
        sim->set_hybrid_fraction(a.fraction);
        renderer.set_cloth(sim->model(), sim->plan());
    } else if (a.kind == Action::Kind::SetBackend) {
        if (a.backend == sim->solver().info().name) return;
        Status s = sim->set_backend(a.backend, config.scene.solve.options);
        if (!s.ok()) {
            stats.error = "backend " + a.backend + ": " + s.error;
        } else {
            stats.backend_note = "chosen in the Solver panel";
            stats.error.clear();
        }
        refresh_backend();
        renderer.set_cloth(sim->model(), sim->plan());  // the interop buffer re-registers
    } else if (a.kind == Action::Kind::SetParams) {
        Status s = set_params(a.params);
        if (!s.ok()) stats.error = s.error;
    }
}

void ViewerApp::Impl::apply_rebuild(const Action& a) {
    const GridSpec before = ui.scene.grid;
    Status s = rebuild(a.scene);
    if (!s.ok()) stats.error = s.error;
    const GridSpec& g = ui.scene.grid;  // a new grid (a preset's): the grid fields show it
    if (s.ok() && (g.nx != before.nx || g.ny != before.ny || g.spacing != before.spacing)) ui.next_grid = g;
}

Status ViewerApp::Impl::set_params(const SimParams& params) {
    SceneDesc with;
    with.params = params;
    Status s = load_colliders(with);  // a new or rescaled mesh is read here (its SDF takes a moment)
    return s.ok() ? sim->set_params(with.params) : s;
}

void ViewerApp::Impl::apply_file(const Action& a) {
    Status s;
    std::string done;
    if (a.kind == Action::Kind::OpenScene) {
        Result<SceneDesc> scene = load_scene_file(a.path);
        s = scene ? rebuild(scene.value(), false) : Status::failure(scene.error());
        // Save scene then writes a copy of that name into the working folder: the examples stay.
        const std::string name = std::filesystem::path(a.path).filename().string();
        if (s.ok()) {
            ui.scene_path = name;
            ui.next_grid = scene.value().grid;  // the Scene panel's grid fields show the opened one
        }
        done = "opened " + name;
    } else if (a.kind == Action::Kind::SaveScene) {
        s = save_scene_file(a.path, running_scene());
        done = "saved " + a.path;
    } else {
        ExportSpec spec;
        (a.kind == Action::Kind::ExportObj ? spec.obj_dir : spec.usd_path) = a.path;
        try {
            s = export_timeline(spec);
        } catch (const std::bad_alloc& e) {  // the timeline and the cloth stay
            s = Status::failure(out_of_memory_line(e));
        }
        done = "exported frames " + std::to_string(replay.first()) + "-" + std::to_string(replay.last()) + " to " +
               a.path + (a.kind == Action::Kind::ExportObj ? "/" : "");
    }
    if (s.ok() && (a.kind == Action::Kind::ExportObj || a.kind == Action::Kind::ExportUsd)) timeline_exported = true;
    ui.file_status = s.ok() ? done : s.error;
}

SceneDesc ViewerApp::Impl::running_scene() const {
    SceneDesc s = ui.scene;
    s.params = sim->params();
    s.solve.mode = sim->mode();
    s.solve.hybrid_fraction = sim->hybrid_fraction();
    s.solve.backend = sim->solver().info().name;
    return s;
}

Status ViewerApp::Impl::export_timeline(const ExportSpec& spec) {
    if (replay.size() == 0) return Status::failure("the timeline keeps no frames to export");
    auto exporter = FrameExporter::open(spec, sim->model(), sim->params());
    if (!exporter) return Status::failure(exporter.error());
    for (long long f = replay.first(); f <= replay.last(); ++f) {
        const ParticleState* state = replay.find(f);
        Status s = state ? exporter.value()->write(f, state->x) : Status::failure("internal: frame missing");
        if (!s.ok()) return s;
    }
    return exporter.value()->finish();
}

Status ViewerApp::Impl::rebuild(const SceneDesc& scene, bool keep_setup) {
    // The Scene panel's cloth runs with the running parameters, mode and backend.
    SceneDesc next_scene = keep_setup ? running_scene() : scene;
    if (keep_setup) {
        next_scene.grid = scene.grid;
        next_scene.mesh_path = scene.mesh_path;
        next_scene.mesh_width = scene.mesh_width;
        next_scene.pins = scene.pins;
        next_scene.pin_list = scene.pin_list;
        next_scene.fold = scene.fold;
        next_scene.copies = scene.copies;
    }
    next_scene.solve.options = config.scene.solve.options;
    std::vector<std::string> warnings;
    std::string note;
    Result<std::unique_ptr<Simulation>> next = Result<std::unique_ptr<Simulation>>::failure("");
    try {  // out of memory keeps the running cloth
        Result<ClothModel> cloth = build_cloth(next_scene, &warnings);
        if (!cloth) return Status::failure(cloth.error());
        Status read = load_colliders(next_scene, &warnings);  // a scene file's mesh colliders
        if (!read.ok()) return read;
        next = create_simulation(next_scene, cloth.take(), &note);
    } catch (const std::bad_alloc& e) {
        return Status::failure(out_of_memory_line(e));
    }
    if (!next) return Status::failure(next.error());
    if (!keep_setup) stats.backend_note = note;
    sim = next.take();
    ui.scene = next_scene;
    ui.view.marked = -1;
    left_grabbing = false;
    owed_frames = 0.0;
    stats.error = warnings.empty() ? "" : "mesh: " + warnings.front();
    stats.frame = 0;
    refresh_backend();
    on_new_cloth();
    upload_vertices(last_time);
    return Status::success();
}

void ViewerApp::Impl::on_new_cloth() {
    built_pins = ui.scene.pins;
    built_pin_list = ui.scene.pin_list;
    renderer.set_cloth(sim->model(), sim->plan());
    cloth_topology = sim->topology_version();
    for (int t = 0; t < kNumConstraintTypes; ++t)  // counted once: a pass over all constraints
        stats.type_counts[t] = sim->model().count(static_cast<ConstraintType>(t));
    Box built;
    for (const Vec3& p : sim->model().positions) built.add(p);
    stats.cloth_size = built.empty() ? Vec3{} : built.hi - built.lo;
    ui.view.pass_index = -1;
    ui.playing_back = false;
    stats.timeline_note.clear();
    replay.clear();
    replay.record(sim->frame(), sim->state());
    update_replay_stats();
    refresh_pins();
    frame_camera(true);
}

void ViewerApp::Impl::reset() {
    ui.playing_back = false;
    stats.timeline_note.clear();
    const std::vector<int> keep = pinned_particles(sim->inv_masses());
    sim->reset();
    // The pins stay as they were (made by hand or not); the model's masses come back otherwise.
    for (int i : pinned_particles(sim->model().inv_mass)) sim->set_pinned(i, false);
    for (int i : keep) sim->set_pinned(i, true);
    ui.view.marked = -1;
    left_grabbing = false;
    owed_frames = 0.0;
    stats.error.clear();
    stats.frame = 0;
    replay.clear();
    replay.record(sim->frame(), sim->state());
    update_replay_stats();
    refresh_pins();
    frame_camera(true);
}

void ViewerApp::Impl::frame_camera(bool start_view) {
    const SimParams& prm = sim->params();
    Box box;
    for (const Vec3& p : sim->positions()) box.add(p);
    if (box.empty()) return;
    if (prm.sphere) {
        const Vec3 r{prm.sphere_radius, prm.sphere_radius, prm.sphere_radius};
        box.add(prm.sphere_center - r);
        box.add(prm.sphere_center + r);
    }
    for (const Collider& c : prm.colliders) {
        // The start view holds a moving collider's whole path; `f`, where it is now.
        const Box b = start_view ? collider_path_bounds(c) : collider_bounds(collider_at(c, sim->time()));
        if (b.empty()) continue;
        box.add(b.lo);
        box.add(b.hi);
    }
    // The ground under the cloth: where it falls to, or hangs down towards.
    if (prm.ground) box.lo.y = std::min(box.lo.y, 0.0f);
    Camera& cam = ui.view.camera;
    if (start_view) {
        cam = Camera();
        cam.pitch = 0.45f;  // from above the cloth's start height: never edge-on at frame 0
    } else {
        cam.lift_to_good_pitch();  // `f` from along (or under) the ground looks from above again
    }
    cam.floor_y = prm.ground ? 0.0f : kNoFloor;
    const InputState& in = platform.input();
    const float aspect = static_cast<float>(std::max(in.window_w, 1)) / static_cast<float>(std::max(in.window_h, 1));
    cam.frame(box, aspect, free_area(in.window_w, in.window_h, ui.show_panels));
}

void ViewerApp::Impl::refresh_pins() {
    // The scene says what the viewer shows: its own pins while they are what it built, else the
    // list of pinned particles (so Save scene and `r` keep pins made by hand).
    const std::vector<int> now = pinned_particles(sim->inv_masses());
    if (now == pinned_particles(sim->model().inv_mass)) {
        ui.scene.pins = built_pins;
        ui.scene.pin_list = built_pin_list;
    } else {
        ui.scene.pins = Pins::Listed;
        ui.scene.pin_list = now;
    }
    ui.view.pins.clear();
    const std::vector<float>& w = sim->inv_masses();
    if (std::find(w.begin(), w.end(), 0.0f) == w.end()) return;
    const std::vector<Vec3> x = sim->positions();
    for (size_t i = 0; i < w.size(); ++i)
        if (w[i] == 0.0f) ui.view.pins.push_back(x[i]);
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
