#include "viewer/viewer_app.h"

#include <imgui.h>
#include <imgui_internal.h>  // ClosePopupToLevel, ClearActiveID: what Esc does to an open list or field

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>

#include "drape/assets.h"
#include "drape/mesh.h"
#include "drape/metrics.h"
#include "drape/scene_file.h"
#include "viewer/viewer_app_impl.h"

namespace drape {

namespace {
// Solver work per batch: at least this (keeps the UI >= 30 fps), or most of a drawn frame when
// drawing is slower (the worker runs beside the drawing, so a batch as long as a drawn frame
// delays nothing: with 25 ms alone, 16 drawn frames/s capped a 2 ms/frame solver at 48 frames/s).
constexpr double kBatchBudgetMs = 25.0;
constexpr double kBatchShareOfDrawnFrame = 0.8;
// Beyond this much simulated time owed, it is dropped, not caught up: a stall never makes the
// cloth race. In seconds, not frames: 3 frames once capped a 16 fps window below real time.
constexpr double kMaxOwedSeconds = 0.25;
constexpr double kStretchEverySec = 0.25;  // stretch error costs a pass over all constraints

double ema(double old, double value) { return old <= 0.0 ? value : old * 0.9 + value * 0.1; }

}  // namespace

void ViewerApp::Impl::list_meshes() {
    const std::string assets = find_asset_dir();
    ui.scenes = assets.empty() ? std::vector<std::string>() : list_scene_files(assets + "/scenes");
    if (!ui.scenes.empty()) ui.scene_choice = 0;
    ui.meshes = assets.empty() ? std::vector<std::string>() : list_mesh_files(assets + "/meshes");
    ui.collider_files = assets.empty() ? std::vector<std::string>() : list_mesh_files(assets + "/colliders");
    ui.presets = make_presets(ui.scenes);
    if (!ui.meshes.empty()) ui.mesh_choice = 0;
    std::error_code ec;
    for (size_t i = 0; i < ui.meshes.size(); ++i)  // the running mesh, if it is one of them
        if (!ui.scene.mesh_path.empty() && std::filesystem::equivalent(ui.meshes[i], ui.scene.mesh_path, ec))
            ui.mesh_choice = static_cast<int>(i);
}

ViewerApp::ViewerApp(Platform& platform, std::unique_ptr<Simulation> sim, ViewerConfig config)
    : impl_(new Impl(platform, std::move(sim), std::move(config))) {}

ViewerApp::~ViewerApp() {
    Impl& m = *impl_;
    m.runner.reset();  // joins the worker before anything it uses goes away
    m.renderer.shutdown();
    if (m.platform_imgui) m.platform.shutdown_imgui();
    if (m.imgui_context) ImGui::DestroyContext();
}

Status ViewerApp::simulate(int frames) {
    Impl& m = *impl_;
    if (!m.config.lockstep || !m.runner) return Status::failure("internal: simulate() needs a started lockstep viewer");
    if (frames < 1) return Status::success();
    m.runner->start(*m.sim, frames, 1e30, m.replay);  // lockstep: runs before returning
    m.take_batch();
    return m.error.empty() ? Status::success() : Status::failure(m.error);
}

Simulation& ViewerApp::simulation() {
    if (impl_->runner) impl_->runner->wait();
    return *impl_->sim;
}
std::unique_ptr<Simulation> ViewerApp::take_simulation() {
    if (impl_->runner) impl_->runner->wait();
    return std::move(impl_->sim);
}
UiState& ViewerApp::ui() { return impl_->ui; }
const Stats& ViewerApp::stats() const { return impl_->stats; }
const Panels& ViewerApp::panels() const { return impl_->panels; }
const std::string& ViewerApp::error() const { return impl_->error; }

Status ViewerApp::init() {
    Impl& m = *impl_;
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    m.imgui_context = true;
    ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini written into the working directory
    ImGui::StyleColorsDark();
    ImGui::GetStyle().WindowRounding = 4.0f;
    if (!m.platform.init_imgui()) return Status::failure("the ImGui platform backend failed to initialise");
    m.platform_imgui = true;
    Status s = m.renderer.init(m.platform.gl_loader());
    if (!s.ok()) return s;
    m.runner = std::make_unique<SimRunner>(!m.config.lockstep);

    m.ui.backends = available_backends();
    m.ui.scene = m.config.scene;
    m.ui.next_grid = m.config.scene.grid;
    m.ui.show_panels = m.config.show_ui;
    m.list_meshes();

    m.stats.backend_note = m.config.backend_note;
    m.stats.lockstep = m.config.lockstep;
    m.stats.headless = m.config.reproducible;
    m.stats.frame = m.sim->frame();  // the caller may hand over a simulation that already ran
    m.stats.gl_version = m.config.reproducible ? "3.3 core or later" : m.renderer.gl_version();
    m.refresh_backend();
    m.on_new_cloth();
    m.last_time = m.platform.time();
    m.window_start = m.last_time;
    m.upload_vertices(m.last_time);
    m.update_title();
    // ImGui hides auto-sized windows on their first frame while it measures them: one unseen
    // frame here, so even `--frames 1` shows the panels. Its actions are dropped.
    m.renderer.new_imgui_frame();
    m.platform.new_imgui_frame();
    ImGui::NewFrame();
    m.panels.draw(*m.sim, m.stats, m.ui);
    ImGui::EndFrame();
    return Status::success();
}

bool ViewerApp::frame(Image* capture) {
    Impl& m = *impl_;
    if (!m.platform.poll()) return false;
    const InputState& in = m.platform.input();
    const double now = m.platform.time();
    const double dt = std::clamp(now - m.last_time, 0.0, 0.25);
    m.last_time = now;

    m.begin_ui(in);
    m.update_rates(now, dt);
    if (!m.runner->busy()) m.advance(in, now);
    m.prev_input = in;
    m.draw(in, capture);
    m.platform.present();
    return !m.quit;
}

void ViewerApp::Impl::begin_ui(const InputState& in) {
    renderer.new_imgui_frame();
    platform.new_imgui_frame();
    ImGui::NewFrame();
    const ImGuiIO& io = ImGui::GetIO();
    ui.view.camera.floor_y = sim->params().ground ? 0.0f : kNoFloor;  // never under the ground plane
    handle_pointer(in, io.WantCaptureMouse);
    handle_keys(in, io.WantCaptureKeyboard);
    std::vector<Action> acts = panels.draw(*sim, stats, ui);
    actions.insert(actions.end(), acts.begin(), acts.end());
}

void ViewerApp::Impl::update_rates(double now, double dt) {
    if (dt > 0.0) {
        // Averaged over frame times, not rates: one slow frame among fast ones must show.
        stats.frame_ms = ema(stats.frame_ms, dt * 1000.0);
        stats.fps = 1000.0 / stats.frame_ms;
    }
    push_history(stats.fps_history, static_cast<float>(stats.fps));
    const double frame_dt = sim->params().frame_dt;
    if (!ui.paused || ui.playing_back)
        owed_frames = std::min(owed_frames + dt / frame_dt, std::max(1.0, kMaxOwedSeconds / frame_dt));
    if (now - window_start >= 0.5) {
        stats.sim_fps = static_cast<double>(window_frames) / (now - window_start);
        stats.slower_than_real_time = !ui.paused && !config.lockstep && stats.sim_fps < 0.9 / frame_dt;
        // The solver is the limit when its own time per frame leaves no room for real time;
        // otherwise drawing (or the machine's load) holds it back.
        stats.solver_limited = stats.sim_ms > 0.9 * frame_dt * 1000.0;
        window_start = now;
        window_frames = 0;
    }
}

void ViewerApp::Impl::advance(const InputState& in, double now) {
    take_batch();
    apply_pointer(in);
    apply_actions();
    if (ui.playing_back) play_back();
    if (config.lockstep) {
        start_batch();
        take_batch();
        upload_vertices(now);
    } else {
        upload_vertices(now);
        start_batch();
    }
}

void ViewerApp::Impl::draw(const InputState& in, Image* capture) {
    const bool visible = in.fb_w > 0 && in.fb_h > 0;  // a minimised window has no pixels
    if (visible) renderer.draw(*sim, ui.view, in.fb_w, in.fb_h);
    ImGui::Render();
    if (visible) renderer.draw_imgui();
    if (capture) *capture = renderer.read_pixels(in.fb_w, in.fb_h);
}

void ViewerApp::Impl::handle_pointer(const InputState& in, bool imgui_mouse) {
    Camera& cam = ui.view.camera;
    const float dx = in.mouse_x - prev_input.mouse_x, dy = in.mouse_y - prev_input.mouse_y;
    const bool left = in.mouse_down[kMouseLeft], was_left = prev_input.mouse_down[kMouseLeft];
    const bool moved = dx != 0.0f || dy != 0.0f;
    auto ray = [&] { return cam.ray(in.mouse_x, in.mouse_y, in.window_w, in.window_h); };
    if (left && !was_left) {
        if (!imgui_mouse && in.alt) {  // the particle to the chosen collider (viewer_colliders.cpp)
            pointer.attach = true;
            pointer.attach_ray = ray();
        } else if (!imgui_mouse && in.ctrl) {  // a pin toggle, unless it moves: then a drag
            ctrl_press = true;
            ctrl_press_ray = ray();
        } else if (!imgui_mouse) {
            left_grabbing = true;
            pointer.grab = true;
            pointer.grab_ray = ray();
        }
    } else if (left && was_left) {
        if (ctrl_press && !left_grabbing && moved) {  // the Ctrl press starts dragging
            left_grabbing = true;
            pointer.grab = true;
            pointer.grab_ray = ctrl_press_ray;
        }
        if (left_grabbing && moved) {
            pointer.drag = true;
            pointer.drag_ray = ray();
        } else if (left_orbiting) {
            cam.orbit(dx, dy);
        }
    } else if (!left && was_left) {
        if (left_grabbing) {
            pointer.release = true;
            pointer.pin_on_release = in.ctrl;
        } else if (ctrl_press) {
            pointer.toggle_pin = true;
            pointer.pin_ray = ctrl_press_ray;
        }
        left_grabbing = left_orbiting = ctrl_press = false;
    }
    const bool right = in.mouse_down[kMouseRight], middle = in.mouse_down[kMouseMiddle];
    if (right && !prev_input.mouse_down[kMouseRight]) right_active = !imgui_mouse;
    if (!right) right_active = false;
    if (right_active) cam.orbit(dx, dy);
    if (middle && !prev_input.mouse_down[kMouseMiddle]) middle_active = !imgui_mouse;
    if (!middle) middle_active = false;
    if (middle_active) cam.pan(dx, dy, in.window_h);
    if (in.wheel != 0.0f && !imgui_mouse) cam.zoom(in.wheel);
}

void ViewerApp::Impl::escape() {
    if (ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopup)) {  // a list, or the quit dialog: it closes
        ImGui::ClosePopupToLevel(0, true);
    } else if (ImGui::IsAnyItemActive()) {  // a field being typed into or a slider held: let go
        ImGui::ClearActiveID();
    } else if (ui.show_help) {
        ui.show_help = false;
    } else if (replay.size() > 1 && !timeline_exported) {  // frames that would be lost: ask
        ui.ask_quit = true;
    } else {
        quit = true;
    }
}

