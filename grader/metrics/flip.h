#pragma once
// FLIP, the image difference evaluator of Andersson, Nilsson, Akenine-Moller,
// Oskarsson, Astrom and Fairchild, "FLIP: A Difference Evaluator for
// Alternating Images", HPG 2020, and its HDR extension by Andersson, Nilsson,
// Shirley and Akenine-Moller, "Visualizing Errors in Rendered High Dynamic
// Range Images", Eurographics 2021. It gives, per pixel, a value in [0, 1]
// for how visible the difference is when one flips between the two images
// at a given viewing distance (pixels per degree of visual angle).
//
// LDR-FLIP, on sRGB-encoded images in [0, 1]:
//  colour: sRGB -> linear RGB -> XYZ (D65) -> YCxCz (Y = 116 Y/Yn - 16,
//    Cx = 500 (X/Xn - Y/Yn), Cz = 200 (Y/Yn - Z/Zn)); each channel filtered
//    by its contrast sensitivity function as a spatial filter,
//    s(x) = a1 sqrt(pi / b1) exp(-pi^2 x^2 / b1) + a2 sqrt(pi / b2) exp(-pi^2 x^2 / b2)
//    with x in degrees, (a1, b1, a2, b2) = (1, 0.0047, 0, -) achromatic,
//    (1, 0.0053, 0, -) red-green, (34.1, 0.04, 13.5, 0.025) blue-yellow,
//    sampled on a (2r + 1)^2 grid, r = ceil(3 sqrt(b_max / (2 pi^2)) ppd),
//    normalised to sum 1; back to linear RGB and clamped to [0, 1]; to
//    CIELAB, Hunt-adjusted (a, b scaled by 0.01 L); the HyAB distance
//    |dL| + ||(da, db)||, raised to q_c = 0.7, and remapped to [0, 1] with
//    p_c = 0.4, p_t = 0.95 against c_max = HyAB(green, blue)^q_c: errors
//    below p_c c_max map linearly onto [0, p_t], the rest onto [p_t, 1].
//  features: on the achromatic value (Y + 16) / 116 = Y/Yn, edges and points
//    from the first and second derivatives of a Gaussian of sd = 0.5 w ppd,
//    w = 0.082 degrees, radius ceil(3 sd), the positive and negative weights
//    each normalised to +-1; per pixel the norm of the x and y responses;
//    e_f = (max(| |E_ref| - |E_test| |, | |P_ref| - |P_test| |) / sqrt 2)^q_f,
//    q_f = 0.5.
//  FLIP = e_c^(1 - e_f).
// Borders repeat the edge pixel. Every 2D filter here is a product of 1D
// Gaussians (the blue-yellow one a sum of two such products), so each is two
// 1D passes, which changes nothing but the cost.
//
// LDR-FLIP treats its two inputs alike, and every difference in it is
// symmetric (HyAB is a distance, the feature term an absolute difference), so
// FLIP(a, b) = FLIP(b, a) for LDR images. HDR-FLIP is not symmetric: its
// exposure range comes from the reference alone.
//
// HDR-FLIP, on linear radiance (negative values clipped to 0): tone-map both
// images at N exposures 2^c, c from c_start to c_stop in equal steps, with a
// rational tone curve T(x) = (k0 x^2 + k1 x + k2) / (k3 x^2 + k4 x + k5)
// (ACES by default, Narkowicz's fit with the 0.6 pre-exposure folded in),
// clamped to [0, 1]; take LDR-FLIP of each pair and the per-pixel maximum.
// The range, from the reference's luminance Y (Rec. 709 weights):
// c_start = log2(x_max / max Y), c_stop = log2(x_max / median Y), where
// T(x_max) = 0.85, and N = max(2, ceil(c_stop - c_start)). Where the median
// is 0 (most of the image black) we take the median of the positive
// luminances instead, so that the range stays finite; an all-black reference
// gives c_start = c_stop = 0. N is capped at FlipOptions::max_exposures.
#include <gfx/image.h>

