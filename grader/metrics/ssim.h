#pragma once
// SSIM, the structural similarity index of Wang, Bovik, Sheikh and Simoncelli,
// "Image Quality Assessment: From Error Visibility to Structural Similarity",
// IEEE TIP 13(4), 2004. For two grey images x and y, at every window position
//
//   SSIM = (2 mu_x mu_y + C1) (2 sigma_xy + C2) / ((mu_x^2 + mu_y^2 + C1) (sigma_x^2 + sigma_y^2 +
//   C2))
//
// with C1 = (K1 L)^2, C2 = (K2 L)^2, K1 = 0.01, K2 = 0.03, L the data range,
// and the means, variances and covariance weighted by an 11x11 circular
// Gaussian window of sigma 1.5 normalised to sum 1 (the paper's section
// III-C). The variances are the weighted population ones (no N / (N - 1)).
// The result is the mean over the window positions that lie wholly inside the
// image (no padding), which is what scikit-image's
// structural_similarity(gaussian_weights=True, sigma=1.5,
// use_sample_covariance=False, data_range=1) returns: it filters with
// reflected borders and then crops the (11 - 1) / 2 = 5 pixels on each side
// that the border touched.
//
// Images smaller than the window: the window shrinks to the largest odd size
// that fits (same sigma, renormalised), down to 1x1, where SSIM reduces to
// the luminance term alone.
#include <gfx/image.h>

#include <functional>
#include <memory>

namespace gfx::grade {

using ImageF = gfx::Image<float>;

struct SsimOptions {
    double sigma = 1.5;
    int radius = 5;  // scikit-image: int(truncate * sigma + 0.5) with truncate 3.5
    double k1 = 0.01;
    double k2 = 0.03;
    double data_range = 1.0;
};

// Mean SSIM of two grey images of the same size (throws std::invalid_argument
// otherwise; compare_images checks sizes first and says which).
double ssim(const ImageF& x, const ImageF& y, const SsimOptions& options = {});

// Rec. 709 luma weights on the given (not linearised) values, the grey image
// that SSIM is computed on: Y = 0.2126 R + 0.7152 G + 0.0722 B.
ImageF luminance(const ImageRgbF& image);

// SSIM of two grey images fed a row at a time (the same result as ssim()):
// push() rows 0 .. height - 1 of both, then mean().
class SsimStream {
  public:
    SsimStream(int width, int height, const SsimOptions& options = {});
    ~SsimStream();
    SsimStream(const SsimStream&) = delete;
    SsimStream& operator=(const SsimStream&) = delete;
    // The next row of x and of y, width values each.
    void push(const float* x, const float* y);
    // Mean SSIM once every row is in.
    double mean() const;

  private:
    struct State;
    std::unique_ptr<State> s_;
};

namespace detail {
// ssim() on two w x h grey images made row by row, so that neither is
// stored whole: rows(s, x, y) writes row s of each into x[0, w) and y[0, w).
// The same result as ssim() on the stored images.
using SsimRows = std::function<void(int row, float* x, float* y)>;
double ssim_rows(int w, int h, const SsimRows& rows, const SsimOptions& options = {});
}  // namespace detail

}  // namespace gfx::grade