void ViewerApp::Impl::handle_keys(const InputState& in, bool imgui_keyboard) {
    for (char k : in.keys_pressed) {
        // Esc and Enter reach the viewer even while ImGui holds the keyboard (a field, a modal).
        if (k == kKeyEscape) escape();
        if (k == kKeyEnter && ui.quit_dialog_open) quit = true;
        if (imgui_keyboard) continue;  // typing into a panel field
        Action a;
        switch (k) {
            case 'p': a.kind = Action::Kind::TogglePause; break;
            case 'r': a.kind = Action::Kind::Reset; break;
            case ' ': a.kind = Action::Kind::Step; break;
            case 'f': a.kind = Action::Kind::Frame; break;
            case 'w': ui.view.wireframe = !ui.view.wireframe; continue;
            case 's': ui.view.strain_view = !ui.view.strain_view; continue;
            case kKeyTab: ui.show_panels = !ui.show_panels; continue;
            case kKeyF1:
            case '?': ui.show_help = !ui.show_help; continue;
            default: {
                bool bound = false;  // a mode's key (panels.h mode_key)?
                for (SolveMode m : solve_modes())
                    if (mode_key(m) == k) {
                        a.kind = Action::Kind::SetMode;
                        a.mode = m;
                        bound = true;
                    }
                if (!bound) continue;
            }
        }
        actions.push_back(a);
    }
}

