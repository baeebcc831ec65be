#include "viewer/sim_runner.h"

#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <chrono>

namespace drape {

namespace {
constexpr int kWorkerNice = 4;  // CFS weight ~40% of the UI thread: it yields, without starving
}  // namespace

SimRunner::SimRunner(bool threaded) : threaded_(threaded) {
    if (threaded_) worker_ = std::thread([this] { loop(); });
}

SimRunner::~SimRunner() {
    if (!threaded_) return;
    {
        std::unique_lock<std::mutex> lock(mutex_);
        cv_.wait(lock, [this] { return !busy_; });
        quit_ = true;
    }
    cv_.notify_all();
    worker_.join();
}

bool SimRunner::busy() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return busy_;
}

void SimRunner::start(Simulation& sim, int max_frames, double budget_ms, Replay& replay) {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        sim_ = &sim;
        replay_ = &replay;
        max_frames_ = max_frames < 1 ? 1 : max_frames;
        budget_ms_ = budget_ms;
        busy_ = true;
    }
    if (!threaded_) {
        run_batch();
        std::lock_guard<std::mutex> lock(mutex_);
        busy_ = false;
        return;
    }
    cv_.notify_all();
}

void SimRunner::wait() {
    std::unique_lock<std::mutex> lock(mutex_);
    cv_.wait(lock, [this] { return !busy_; });
}

BatchResult SimRunner::take() {
    std::lock_guard<std::mutex> lock(mutex_);
    BatchResult r = result_;
    result_.fresh = false;
    return r;
}

void SimRunner::run_batch() {
    // Only this thread touches sim_, replay_ and result_ while busy_ is set.
    using clock = std::chrono::steady_clock;
    auto elapsed_ms = [](clock::time_point a, clock::time_point b) { return std::chrono::duration<double, std::milli>(b - a).count(); };
    const auto t0 = clock::now();
    BatchResult r;
    for (int i = 0; i < max_frames_; ++i) {
        const auto t_step = clock::now();
        Status s = sim_->step(1);
        r.wall_ms += elapsed_ms(t_step, clock::now());
        if (!s.ok()) {
            r.error = s.error;
            break;
        }
        const auto t_record = clock::now();
        replay_->record(sim_->frame(), sim_->state());
        r.record_ms += elapsed_ms(t_record, clock::now());
        ++r.frames;
        const StageTimes st = sim_->solver().stage_times();
        for (int k = 0; k < static_cast<int>(Stage::Count); ++k) r.stages.ms[k] += st.ms[k];
        r.stages.total_ms += st.total_ms;
        r.stages.fused = st.fused;
        if (elapsed_ms(t0, clock::now()) >= budget_ms_) break;
        if (sim_->tear_pending()) break;  // the viewer applies it between batches (Simulation::apply_tear)
    }
    if (r.frames > 0) {
        for (double& ms : r.stages.ms) ms /= r.frames;
        r.stages.total_ms /= r.frames;
    }
    r.fresh = true;
    result_ = r;
}

void SimRunner::loop() {
    // The window's thread goes first when cores are short: a nicer solver thread (and the
    // OpenMP threads it starts, which inherit it) simulates less instead of starving the UI.
    // Failure (e.g. a sandbox refusing) only loses that preference.
    (void)setpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)), kWorkerNice);
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
        cv_.wait(lock, [this] { return quit_ || busy_; });
        if (quit_) return;
        lock.unlock();
        run_batch();
        lock.lock();
        busy_ = false;
        cv_.notify_all();
    }
}

}  // namespace drape
