#pragma once
// Which code the comparison's loops run (simd.h says how each is made).
namespace gfx::grade {

enum class VectorPath {
    scalar,  // one lane at a time: portable; off x86-64, with GFX_METRICS_SCALAR, before AVX2
    narrow,  // 8-float vectors (x86-64-v3: AVX2 with FMA)
    wide,    // 16-float vectors (x86-64-v4: AVX-512)
};

// The widest path that this build and CPU have, lowered to detail::widest_path.
VectorPath vector_path();
const char* vector_path_name(VectorPath path);  // "scalar", "8-float", "16-float (AVX-512)"

namespace detail {
// Tests and benchmarks lower it to run a narrower path than the CPU allows.
extern VectorPath widest_path;
}  // namespace detail

}  // namespace gfx::grade
