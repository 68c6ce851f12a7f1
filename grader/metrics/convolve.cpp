#include "metrics/convolve.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "metrics/simd.h"

namespace gfx::grade {

Kernel1D gaussian_kernel(double sigma, int radius) {
    Kernel1D k;
    k.radius = radius;
    k.taps.resize(static_cast<std::size_t>(2 * radius + 1));
    double sum = 0;
    std::vector<double> w(k.taps.size());
    for (int j = -radius; j <= radius; ++j) {
        w[static_cast<std::size_t>(j + radius)] = std::exp(-0.5 * j * j / (sigma * sigma));
        sum += w[static_cast<std::size_t>(j + radius)];
    }
    k.taps64.resize(w.size());
    for (std::size_t i = 0; i < w.size(); ++i) {
        k.taps64[i] = w[i] / sum;
        k.taps[i] = static_cast<float>(k.taps64[i]);
    }
    return k;
}

namespace {

// Four vectors (of 16, 8 or 1 floats, or 8, 4 or 1 doubles) of outputs at a
// time: the accumulators stay in registers while the taps are swept. The
// tail of a row goes through the scalar loops, which do the same operations
// in the same order, so every output gets the same value whatever the vector
// width.

template <class V, class T>
constexpr int width = static_cast<int>(sizeof(V) / sizeof(T));

template <class V, class T>
[[gnu::always_inline]] inline V load(const T* p) {
    V v;
    std::memcpy(&v, p, sizeof v);
    return v;
}
template <class V, class T>
[[gnu::always_inline]] inline void store(T* p, V v) {
    std::memcpy(p, &v, sizeof v);
}
// x in every lane.
template <class V, class T>
[[gnu::always_inline]] inline V splat(T x) {
    return x - V{};  // x - 0 is x for every x, -0 included
}

// The taps as vectors, broadcast once per row: GCC 12 builds a 16-float
// vector of one value as 16 masked inserts, which inside the tap loops cost
// more than the arithmetic. w[j] weighs offset j (w[0] the centre, 0 for odd
// kernels).
template <class V, class T>
class TapVectors {
  public:
    [[gnu::always_inline]] TapVectors(const T* taps, int radius, bool even) {
        V* w = radius < local ? local_ : (heap_.resize(static_cast<std::size_t>(radius) + 1), heap_.data());
        w[0] = splat<V>(even ? taps[radius] : T(0));
        for (int j = 1; j <= radius; ++j) w[j] = splat<V>(taps[radius + j]);
        w_ = w;
    }
    const V* get() const { return w_; }

