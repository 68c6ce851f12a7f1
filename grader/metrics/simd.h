#pragma once
// Float vectors for the comparison's inner loops (GCC/Clang vector
// extensions), written once as templates over the vector type. Each loop is
// compiled at the widths of the build (GFX_METRICS_KERNEL below), and
// vector_path() (vector_path.h) picks one, once, from the CPU:
//  - wide: 16-float vectors for AVX-512 (x86-64-v4: Intel since Skylake-SP,
//    AMD since Zen 4), where on Intel each instruction then does twice the
//    work at the same rate;
//  - narrow: 8-float vectors for AVX2 with fused multiply-add (x86-64-v3:
//    any x86-64 CPU since 2013-2015);
//  - scalar: the same templates one lane wide (V1), with no target
//    attribute: portable code for any CPU that GCC or Clang compiles for.
//    It is the only path on CPUs other than x86-64 and where the CMake
//    option GFX_METRICS_SCALAR is on, and the path of x86-64 CPUs without
//    AVX2; tests run it beside the others.
// Explicit targets and a choice at run time rather than target_clones:
// Clang 14 resolves target_clones("arch=x86-64-v3") to the default clone
// on every CPU.
// Every path does the same operations per lane. The 16- and 8-float code
// hence give the same values (a test checks it); the scalar path differs
// from them only in rounding where a multiply-add is fused (~1e-7 relative
// per operation), and sums over lanes differ in the order of their
// additions. On one machine and path the results are always the same.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <new>
#include <vector>

#include "metrics/vector_path.h"

// The vector paths: x86-64 with GCC or Clang, unless GFX_METRICS_SCALAR.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(GFX_METRICS_SCALAR)
#define GFX_METRICS_VECTOR 1
#else
#define GFX_METRICS_VECTOR 0
#endif

// The vectors never cross a function boundary that is not inlined, so the
// ABI notes that GCC and Clang give for 32- and 64-byte vectors without AVX
// do not apply. (The pragma stays on for the rest of the including file:
// only the comparison's own .cpp files include this header.) Clang makes
// the note an error where a function compiled with AVX calls one without,
// before inlining: so the loops are templates marked always_inline, without
// target attributes (NAME##_impl), called with pointers only from the
// functions that carry them (GFX_METRICS_KERNEL).
#pragma GCC diagnostic ignored "-Wpsabi"

