#include "metrics/vector_path.h"

#include "metrics/simd.h"

namespace gfx::grade {

VectorPath detail::widest_path = VectorPath::wide;

namespace {

VectorPath cpu_path() {
#if GFX_METRICS_VECTOR
    __builtin_cpu_init();
#if defined(__clang__)
    // Clang's __builtin_cpu_supports knows no level names: the features of
    // x86-64-v3 and v4 that it knows (the others come with them in every
    // CPU made: F16C, LZCNT, MOVBE).
    const bool v3 = __builtin_cpu_supports("avx") && __builtin_cpu_supports("avx2") &&
                    __builtin_cpu_supports("fma") && __builtin_cpu_supports("bmi") &&
                    __builtin_cpu_supports("bmi2");
    const bool v4 = v3 && __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
                    __builtin_cpu_supports("avx512cd") && __builtin_cpu_supports("avx512dq") &&
                    __builtin_cpu_supports("avx512vl");
#else
    const bool v3 = __builtin_cpu_supports("x86-64-v3") != 0;
    const bool v4 = __builtin_cpu_supports("x86-64-v4") != 0;
#endif
    return v4 ? VectorPath::wide : v3 ? VectorPath::narrow : VectorPath::scalar;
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