  private:
    static constexpr int local = 32;
    V local_[local];
    simd::Buffer<V> heap_;  // aligned as V: the taps are read as whole vectors
    const V* w_ = nullptr;
};

template <bool Even, class V, class T>
[[gnu::always_inline]] inline void span_block(const T* in, T* out, const V* w, int radius) {
    constexpr int n = width<V, T>;
    V acc[4];
    for (int q = 0; q < 4; ++q) acc[q] = w[0] * load<V>(in + q * n);
    for (int j = 1; j <= radius; ++j) {
        for (int q = 0; q < 4; ++q) {
            const V a = load<V>(in - j + q * n);
            const V b = load<V>(in + j + q * n);
            acc[q] += w[j] * (Even ? a + b : b - a);
        }
    }
    for (int q = 0; q < 4; ++q) store(out + q * n, acc[q]);
}

// Keeps the scalar loops' sums one multiply-add per tap, in tap order, as
// in the vector lanes: without it GCC may vectorise a loop over the taps
// into separate multiplies and an in-order sum of the products, which
// rounds differently.
template <class T>
[[gnu::always_inline]] inline void in_order(T& acc) {
#if defined(__x86_64__) || defined(__i386__)
    asm("" : "+x"(acc));  // in an SSE register
#elif defined(__aarch64__)
    asm("" : "+w"(acc));  // in a SIMD/FP register
#else
    asm("" : "+m"(acc));  // elsewhere through memory: slower, as exact
#endif
}

template <bool Even, class T>
[[gnu::always_inline]] inline T span_one(const T* in, const T* taps, int radius) {
    T acc = (Even ? taps[radius] : T(0)) * in[0];
    for (int j = 1; j <= radius; ++j) {
        acc += taps[radius + j] * (Even ? in[-j] + in[j] : in[j] - in[-j]);
        in_order(acc);
    }
    return acc;
}

template <bool Even, class V, class T>
[[gnu::always_inline]] inline void across_block(const T* const* rows, int x, T* out, const V* w,
                                                int radius) {
    constexpr int n = width<V, T>;
    V acc[4];
    const T* centre = rows[radius] + x;
    for (int q = 0; q < 4; ++q) acc[q] = w[0] * load<V>(centre + q * n);
    for (int j = 1; j <= radius; ++j) {
        const T* above = rows[radius - j] + x;
        const T* below = rows[radius + j] + x;
        for (int q = 0; q < 4; ++q) {
            const V a = load<V>(above + q * n);
            const V b = load<V>(below + q * n);
            acc[q] += w[j] * (Even ? a + b : b - a);
        }
    }
    for (int q = 0; q < 4; ++q) store(out + q * n, acc[q]);
}

template <bool Even, class T>
[[gnu::always_inline]] inline T across_one(const T* const* rows, int x, const T* taps, int radius) {
    T acc = (Even ? taps[radius] : T(0)) * rows[radius][x];
    for (int j = 1; j <= radius; ++j) {
        const T a = rows[radius - j][x];
        const T b = rows[radius + j][x];
        acc += taps[radius + j] * (Even ? a + b : b - a);
        in_order(acc);
    }
    return acc;
}

template <class V, class T>
[[gnu::always_inline]] inline void span(const T* in, T* out, int n, const T* taps, int r,
                                        bool even) {
    constexpr int block = 4 * width<V, T>;
    const TapVectors<V, T> tv(taps, r, even);
    const V* w = tv.get();
    int x = 0;
    if (even) {
        for (; x + block <= n; x += block) span_block<true, V>(in + x, out + x, w, r);
        for (; x < n; ++x) out[x] = span_one<true>(in + x, taps, r);
    } else {
        for (; x + block <= n; x += block) span_block<false, V>(in + x, out + x, w, r);
        for (; x < n; ++x) out[x] = span_one<false>(in + x, taps, r);
    }
}

template <class V, class T>
[[gnu::always_inline]] inline void across(const T* const* rows, T* out, int n, const T* taps, int r,
                                          bool even) {
    constexpr int block = 4 * width<V, T>;
    const TapVectors<V, T> tv(taps, r, even);
    const V* w = tv.get();
    int x = 0;
    if (even) {
        for (; x + block <= n; x += block) across_block<true, V>(rows, x, out + x, w, r);
        for (; x < n; ++x) out[x] = across_one<true>(rows, x, taps, r);
    } else {
        for (; x + block <= n; x += block) across_block<false, V>(rows, x, out + x, w, r);
        for (; x < n; ++x) out[x] = across_one<false>(rows, x, taps, r);
    }
}

// Several kernels of one radius at once, their symmetries fixed at compile
// time (Even...). Two vectors of outputs per kernel, so that the
// accumulators fit the registers. Each output sees the same operations in
// the same order as in span_block / across_block.
template <class V, bool... Even>
[[gnu::always_inline]] inline void multi_block(const float* const* rows, int x, float* const* outs,
                                               const float* const* taps, int radius) {
    constexpr int K = sizeof...(Even);
    constexpr bool even[K] = {Even...};
    constexpr int n = width<V, float>;
    constexpr int q_n = 2;
    V acc[K][q_n];
    const float* centre = rows[radius] + x;
    V cv[q_n];
    for (int q = 0; q < q_n; ++q) cv[q] = load<V>(centre + q * n);
    for (int i = 0; i < K; ++i) {
        const V c = splat<V>(even[i] ? taps[i][radius] : 0.0f);
        for (int q = 0; q < q_n; ++q) acc[i][q] = c * cv[q];
    }
    for (int j = 1; j <= radius; ++j) {
        const float* above = rows[radius - j] + x;
        const float* below = rows[radius + j] + x;
        for (int q = 0; q < q_n; ++q) {
            const V a = load<V>(above + q * n);
            const V b = load<V>(below + q * n);
            const V sum = a + b, diff = b - a;
            for (int i = 0; i < K; ++i)
                acc[i][q] += splat<V>(taps[i][radius + j]) * (even[i] ? sum : diff);
        }
    }
    for (int i = 0; i < K; ++i)
        for (int q = 0; q < q_n; ++q) store(outs[i] + x + q * n, acc[i][q]);
}

template <class V, bool... Even>
[[gnu::always_inline]] inline void multi(const float* const* rows, float* const* outs, int n,
                                         const Kernel1D* const* ks) {
    constexpr int K = sizeof...(Even);
    constexpr bool even[K] = {Even...};
    const float* taps[K];
    for (int i = 0; i < K; ++i) taps[i] = ks[i]->taps.data();
    const int r = ks[0]->radius;
    constexpr int step = 2 * width<V, float>;  // multi_block's q_n vectors
    int x = 0;
    for (; x + step <= n; x += step) multi_block<V, Even...>(rows, x, outs, taps, r);
    for (; x < n; ++x)
        for (int i = 0; i < K; ++i)
            outs[i][x] = even[i] ? across_one<true>(rows, x, taps[i], r)
                                 : across_one<false>(rows, x, taps[i], r);
}

// Dispatches on the kernels' symmetries (2 or 3 kernels).
template <class V>
[[gnu::always_inline]] inline void across_multi_impl(const float* const* rows, float* const* outs, int n,
                                              const Kernel1D* const* ks, int count) {
    auto e = [&](int i) { return ks[i]->symmetry == KernelSymmetry::even ? 1 : 0; };
    if (count == 2) {
        switch (e(0) * 2 + e(1)) {
            case 0: return multi<V, false, false>(rows, outs, n, ks);
            case 1: return multi<V, false, true>(rows, outs, n, ks);
            case 2: return multi<V, true, false>(rows, outs, n, ks);
            default: return multi<V, true, true>(rows, outs, n, ks);
        }
    }
    switch (e(0) * 4 + e(1) * 2 + e(2)) {
        case 0: return multi<V, false, false, false>(rows, outs, n, ks);
        case 1: return multi<V, false, false, true>(rows, outs, n, ks);
        case 2: return multi<V, false, true, false>(rows, outs, n, ks);
        case 3: return multi<V, false, true, true>(rows, outs, n, ks);
        case 4: return multi<V, true, false, false>(rows, outs, n, ks);
        case 5: return multi<V, true, false, true>(rows, outs, n, ks);
        case 6: return multi<V, true, true, false>(rows, outs, n, ks);
        default: return multi<V, true, true, true>(rows, outs, n, ks);
    }
}

// The four filters, over the kernel's float or double taps.
template <class V>
[[gnu::always_inline]] inline void span_f_impl(const float* in, float* out, int n, const Kernel1D& k) {
    span<V>(in, out, n, k.taps.data(), k.radius, k.symmetry == KernelSymmetry::even);
}
template <class V>
[[gnu::always_inline]] inline void across_f_impl(const float* const* rows, float* out, int n,
                                                 const Kernel1D& k) {
    across<V>(rows, out, n, k.taps.data(), k.radius, k.symmetry == KernelSymmetry::even);
}
template <class V>
[[gnu::always_inline]] inline void span_d_impl(const double* in, double* out, int n,
                                               const Kernel1D& k) {
    span<V>(in, out, n, k.taps64.data(), k.radius, k.symmetry == KernelSymmetry::even);
}
template <class V>
[[gnu::always_inline]] inline void across_d_impl(const double* const* rows, double* out, int n,
                                                 const Kernel1D& k) {
    across<V>(rows, out, n, k.taps64.data(), k.radius, k.symmetry == KernelSymmetry::even);
}

// Each at every width of the build (simd.h). The 16-float and x86-64-v3
// code do the same operations per output, hence give the same values.
GFX_METRICS_KERNEL(span_f, void, (const float* in, float* out, int n, const Kernel1D& k),
                   (in, out, n, k), simd::V16, simd::V8, simd::V1)
GFX_METRICS_KERNEL(across_f, void, (const float* const* rows, float* out, int n, const Kernel1D& k),
                   (rows, out, n, k), simd::V16, simd::V8, simd::V1)
GFX_METRICS_KERNEL(span_d, void, (const double* in, double* out, int n, const Kernel1D& k),
                   (in, out, n, k), simd::D8, simd::D4, simd::D1)
GFX_METRICS_KERNEL(across_d, void, (const double* const* rows, double* out, int n, const Kernel1D& k),
                   (rows, out, n, k), simd::D8, simd::D4, simd::D1)
GFX_METRICS_KERNEL_NARROW(across_multi, void,
                          (const float* const* rows, float* const* outs, int n,
                           const Kernel1D* const* ks, int count),
                          (rows, outs, n, ks, count), simd::V8, simd::V1)

}  // namespace

void filter_span(const float* in, float* out, int n, const Kernel1D& k) { span_f(in, out, n, k); }
void filter_across(const float* const* rows, float* out, int n, const Kernel1D& k) {
    across_f(rows, out, n, k);
}
void filter_span(const double* in, double* out, int n, const Kernel1D& k) { span_d(in, out, n, k); }
void filter_across(const double* const* rows, double* out, int n, const Kernel1D& k) {
    across_d(rows, out, n, k);
}
void filter_across_multi(const float* const* rows, float* const* outs, int n,
                         const Kernel1D* const* ks, int count) {
    across_multi(rows, outs, n, ks, count);
}

}  // namespace gfx::grade