namespace gfx::grade::simd {

// Storage for rows that the loops read a vector at a time: 64-byte aligned,
// so that an aligned vector never straddles two cache lines (malloc gives
// 16 bytes, with which every other 32-byte load would); and for vectors
// themselves, which the compiler loads with instructions that require their
// alignment (up to 64 bytes), where std::allocator gives 16.
template <class T>
struct AlignedAllocator {
    using value_type = T;
    static constexpr std::align_val_t alignment{alignof(T) > 64 ? alignof(T) : 64};
    AlignedAllocator() = default;
    template <class U>
    AlignedAllocator(const AlignedAllocator<U>&) {}
    T* allocate(std::size_t n) { return static_cast<T*>(::operator new(n * sizeof(T), alignment)); }
    void deallocate(T* p, std::size_t) { ::operator delete(p, alignment); }
    template <class U>
    bool operator==(const AlignedAllocator<U>&) const { return true; }
};
template <class T>
using Buffer = std::vector<T, AlignedAllocator<T>>;

typedef float V8 __attribute__((vector_size(32)));
typedef std::int32_t I8 __attribute__((vector_size(32)));
typedef double D4 __attribute__((vector_size(32)));
inline constexpr int lanes = 8;
// 64-byte vectors, for code compiled for x86-64-v4 (AVX-512).
typedef float V16 __attribute__((vector_size(64)));
typedef std::int32_t I16 __attribute__((vector_size(64)));
typedef double D8 __attribute__((vector_size(64)));
// One lane: the scalar path (the same operations as a lane of the others).
typedef float V1 __attribute__((vector_size(4)));
typedef double D1 __attribute__((vector_size(8)));
// Rows that either width reads are padded to a multiple of this.
inline constexpr int row_multiple = 16;

// The integer vector of a float vector's shape, and back (32-bit lanes).
template <class V>
struct Shape {
    typedef std::int32_t Int __attribute__((vector_size(sizeof(V))));
    typedef float Float __attribute__((vector_size(sizeof(V))));
};
template <class V>
using IntOf = typename Shape<V>::Int;
template <class I>
using FloatOf = typename Shape<I>::Float;
template <class V>
inline constexpr int lanes_of = static_cast<int>(sizeof(V) / sizeof(float));

template <class V = V8>
[[gnu::always_inline]] inline V load(const float* p) {
    V v;
    std::memcpy(&v, p, sizeof v);
    return v;
}
template <class V>
[[gnu::always_inline]] inline void store(float* p, V v) {
    std::memcpy(p, &v, sizeof v);
}
// x in every lane (x - 0 is x for every x, -0 included).
template <class V = V8>
[[gnu::always_inline]] inline V broadcast(float x) {
    return x - V{};
}
// mask lanes are all ones or all zeros
template <class V>
[[gnu::always_inline]] inline V select(IntOf<V> mask, V a, V b) {
    IntOf<V> ai, bi;
    std::memcpy(&ai, &a, sizeof a);
    std::memcpy(&bi, &b, sizeof b);
    const IntOf<V> r = (ai & mask) | (bi & ~mask);
    V out;
    std::memcpy(&out, &r, sizeof r);
    return out;
}
template <class V>
[[gnu::always_inline]] inline V min(V a, V b) {
    return select(a < b, a, b);
}
template <class V>
[[gnu::always_inline]] inline V max(V a, V b) {
    return select(a > b, a, b);
}
template <class V>
[[gnu::always_inline]] inline V clamp(V v, float lo, float hi) {
    return min(max(v, broadcast<V>(lo)), broadcast<V>(hi));
}

// Lane-wise conversions and bit casts.
template <class V>
[[gnu::always_inline]] inline IntOf<V> bits(V v) {
    IntOf<V> i;
    std::memcpy(&i, &v, sizeof v);
    return i;
}
template <class I>
[[gnu::always_inline]] inline FloatOf<I> from_bits(I i) {
    FloatOf<I> v;
    std::memcpy(&v, &i, sizeof v);
    return v;
}
template <class I>
[[gnu::always_inline]] inline FloatOf<I> to_float(I i) {
    return __builtin_convertvector(i, FloatOf<I>);
}
template <class V>
[[gnu::always_inline]] inline IntOf<V> to_int(V v) {  // truncates
    return __builtin_convertvector(v, IntOf<V>);
}

// log2 of positive normal floats: exponent plus a series for the mantissa
// m in [sqrt(1/2), sqrt(2)): ln m = 2 atanh(u), u = (m - 1) / (m + 1),
// |u| <= 0.172, five terms (truncation below 1e-9; float rounding dominates).
template <class V>
[[gnu::always_inline]] inline V log2(V x) {
    using I = IntOf<V>;
    const I b = bits(x);
    I e = ((b >> 23) & 0xff) - 127;
    V m = from_bits((b & 0x007fffff) | 0x3f800000);
    const I big = m > broadcast<V>(1.41421356f);
    m = select(big, m * broadcast<V>(0.5f), m);
    e -= big;  // big lanes are -1
    const V u = (m - broadcast<V>(1.0f)) / (m + broadcast<V>(1.0f));
    const V u2 = u * u;
    V p = broadcast<V>(2.0f / 9.0f);
    p = p * u2 + broadcast<V>(2.0f / 7.0f);
    p = p * u2 + broadcast<V>(2.0f / 5.0f);
    p = p * u2 + broadcast<V>(2.0f / 3.0f);
    p = p * u2 + broadcast<V>(2.0f);
    return to_float(e) + (u * p) * broadcast<V>(1.44269504f);
}

// 2^z for z in [-126, 127] (clamped): 2^n times a degree-7 Taylor polynomial
// of e^(f ln 2) on f in [-1/2, 1/2] (truncation 5e-9 relative).
template <class V>
[[gnu::always_inline]] inline V exp2(V z) {
    z = clamp(z, -126.0f, 127.0f);
    const IntOf<V> n = to_int(z + broadcast<V>(127.5f)) - 127;  // round to nearest; the sum is positive
    const V g = (z - to_float(n)) * broadcast<V>(0.693147181f);
    V p = broadcast<V>(1.0f / 5040.0f);
    p = p * g + broadcast<V>(1.0f / 720.0f);
    p = p * g + broadcast<V>(1.0f / 120.0f);
    p = p * g + broadcast<V>(1.0f / 24.0f);
    p = p * g + broadcast<V>(1.0f / 6.0f);
    p = p * g + broadcast<V>(0.5f);
    p = p * g + broadcast<V>(1.0f);
    p = p * g + broadcast<V>(1.0f);
    return p * from_bits((n + 127) << 23);
}

// x^y for x >= 0 (0^0 = 1, 0^y = 0 otherwise), to ~1e-7 relative.
template <class V>
[[gnu::always_inline]] inline V pow(V x, V y) {
    const V r = exp2(y * log2(max(x, broadcast<V>(1.17549435e-38f))));
    const V zero_case = select(y == broadcast<V>(0.0f), broadcast<V>(1.0f), broadcast<V>(0.0f));
    return select(x > broadcast<V>(0.0f), r, zero_case);
}

// sqrt(x) for x >= 0 (0 for anything else), from the bit-level guess of
// 1 / sqrt(x) (3.4% off) and three Newton steps (1.7e-3, 4e-6, float
// precision). Written out because the vector extensions have no sqrt, and
// std::sqrt in a loop does not vectorise while it must set errno.
template <class V>
[[gnu::always_inline]] inline V sqrt(V x) {
    const V c = max(x, broadcast<V>(1.17549435e-38f));
    V y = from_bits(0x5f3759df - (bits(c) >> 1));
    for (int i = 0; i < 3; ++i) y = y * (broadcast<V>(1.5f) - broadcast<V>(0.5f) * c * y * y);
    return select(x > broadcast<V>(0.0f), c * y, broadcast<V>(0.0f));
}

}  // namespace gfx::grade::simd