#include <memory>
#include <optional>

namespace gfx::grade {

using ImageF = gfx::Image<float>;

// Pixels per degree of visual angle for a monitor `width_m` wide showing
// `resolution_px` pixels across, seen from `distance_m`.
double pixels_per_degree(double distance_m, double width_m, double resolution_px);
// The paper's default observer: 0.7 m from a 0.7 m wide 3840-pixel monitor, ~67.02.
double default_pixels_per_degree();

enum class ToneMapper { aces, hable, reinhard };
const char* tone_mapper_name(ToneMapper t);

struct ExposureRange {
    double start = 0;  // exposure compensation, in stops
    double stop = 0;
    int count = 2;
};

struct FlipOptions {
    double pixels_per_degree = default_pixels_per_degree();
    ToneMapper tone_mapper = ToneMapper::aces;  // HDR only
    int max_exposures = 64;                     // HDR only
    std::optional<ExposureRange> exposures;     // HDR only; default from the reference
};

// LDR-FLIP map of two sRGB-encoded images (values clamped to [0, 1]) of the
// same size. Throws std::invalid_argument on a size mismatch.
ImageF flip_ldr(const ImageRgbF& test, const ImageRgbF& reference,
                double pixels_per_degree = default_pixels_per_degree());

// HDR-FLIP map of two linear-radiance images of the same size.
ImageF flip_hdr(const ImageRgbF& test, const ImageRgbF& reference, const FlipOptions& options = {});

// The exposure range HDR-FLIP uses for this reference (see above).
ExposureRange flip_exposure_range(const ImageRgbF& reference, ToneMapper tone_mapper,
                                  int max_exposures = 64);

// T(x) clamped to [0, 1] for an exposure-compensated, non-negative value.
float tone_map(float x, ToneMapper tone_mapper);

// In place, each of n values (n a multiple of 16) scaled by `scale`,
// tone-mapped by T and sRGB-encoded: srgb_encode(tone_map(scale * v)), to
// ~1e-7 (vector pow).
void tone_map_srgb_row(float* values, int n, float scale, ToneMapper tone_mapper);

namespace detail {
// How the rows fed to a FlipStream become linear RGB in [0, 1]: sRGB
// decoding (LDR-FLIP), or exposure scaling and a tone curve
// (k0 x^2 + k1 x + k2) / (k3 x^2 + k4 x + k5) (one HDR-FLIP exposure).
struct FlipTransfer {
    bool srgb = true;
    float scale = 1.0f;
    float k[6] = {};
};
}  // namespace detail

// LDR-FLIP of two images fed a row at a time, so that a caller that reads
// its images row by row anyway (compare.cpp) needs neither a planar copy
// nor a second pass: push() source rows 0, 1, ... of both images, then
// pop() every map row that those rows completed (row y needs the source rows
// down to y + R, R the filters' radius, ~10 pixels at the default ppd). The
// map values equal flip_ldr's.
class FlipStream {
  public:
    FlipStream(int width, int height, double pixels_per_degree = default_pixels_per_degree());
    FlipStream(int width, int height, double pixels_per_degree, const detail::FlipTransfer& transfer);
    ~FlipStream();
    FlipStream(const FlipStream&) = delete;
    FlipStream& operator=(const FlipStream&) = delete;

    // Row length of the rows pushed and popped: the width rounded up to 16.
    int padded_width() const;
    // The next source row of each image, as three planar rows (R, G, B) of
    // padded_width() sRGB-encoded values, the lanes past the width 0.
    void push(const float* const* test_rgb, const float* const* reference_rgb);
    // The next finished map row, if the rows pushed so far complete one: its
    // index and padded_width() values (valid until the next push or pop).
    bool pop(int& row, const float*& values);

  private:
    struct Pipelines;
    std::unique_ptr<Pipelines> p_;
};

}  // namespace gfx::grade
