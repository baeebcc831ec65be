#include <string>

#include "drape/solver.h"
#include "cpu/cpu_solver.h"
#if defined(DRAPE_HAS_CUDA)
#include "cuda/cuda_backend.h"
#endif

namespace drape {

const char* to_string(Stage s) {
    switch (s) {
        case Stage::Integrate: return "integrate";
        case Stage::SolveColored: return "colored";
        case Stage::SolveJacobi: return "jacobi";
        case Stage::Velocity: return "velocity";
        case Stage::Normals: return "normals";
        case Stage::Collision: return "collision";
        case Stage::Forces: return "forces";
        case Stage::Count: break;
    }
    return "unknown";
}

const char* to_string(CudaVariant v) {
    switch (v) {
        case CudaVariant::Auto: return "auto";
        case CudaVariant::Launch: return "launch";
        case CudaVariant::Graph: return "graph";
        case CudaVariant::GraphPdl: return "graph-pdl";
    }
    return "unknown";
}

const std::vector<std::string>& cuda_variant_names() {
    static const std::vector<std::string> names = {
        to_string(CudaVariant::Auto), to_string(CudaVariant::Launch), to_string(CudaVariant::Graph),
        to_string(CudaVariant::GraphPdl)};
    return names;
}

Result<CudaVariant> parse_cuda_variant(const std::string& name) {
    for (CudaVariant v : {CudaVariant::Auto, CudaVariant::Launch, CudaVariant::Graph, CudaVariant::GraphPdl})
        if (name == to_string(v)) return v;
    return Result<CudaVariant>::failure("unknown CUDA variant '" + name + "' (choose " +
                                        choice_list(cuda_variant_names()) + ")");
}

const std::vector<std::string>& backend_names() {
    static const std::vector<std::string> names = {"serial", "omp", "cuda"};
    return names;
}

std::vector<std::string> compiled_backends() {
#if defined(DRAPE_HAS_CUDA)
    return {"cuda", "omp", "serial"};
#else
    return {"omp", "serial"};
#endif
}

static bool cuda_ok(std::string* detail) {
#if defined(DRAPE_HAS_CUDA)
    return cuda_usable(detail);
#else
    if (detail) *detail = "drape was built without CUDA (DRAPE_CUDA=OFF)";
    return false;
#endif
}

std::vector<std::string> available_backends() {
    std::vector<std::string> out;
    for (const std::string& b : compiled_backends())
        if (b != "cuda" || cuda_ok(nullptr)) out.push_back(b);
    return out;
}

std::string auto_backend(std::string* reason) {
    std::string detail;
    if (cuda_ok(&detail)) {
        if (reason) *reason = "";
        return "cuda";
    }
    if (reason) *reason = "no CUDA device: " + detail + "; using OpenMP";
    return "omp";
}

Result<std::unique_ptr<Solver>> create_solver(const std::string& backend, const SolverOptions& options) {
    using R = Result<std::unique_ptr<Solver>>;
    if (options.threads < 0) return R::failure("thread count must be >= 0");
    if (backend == "serial") return R(make_serial_solver());
    if (backend == "omp") return R(make_omp_solver(options.threads));
    if (backend == "cuda") {
        std::string detail;
        if (!cuda_ok(&detail)) return R::failure("the cuda backend is not usable: " + detail);
#if defined(DRAPE_HAS_CUDA)
        std::string error;
        std::unique_ptr<Solver> s = make_cuda_solver(options, &error);
        if (!s) return R::failure("the cuda backend failed to start: " + error);
        return R(std::move(s));
#endif
    }
    return R::failure("unknown backend '" + backend + "' (choose " + choice_list(backend_names()) + ")");
}

}  // namespace drape
