#pragma once
// Separable 1D convolution on rows of float samples: the one inner loop that
// SSIM and FLIP spend their time in. Every 2D filter they use is a product of
// two 1D kernels (or a sum of such products), so an r-radius filter costs
// 2 (2r + 1) multiply-adds per pixel instead of (2r + 1)^2.
//
// Kernels are even (k(-j) = k(j)) or odd (k(-j) = -k(j)); the loops fold the
// two halves so each pair of taps costs one multiply. Loops run over x
// innermost, with the taps outside, so that the compiler vectorises them.
#include <vector>

namespace gfx::grade {

enum class KernelSymmetry { even, odd };

struct Kernel1D {
    int radius = 0;
    std::vector<float> taps;     // 2 radius + 1 weights; taps[radius + j] weighs offset j
    std::vector<double> taps64;  // the same in double, where made (gaussian_kernel)
    KernelSymmetry symmetry = KernelSymmetry::even;
    float at(int j) const { return taps[static_cast<std::size_t>(radius + j)]; }
};

// exp(-x^2 / (2 sigma^2)) on [-radius, radius], normalised to sum 1.
Kernel1D gaussian_kernel(double sigma, int radius);

// out[x] = sum_j k(j) in[x + j] for x in [0, n): `in` must be readable from
// in[-radius] to in[n - 1 + radius] (a padded row, or the valid part of one).
void filter_span(const float* in, float* out, int n, const Kernel1D& k);

// out[x] = sum_j k(j) rows[radius + j][x] for x in [0, n): the vertical pass,
// given one pointer per tap (the caller clamps or offsets row indices).
void filter_across(const float* const* rows, float* out, int n, const Kernel1D& k);

// Several kernels of one radius over the same rows, in one sweep that loads
// each input value once: outs[i] gets what filter_across with ks[i] would
// give (the same operations in the same order). count is 2 or 3.
void filter_across_multi(const float* const* rows, float* const* outs, int n,
                         const Kernel1D* const* ks, int count);

// The same in double precision, with taps64 (SSIM: its variances are
// differences of nearly equal sums, which float would blur by ~1e-7
// against a constant of 9e-4).
void filter_span(const double* in, double* out, int n, const Kernel1D& k);
void filter_across(const double* const* rows, double* out, int n, const Kernel1D& k);
// (Each of these runs on the path that vector_path() names: vector_path.h.)

}  // namespace gfx::grade
