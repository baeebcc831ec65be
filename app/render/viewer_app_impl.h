// ViewerApp's state, shared by viewer_app.cpp (frame loop, input) and viewer_actions.cpp
// (applying the panels' actions). Internal to drape_render.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "render/panels.h"
#include "render/renderer.h"
#include "render/sim_runner.h"
#include "render/viewer_app.h"

namespace drape {

/// Mouse interaction waiting for the solver to be idle (applied in this order).
struct PendingPointer {
    bool grab = false;     ///< try to grab along grab_ray
    Ray grab_ray;          ///< ray of the press
    bool drag = false;     ///< move the held particle along drag_ray (latest wins)
    Ray drag_ray;          ///< ray of the latest motion
    bool release = false;  ///< let go
};

struct ViewerApp::Impl {
    Platform& platform;
    std::unique_ptr<Simulation> sim;
    ViewerConfig config;
    Renderer renderer;
    Panels panels;
    UiState ui;
    Stats stats;
    std::unique_ptr<SimRunner> runner;
    std::string error;
    bool imgui_context = false;
    bool platform_imgui = false;
    bool renderer_ready = false;

    // Input.
    InputState prev_input;
    bool left_grabbing = false;   // left button holds (or is trying to hold) the cloth
    bool left_orbiting = false;   // left button missed the cloth: it orbits instead
    bool right_active = false;    // right drag started over the scene: orbit
    bool middle_active = false;   // middle drag started over the scene: pan
    float grab_t = 0.0f;          // depth of the held particle along the ray
    PendingPointer pointer;
    std::vector<Action> actions;

    // Pacing and stats.
    double last_time = 0.0;
    double owed_frames = 0.0;     // real-time frames not yet simulated
    int step_requests = 0;        // single steps asked for while paused
    double window_start = 0.0;    // for sim frames per wall second
    long long window_frames = 0;
    double last_stretch_time = -1.0;
    std::vector<Vec3> host_x, host_n;

    Impl(Platform& p, std::unique_ptr<Simulation> s, ViewerConfig c)
        : platform(p), sim(std::move(s)), config(std::move(c)) {}

    void handle_pointer(const InputState& in, bool imgui_mouse);
    void handle_keys(const InputState& in, bool imgui_keyboard);
    void apply_pointer();
    void apply_actions();
    void apply(const Action& a);
    Status rebuild(const SceneDesc& scene);
    void upload_vertices(double now);
    void take_batch();
    void start_batch(double dt);
    void on_new_cloth();
    void update_title();
    void refresh_backend();
};

}  // namespace drape
