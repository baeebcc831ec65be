// Factory entry points of the CUDA backend (cuda_backend.h).
#include "cuda/cuda_backend.h"

#include <cuda_runtime.h>

#include <exception>

#include "cuda/cuda_solver.h"

namespace drape {

namespace {

// Oldest architecture the build has code for (PTX for sm_75, see solver/CMakeLists.txt).
constexpr int kMinMajor = 7;
constexpr int kMinMinor = 5;

bool device_usable(int device, std::string* detail) {
    cudaDeviceProp prop{};
    cudaError_t err = cudaGetDeviceProperties(&prop, device);
    if (err != cudaSuccess) {
        if (detail) *detail = std::string("cannot query CUDA device: ") + cudaGetErrorString(err);
        return false;
    }
    if (prop.major < kMinMajor || (prop.major == kMinMajor && prop.minor < kMinMinor)) {
        if (detail) {
            *detail = std::string(prop.name) + " has compute capability " + std::to_string(prop.major) + "." +
                      std::to_string(prop.minor) + "; the cuda backend needs 7.5 or newer";
        }
        return false;
    }
    if (detail) *detail = prop.name;
    return true;
}

// Why cudaGetDeviceCount failed, in words. Without a driver the runtime says "CUDA driver
// version is insufficient for CUDA runtime version", which reads like an old driver: say
// what it means. A driver that is there but old keeps the runtime's message.
std::string no_device_message(cudaError_t err) {
    int driver = 0;
    const bool no_driver = cudaDriverGetVersion(&driver) != cudaSuccess || driver == 0;
    if (err == cudaErrorNoDevice || (err == cudaErrorInsufficientDriver && no_driver))
        return "no NVIDIA GPU or driver found";
    return std::string("no usable CUDA device (") + cudaGetErrorString(err) + ")";
}

}  // namespace

bool cuda_usable(std::string* detail) {
    int count = 0;
    cudaError_t err = cudaGetDeviceCount(&count);
    if (err != cudaSuccess) {
        cudaGetLastError();  // clear the sticky-free error so later calls start clean
        if (detail) *detail = no_device_message(err);
        return false;
    }
    if (count == 0) {
        if (detail) *detail = "no CUDA device found";
        return false;
    }
    return device_usable(0, detail);
}

std::unique_ptr<Solver> make_cuda_solver(const SolverOptions& options, std::string* error) {
    auto fail = [&](const std::string& m) -> std::unique_ptr<Solver> {
        if (error) *error = m;
        return nullptr;
    };
    int count = 0;
    cudaError_t err = cudaGetDeviceCount(&count);
    if (err != cudaSuccess) {
        cudaGetLastError();
        return fail(no_device_message(err));
    }
    if (count == 0) return fail("no CUDA device found");
    if (options.device < 0 || options.device >= count) {
        return fail("CUDA device " + std::to_string(options.device) + " does not exist (" + std::to_string(count) +
                    " found)");
    }
    std::string detail;
    if (!device_usable(options.device, &detail)) return fail(detail);

    try {
        return std::make_unique<cuda::CudaSolver>(options.device, options.cuda_variant);
    } catch (const std::exception& e) {
        return fail(e.what());
    }
}

}  // namespace drape
