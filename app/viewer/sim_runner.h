// Runs batches of simulation frames, on a worker thread (the window: a slow solver never
// freezes the UI) or inline (lockstep: tests and screenshots).
#pragma once

#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>

#include "drape/simulation.h"
#include "viewer/replay.h"

namespace drape {

/// What one finished batch did.
struct BatchResult {
    int frames = 0;         ///< frames simulated
    double wall_ms = 0.0;   ///< wall time of the steps (recording them not included)
    double record_ms = 0.0; ///< wall time of recording them for the replay
    StageTimes stages;      ///< per-frame averages of the solver's stage times
    std::string error;      ///< step failure (non-finite state), "" when fine
    bool fresh = false;     ///< not yet taken
};

/// One worker (or none) stepping one Simulation at a time.
class SimRunner {
public:
    /// `threaded` false: start() runs the batch before returning.
    explicit SimRunner(bool threaded);
    /// Waits for a running batch, then joins the worker.
    ~SimRunner();
    /// Not copyable (owns GL / thread / solver state).
    SimRunner(const SimRunner&) = delete;
    /// Not copyable.
    SimRunner& operator=(const SimRunner&) = delete;

    /// True while a batch runs (the Simulation must not be touched then).
    bool busy() const;
    /// Steps `sim` up to `max_frames` frames, stopping after the first frame that ends past
    /// `budget_ms` of work (at least one frame), recording every frame into `replay`. Must be
    /// idle; neither is touched by anyone else until it is again.
    void start(Simulation& sim, int max_frames, double budget_ms, Replay& replay);
    /// Blocks until idle.
    void wait();
    /// The last finished batch (fresh = false afterwards). Only while idle.
    BatchResult take();

private:
    /// Steps the batch (on the worker, or inline).
    void run_batch();
    /// The worker: waits for start(), runs, signals idle.
    void loop();

    bool threaded_;                  ///< a worker thread exists
    mutable std::mutex mutex_;       ///< guards the fields below between threads
    std::condition_variable cv_;     ///< start / idle / quit signals
    bool busy_ = false;              ///< a batch is running
    bool quit_ = false;              ///< the worker should exit
    Simulation* sim_ = nullptr;      ///< what the batch steps
    Replay* replay_ = nullptr;       ///< where the batch records its frames
    int max_frames_ = 0;             ///< batch limit in frames
    double budget_ms_ = 0.0;         ///< batch limit in work time
    BatchResult result_;             ///< last finished batch
    std::thread worker_;             ///< the worker (threaded only)
};

}  // namespace drape