void ViewerApp::Impl::follow_topology() {
    if (sim->topology_version() == cloth_topology) return;
    cloth_topology = sim->topology_version();
    renderer.set_cloth(sim->model(), sim->plan());
    for (int t = 0; t < kNumConstraintTypes; ++t)
        stats.type_counts[t] = sim->model().count(static_cast<ConstraintType>(t));
    replay.clear();
    replay.record(sim->frame(), sim->state());
    update_replay_stats();
}

void ViewerApp::Impl::upload_vertices(double now) {
    follow_topology();  // before the vertices: the buffer holds as many as the cloth has
    const auto t0 = std::chrono::steady_clock::now();
    const bool device = renderer.upload_from_solver(sim->solver());
    if (!device) {
        sim->solver().get_positions(host_x);
        sim->solver().get_normals(host_n);
        renderer.upload_vertices(host_x, host_n);
    }
    if (!config.reproducible)
        stats.upload_ms =
            ema(stats.upload_ms, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    stats.vertex_path = renderer.vertex_path();
    stats.draw_stride = renderer.draw_stride();
    if (config.lockstep || last_stretch_time < 0.0 || now - last_stretch_time >= kStretchEverySec) {
        if (device) host_x = sim->positions();
        stats.stretch = stretch_error(sim->model(), host_x);
        push_history(stats.stretch_history, static_cast<float>(stats.stretch.mean));
        last_stretch_time = now;
    }
}

void ViewerApp::Impl::take_batch() {
    BatchResult r = runner->take();
    if (!r.fresh) return;
    if (sim->tear_pending()) {  // here, with the worker idle, so the panels never see it change
        Status torn = sim->apply_tear();
        if (!torn.ok() && r.error.empty()) r.error = torn.error;
    }
    owed_frames = std::max(0.0, owed_frames - r.frames);
    window_frames += r.frames;
    if (r.frames > 0) timeline_exported = false;
    if (r.frames > 0 && !config.reproducible) {  // wall-clock values: not in reproducible shots
        stats.sim_ms = ema(stats.sim_ms, r.wall_ms / r.frames);
        stats.record_ms = ema(stats.record_ms, r.record_ms / r.frames);
        stats.stages = r.stages;
        push_history(stats.sim_ms_history, static_cast<float>(r.wall_ms / r.frames));
    }
    if (!r.error.empty()) {
        stats.error = r.error + " (paused; press r to reset)";
        if (error.empty()) error = r.error;
        ui.paused = true;
    }
    stats.frame = sim->frame();
    update_replay_stats();
}

void ViewerApp::Impl::start_batch() {
    int frames = 0;
    if (ui.paused) {
        if (step_requests > 0) {
            frames = 1;
            --step_requests;
        }
    } else if (config.lockstep) {
        frames = 1;
    } else {
        frames = static_cast<int>(std::floor(owed_frames));
    }
    if (frames < 1) return;
    const double budget = std::max(kBatchBudgetMs, kBatchShareOfDrawnFrame * stats.frame_ms);
    runner->start(*sim, frames, config.lockstep ? 1e30 : budget, replay);
}

}  // namespace drape
