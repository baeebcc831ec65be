// Error checking and RAII ownership for the CUDA backend. Set-up and stepping throw on any
// CUDA error (the message names the call, file and line); destructors only log, since a
// throwing destructor would terminate the program.
#pragma once

#include <cuda_runtime.h>

#include <cstddef>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

namespace drape {
namespace cuda {

/// Throws std::runtime_error naming the failed call when `err` is not cudaSuccess.
inline void check(cudaError_t err, const char* what, const char* file, int line) {
    if (err == cudaSuccess) return;
    throw std::runtime_error(std::string("CUDA error in ") + what + " (" + file + ":" +
                             std::to_string(line) + "): " + cudaGetErrorString(err));
}

/// Logs (never throws) a failed call; for destructors.
inline void log_error(cudaError_t err, const char* what) {
    if (err != cudaSuccess) std::fprintf(stderr, "drape cuda: %s failed: %s\n", what, cudaGetErrorString(err));
}

}  // namespace cuda
}  // namespace drape

/// Checks a CUDA runtime call; throws std::runtime_error on failure.
#define CUDA_CHECK(call) ::drape::cuda::check((call), #call, __FILE__, __LINE__)
/// Checks the last kernel launch (configuration errors and, asynchronously, earlier faults).
#define CUDA_CHECK_LAUNCH(name) ::drape::cuda::check(cudaGetLastError(), name, __FILE__, __LINE__)

namespace drape {
namespace cuda {

/// Device array of T allocated with plain cudaMalloc; move-only.
template <class T>
class DeviceBuffer {
public:
    /// Empty buffer.
    DeviceBuffer() = default;
    /// Allocates n elements (uninitialised).
    explicit DeviceBuffer(size_t n) { resize(n); }
    /// Frees the memory (errors are logged).
    ~DeviceBuffer() { release(); }
    /// Not copyable.
    DeviceBuffer(const DeviceBuffer&) = delete;
    /// Not copyable.
    DeviceBuffer& operator=(const DeviceBuffer&) = delete;
    /// Takes the other's memory.
    DeviceBuffer(DeviceBuffer&& o) noexcept : ptr_(o.ptr_), size_(o.size_) { o.ptr_ = nullptr; o.size_ = 0; }
    /// Takes the other's memory.
    DeviceBuffer& operator=(DeviceBuffer&& o) noexcept {
        if (this != &o) {
            release();
            ptr_ = o.ptr_; size_ = o.size_;
            o.ptr_ = nullptr; o.size_ = 0;
        }
        return *this;
    }

    /// Reallocates to exactly n elements (contents lost); n = 0 frees.
    void resize(size_t n) {
        if (n == size_) return;
        release();
        if (n == 0) return;
        CUDA_CHECK(cudaMalloc(reinterpret_cast<void**>(&ptr_), n * sizeof(T)));
        size_ = n;
    }
    /// Resizes to the host vector's size and copies it in.
    void upload(const std::vector<T>& host) {
        resize(host.size());
        if (!host.empty()) CUDA_CHECK(cudaMemcpy(ptr_, host.data(), host.size() * sizeof(T), cudaMemcpyHostToDevice));
    }
    /// Copies the whole buffer out into `host` (resized).
    void download(std::vector<T>& host) const {
        host.resize(size_);
        if (size_ != 0) CUDA_CHECK(cudaMemcpy(host.data(), ptr_, size_ * sizeof(T), cudaMemcpyDeviceToHost));
    }
    /// Device pointer (nullptr when empty).
    T* get() const { return ptr_; }
    /// Number of elements.
    size_t size() const { return size_; }

private:
    void release() {
        if (ptr_ != nullptr) log_error(cudaFree(ptr_), "cudaFree");
        ptr_ = nullptr;
        size_ = 0;
    }
    T* ptr_ = nullptr;
    size_t size_ = 0;
};

/// A CUDA event (default flags, so it can time); move-only.
class Event {
public:
    /// Creates the event.
    Event() { CUDA_CHECK(cudaEventCreate(&ev_)); }
    /// Destroys it (errors logged).
    ~Event() { if (ev_ != nullptr) log_error(cudaEventDestroy(ev_), "cudaEventDestroy"); }
    /// Not copyable.
    Event(const Event&) = delete;
    /// Not copyable.
    Event& operator=(const Event&) = delete;
    /// Takes the other's event.
    Event(Event&& o) noexcept : ev_(o.ev_) { o.ev_ = nullptr; }
    /// Not assignable by move (not needed).
    Event& operator=(Event&&) = delete;
    /// The handle.
    cudaEvent_t get() const { return ev_; }

private:
    cudaEvent_t ev_ = nullptr;
};

/// A blocking stream: it stays ordered with the plain cudaMemcpy/cudaMemset calls of the
/// set-up code (legacy default stream), whose pageable copies may finish after they return.
class Stream {
public:
    /// Creates the stream.
    Stream() { CUDA_CHECK(cudaStreamCreateWithFlags(&s_, cudaStreamDefault)); }
    /// Destroys it (errors logged).
    ~Stream() { if (s_ != nullptr) log_error(cudaStreamDestroy(s_), "cudaStreamDestroy"); }
    /// Not copyable.
    Stream(const Stream&) = delete;
    /// Not copyable.
    Stream& operator=(const Stream&) = delete;
    /// The handle.
    cudaStream_t get() const { return s_; }

private:
    cudaStream_t s_ = nullptr;
};

/// An instantiated CUDA graph (the captured graph is destroyed once instantiated).
class GraphExec {
public:
    /// Empty.
    GraphExec() = default;
    /// Destroys the executable graph (errors logged).
    ~GraphExec() { reset(); }
    /// Not copyable.
    GraphExec(const GraphExec&) = delete;
    /// Not copyable.
    GraphExec& operator=(const GraphExec&) = delete;
    /// Instantiates `graph` (which is then destroyed), replacing any previous one.
    void instantiate(cudaGraph_t graph) {
        reset();
        cudaError_t err = cudaGraphInstantiate(&exec_, graph, 0);
        log_error(cudaGraphDestroy(graph), "cudaGraphDestroy");
        CUDA_CHECK(err);
    }
    /// Frees the executable graph.
    void reset() {
        if (exec_ != nullptr) log_error(cudaGraphExecDestroy(exec_), "cudaGraphExecDestroy");
        exec_ = nullptr;
    }
    /// True once instantiated.
    bool ready() const { return exec_ != nullptr; }
    /// The handle.
    cudaGraphExec_t get() const { return exec_; }

private:
    cudaGraphExec_t exec_ = nullptr;
};

}  // namespace cuda
}  // namespace drape
