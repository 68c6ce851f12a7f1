#pragma once
// Eight-float vectors for the comparison's inner loops (GCC/Clang vector
// extensions). The loops that use them are compiled twice, with
// [[gnu::target_clones("arch=x86-64-v3", "default")]]: for AVX2 with fused
// multiply-add (any x86-64 CPU since 2013-2015), and for the baseline x86-64
// (where each vector op becomes two SSE ops); the loader picks one at
// start-up. The two differ only in rounding where a multiply-add is fused,
// ~1e-7 relative per operation; on one machine the results are always the
// same.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <new>
#include <vector>

// The vectors never cross a function boundary that is not inlined, so the
// ABI note GCC gives for 32-byte vectors without AVX does not apply. (The
// pragma stays on for the rest of the including file: only the comparison's
// own .cpp files include this header.)
#pragma GCC diagnostic ignored "-Wpsabi"

namespace gfx::grade::simd {

// Storage for rows that the loops read a vector at a time: 64-byte aligned,
// so that an aligned vector never straddles two cache lines (malloc gives
// 16 bytes, with which every other 32-byte load would).
template <class T>
struct AlignedAllocator {
    using value_type = T;
    static constexpr std::align_val_t alignment{64};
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

[[gnu::always_inline]] inline V8 load(const float* p) {
    V8 v;
    std::memcpy(&v, p, sizeof v);
    return v;
}
[[gnu::always_inline]] inline void store(float* p, V8 v) { std::memcpy(p, &v, sizeof v); }
[[gnu::always_inline]] inline V8 broadcast(float x) { return V8{x, x, x, x, x, x, x, x}; }
[[gnu::always_inline]] inline V8 select(I8 mask, V8 a,
                                        V8 b) {  // mask lanes are all ones or all zeros
    I8 ai, bi;
    std::memcpy(&ai, &a, sizeof a);
    std::memcpy(&bi, &b, sizeof b);
    const I8 r = (ai & mask) | (bi & ~mask);
    V8 out;
    std::memcpy(&out, &r, sizeof r);
    return out;
}
[[gnu::always_inline]] inline V8 min(V8 a, V8 b) { return select(a < b, a, b); }
[[gnu::always_inline]] inline V8 max(V8 a, V8 b) { return select(a > b, a, b); }
[[gnu::always_inline]] inline V8 clamp(V8 v, float lo, float hi) {
    return min(max(v, broadcast(lo)), broadcast(hi));
}

// Lane-wise conversions and bit casts.
[[gnu::always_inline]] inline I8 bits(V8 v) {
    I8 i;
    std::memcpy(&i, &v, sizeof v);
    return i;
}
[[gnu::always_inline]] inline V8 from_bits(I8 i) {
    V8 v;
    std::memcpy(&v, &i, sizeof v);
    return v;
}
[[gnu::always_inline]] inline V8 to_float(I8 i) { return __builtin_convertvector(i, V8); }
[[gnu::always_inline]] inline I8 to_int(V8 v) {
    return __builtin_convertvector(v, I8);
}  // truncates

// log2 of positive normal floats: exponent plus a series for the mantissa
// m in [sqrt(1/2), sqrt(2)): ln m = 2 atanh(u), u = (m - 1) / (m + 1),
// |u| <= 0.172, five terms (truncation below 1e-9; float rounding dominates).
[[gnu::always_inline]] inline V8 log2(V8 x) {
    const I8 b = bits(x);
    I8 e = ((b >> 23) & 0xff) - 127;
    V8 m = from_bits((b & 0x007fffff) | 0x3f800000);
    const I8 big = m > broadcast(1.41421356f);
    m = select(big, m * broadcast(0.5f), m);
    e -= big;  // big lanes are -1
    const V8 u = (m - broadcast(1.0f)) / (m + broadcast(1.0f));
    const V8 u2 = u * u;
    V8 p = broadcast(2.0f / 9.0f);
    p = p * u2 + broadcast(2.0f / 7.0f);
    p = p * u2 + broadcast(2.0f / 5.0f);
    p = p * u2 + broadcast(2.0f / 3.0f);
    p = p * u2 + broadcast(2.0f);
    return to_float(e) + (u * p) * broadcast(1.44269504f);
}

// 2^z for z in [-126, 127] (clamped): 2^n times a degree-7 Taylor polynomial
// of e^(f ln 2) on f in [-1/2, 1/2] (truncation 5e-9 relative).
[[gnu::always_inline]] inline V8 exp2(V8 z) {
    z = clamp(z, -126.0f, 127.0f);
    const I8 n = to_int(z + broadcast(127.5f)) - 127;  // round to nearest; the sum is positive
    const V8 g = (z - to_float(n)) * broadcast(0.693147181f);
    V8 p = broadcast(1.0f / 5040.0f);
    p = p * g + broadcast(1.0f / 720.0f);
    p = p * g + broadcast(1.0f / 120.0f);
    p = p * g + broadcast(1.0f / 24.0f);
    p = p * g + broadcast(1.0f / 6.0f);
    p = p * g + broadcast(0.5f);
    p = p * g + broadcast(1.0f);
    p = p * g + broadcast(1.0f);
    return p * from_bits((n + 127) << 23);
}

// x^y for x >= 0 (0^0 = 1, 0^y = 0 otherwise), to ~1e-7 relative.
[[gnu::always_inline]] inline V8 pow(V8 x, V8 y) {
    const V8 r = exp2(y * log2(max(x, broadcast(1.17549435e-38f))));
    const V8 zero_case = select(y == broadcast(0.0f), broadcast(1.0f), broadcast(0.0f));
    return select(x > broadcast(0.0f), r, zero_case);
}

// sqrt(x) for x >= 0 (0 for anything else), from the bit-level guess of
// 1 / sqrt(x) (3.4% off) and three Newton steps (1.7e-3, 4e-6, float
// precision). Written out because the vector extensions have no sqrt, and
// std::sqrt in a loop does not vectorise while it must set errno.
[[gnu::always_inline]] inline V8 sqrt(V8 x) {
    const V8 c = max(x, broadcast(1.17549435e-38f));
    V8 y = from_bits(0x5f3759df - (bits(c) >> 1));
    for (int i = 0; i < 3; ++i) y = y * (broadcast(1.5f) - broadcast(0.5f) * c * y * y);
    return select(x > broadcast(0.0f), c * y, broadcast(0.0f));
}

}  // namespace gfx::grade::simd
