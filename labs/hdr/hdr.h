#pragma once
// The hdr lab's functions: what the student files (tonemap.cpp, lighting.cpp)
// define and what the given code (scenes.cpp, assets.cpp) calls. Radiance is
// linear float RGB (gfx::ImageRgbF), rows from the top; "display" values are
// linear too, in [0, 1] where the screen can show them, and are encoded to 8
// bits once, by the given to_display_8bit.
#include <array>
#include <vector>

#include <glm/vec3.hpp>

#include <gfx/image.h>

namespace hdr {

using gfx::ImageRgbF;
using gfx::RgbF;

// Rec. 709 / sRGB luminance of linear RGB (ITU-R BT.709, the weights of the
// sRGB primaries): the L of every formula in this lab.
inline float luminance(const RgbF& c) { return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b; }

// ---- tonemap.cpp: exposure, response curves, tone mapping, glow, vignette ----

// A camera's response Z = f(X) from exposure X = E t (irradiance times time)
// to a pixel value Z in [0, 1] (Debevec & Malik 1997, section 2).
struct Response {
    enum class Kind { gamma22, srgb, table } kind = Kind::srgb;
    // kind == table: f sampled at X_i = i / (n - 1), i = 0 .. n - 1 (n >= 2),
    // increasing; f is linear between samples, f(X) = table.back() for X >= 1.
    std::vector<float> table;
};

// hdr.exposure: Z = f(X), X = E t, clamped to [0, 1] before f; NaN gives 0.
float apply_response(float exposure, const Response& f);
// hdr.exposure: every channel of every pixel through apply_response(E t):
// an image of display values in [0, 1] (already encoded by f: the given
// code writes them to 8 bits with no further transfer function).
ImageRgbF expose(const ImageRgbF& radiance, float t, const Response& f);

// hdr.reinhard: exp(mean over pixels of log(delta + L)), delta = 1e-6
// (Reinhard et al. 2002, equation 1). 0 for an empty image.
float log_average_luminance(const ImageRgbF& radiance);
inline constexpr float log_average_delta = 1e-6f;
// hdr.reinhard: the photographic operator (Reinhard et al. 2002, equations
// 2 and 4): L = key / L_avg * L_w, L_d = L (1 + L / L_white^2) / (1 + L),
// each colour scaled by L_d / L_w. white = +inf gives L_d = L / (1 + L).
// Returns linear display values (not clamped). Takes the image by value:
// pass std::move(image) where it is not needed after, and the work happens
// in place, with no second frame-sized buffer (bench/hdr).
ImageRgbF reinhard(ImageRgbF radiance, float key, float white, float log_average);

// hdr.auto_exposure: one frame of adaptation of the eye's log-average
// luminance toward the scene's, in log space: with k = 1 - exp(-dt / tau),
// log(adapted') = log(adapted) + k (log(target) - log(adapted)).
// tau = 0 adapts at once (adapted' = target).
float adapt_luminance(float adapted, float target, float dt, float tau);

// hdr.blur: separable Gaussian blur of HDR values, standard deviation sigma
// pixels, radius ceil(3 sigma), weights normalised to sum 1, borders clamped
// to the edge pixel. sigma <= 0 returns the image unchanged.
ImageRgbF gaussian_blur(const ImageRgbF& image, float sigma);
// hdr.glow: the bright part max(0, c - threshold), per channel, in HDR.
ImageRgbF bright_pass(const ImageRgbF& radiance, float threshold);
// hdr.glow: radiance + strength * upsample(blur(downsample(bright_pass))),
// downsampled by `scale` (1, 2, 4 or 8) with the given box filter, blurred
// with sigma / scale, upsampled bilinearly back (the given functions below).
// By value, like reinhard: the glow is added in place.
ImageRgbF add_glow(ImageRgbF radiance, float threshold, float sigma, float strength, int scale);

// hdr.vignette: natural vignetting, the cos^4 law: each pixel times
// cos^4(theta) = 1 / (1 + (d / f)^2)^2, d its distance from the image centre
// ((w - 1) / 2, (h - 1) / 2) in pixels, f = (h / 2) / tan(fov / 2) the focal
// length in pixels for vertical field of view fov (radians). fov <= 0: none.
ImageRgbF vignette(ImageRgbF radiance, float fov);  // in place, like reinhard

// ---- lighting.cpp: Fresnel reflection and diffuse irradiance ----------------
// Environment maps are equirectangular (given.h: directions, solid angles,
// lookups, downsampling).

// hdr.fresnel: the weight F = f0 + (1 - f0) (1 - cos_theta)^p, cos_theta =
// V.N clamped to [0, 1] (Schlick 1994 for p = 5).
float fresnel_weight(float cos_theta, float f0, float p);
// hdr.fresnel: the reflected radiance F * env(R), R = 2 (N.V) N - V the
// mirror direction of V (unit, toward the viewer) about the unit normal N.
RgbF fresnel_reflection(const ImageRgbF& env, const glm::vec3& n, const glm::vec3& v, float f0,
                        float p);

// hdr.irradiance_brute: the irradiance map, width x height texels in the
// environment's own layout: at each texel direction n,
//     E(n) = sum over the texels j of env of L_j max(0, n . w_j) dOmega_j
// (given.h: texel_direction, texel_solid_angle). The cost is
// (width x height) x (env texels): the given code passes a downsampled env.
ImageRgbF irradiance_brute(const ImageRgbF& env, int width, int height);

// The 9 spherical-harmonic coefficients of an environment, per colour
// channel: L_00, L_1-1, L_10, L_11, L_2-2, L_2-1, L_20, L_21, L_22.
struct SH9 {
    std::array<RgbF, 9> c{};
};
// hdr.sh: L_lm = sum_j L_j Y_lm(w_j) dOmega_j (Ramamoorthi & Hanrahan 2001,
// equations 3 and 10, the integral as a sum over texels).
SH9 project_sh(const ImageRgbF& env);
// hdr.sh: E(n) from the 9 coefficients (Ramamoorthi & Hanrahan 2001,
// equation 13).
RgbF sh_irradiance(const SH9& sh, const glm::vec3& n);

}  // namespace hdr
