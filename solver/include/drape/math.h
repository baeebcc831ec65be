// Small vector math shared by the host code and every backend (CPU and CUDA).
#pragma once

#include <cmath>
#include <cstdint>

#if defined(__CUDACC__)
/// Marks a function callable from host and device code.
#define DRAPE_HD __host__ __device__ __forceinline__
#else
/// Marks a function callable from host and device code.
#define DRAPE_HD inline
#endif

namespace drape {

/// Three floats, tightly packed (12 bytes) so host arrays map 1:1 to vertex buffers.
struct Vec3 {
    float x = 0.0f;  ///< x component
    float y = 0.0f;  ///< y component (up)
    float z = 0.0f;  ///< z component
};

/// Component-wise sum.
DRAPE_HD Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
/// Component-wise difference.
DRAPE_HD Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
/// Negation.
DRAPE_HD Vec3 operator-(Vec3 a) { return {-a.x, -a.y, -a.z}; }
/// Scale by a scalar.
DRAPE_HD Vec3 operator*(Vec3 a, float s) { return {a.x * s, a.y * s, a.z * s}; }
/// Scale by a scalar.
DRAPE_HD Vec3 operator*(float s, Vec3 a) { return {a.x * s, a.y * s, a.z * s}; }
/// In-place sum.
DRAPE_HD Vec3& operator+=(Vec3& a, Vec3 b) { a.x += b.x; a.y += b.y; a.z += b.z; return a; }
/// In-place difference.
DRAPE_HD Vec3& operator-=(Vec3& a, Vec3 b) { a.x -= b.x; a.y -= b.y; a.z -= b.z; return a; }
/// Dot product.
DRAPE_HD float dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
/// Cross product.
DRAPE_HD Vec3 cross(Vec3 a, Vec3 b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
/// Euclidean length.
DRAPE_HD float length(Vec3 a) { return sqrtf(dot(a, a)); }

}  // namespace drape
