#include "metrics/vector_path.h"

#include "metrics/simd.h"

namespace gfx::grade {

VectorPath detail::widest_path = VectorPath::wide;

namespace {

VectorPath cpu_path() {
#if GFX_METRICS_VECTOR
    // The features of x86-64-v4 (AVX-512 F, BW, CD, DQ, VL) and of v3 below
    // it, one by one: Clang's __builtin_cpu_supports knows no level names.
    __builtin_cpu_init();
    const bool v3 = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") &&
                    __builtin_cpu_supports("bmi2");
    const bool v4 = v3 && __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
                    __builtin_cpu_supports("avx512cd") && __builtin_cpu_supports("avx512dq") &&
                    __builtin_cpu_supports("avx512vl");
    return v4 ? VectorPath::wide : VectorPath::narrow;
#else
    return VectorPath::scalar;
#endif
}

}  // namespace

VectorPath vector_path() {
    static const VectorPath cpu = cpu_path();
    return cpu < detail::widest_path ? cpu : detail::widest_path;
}

const char* vector_path_name(VectorPath path) {
    switch (path) {
        case VectorPath::scalar: return "scalar";
        case VectorPath::narrow: return "8-float";
        case VectorPath::wide: return "16-float (AVX-512)";
    }
    return "?";
}

}  // namespace gfx::grade