// Defines NAME PARAMS, which runs NAME##_impl<V> ARGS (a template marked
// always_inline) at the vector width that vector_path() picks among those of
// this build: WIDE (16 floats, x86-64-v4), NARROW (8 floats, x86-64-v3),
// ONE (a lane: the scalar path). Macros, because the target attributes must
// sit on a function of their own per width.
#if GFX_METRICS_VECTOR
#define GFX_METRICS_KERNEL(NAME, RET, PARAMS, ARGS, WIDE, NARROW, ONE)                        \
    [[gnu::target("arch=x86-64-v4")]] RET NAME##_wide PARAMS { return NAME##_impl<WIDE> ARGS; } \
    GFX_METRICS_NARROW_AND_SCALAR(NAME, RET, PARAMS, ARGS, NARROW, ONE)                       \
    RET NAME PARAMS {                                                                         \
        switch (::gfx::grade::vector_path()) {                                                \
            case ::gfx::grade::VectorPath::wide: return NAME##_wide ARGS;                     \
            case ::gfx::grade::VectorPath::narrow: return NAME##_narrow ARGS;                 \
            case ::gfx::grade::VectorPath::scalar: break;                                     \
        }                                                                                     \
        return NAME##_scalar ARGS;                                                            \
    }
// The same without a 16-float version: the wide path runs the 8-float one.
#define GFX_METRICS_KERNEL_NARROW(NAME, RET, PARAMS, ARGS, NARROW, ONE)                       \
    GFX_METRICS_NARROW_AND_SCALAR(NAME, RET, PARAMS, ARGS, NARROW, ONE)                       \
    RET NAME PARAMS {                                                                         \
        if (::gfx::grade::vector_path() == ::gfx::grade::VectorPath::scalar)                  \
            return NAME##_scalar ARGS;                                                        \
        return NAME##_narrow ARGS;                                                            \
    }
#define GFX_METRICS_NARROW_AND_SCALAR(NAME, RET, PARAMS, ARGS, NARROW, ONE)                   \
    [[gnu::target("arch=x86-64-v3")]] RET NAME##_narrow PARAMS {                              \
        return NAME##_impl<NARROW> ARGS;                                                      \
    }                                                                                         \
    RET NAME##_scalar PARAMS { return NAME##_impl<ONE> ARGS; }
#else
#define GFX_METRICS_KERNEL(NAME, RET, PARAMS, ARGS, WIDE, NARROW, ONE) \
    RET NAME PARAMS { return NAME##_impl<ONE> ARGS; }
#define GFX_METRICS_KERNEL_NARROW(NAME, RET, PARAMS, ARGS, NARROW, ONE) \
    RET NAME PARAMS { return NAME##_impl<ONE> ARGS; }
#endif
