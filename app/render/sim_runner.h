// Runs batches of simulation frames, on a worker thread (the window: a slow solver never
// freezes the UI) or inline (lockstep: tests and screenshots).
#pragma once

#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>

#include "drape/simulation.h"

namespace drape {

/// What one finished batch did.
struct BatchResult {
    int frames = 0;         ///< frames simulated
    double wall_ms = 0.0;   ///< wall time of the batch
    StageTimes stages;      ///< per-frame averages of the solver's stage times
    std::string error;      ///< step failure (non-finite state), "" when fine
    bool fresh = false;     ///< not yet taken
};

/// One worker (or none) stepping one Simulation at a time.
class SimRunner {
public:
    /// `threaded` false: start() runs the batch before returning.
    explicit SimRunner(bool threaded);
    ~SimRunner();
    SimRunner(const SimRunner&) = delete;
    SimRunner& operator=(const SimRunner&) = delete;

    /// True while a batch runs (the Simulation must not be touched then).
    bool busy() const;
    /// Steps `sim` up to `max_frames` frames, stopping after the first frame that ends past
    /// `budget_ms` of work (at least one frame). Must be idle.
    void start(Simulation& sim, int max_frames, double budget_ms);
    /// Blocks until idle.
    void wait();
    /// The last finished batch (fresh = false afterwards). Only while idle.
    BatchResult take();

private:
    void run_batch();
    void loop();

    bool threaded_;
    mutable std::mutex mutex_;
    std::condition_variable cv_;
    bool busy_ = false;
    bool quit_ = false;
    Simulation* sim_ = nullptr;
    int max_frames_ = 0;
    double budget_ms_ = 0.0;
    BatchResult result_;
    std::thread worker_;
};

}  // namespace drape
