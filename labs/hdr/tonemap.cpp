/* tonemap.cpp: showing high dynamic range radiance on a low dynamic range
   screen. This is the file you edit.

   Radiance in this lab spans up to twelve orders of magnitude (a sun of 1e5
   beside shadows of 1e-3); a screen shows about two. Four ways to bring one
   to the other, each graded by its own cases (`--case hdr.<task>`):

   1. hdr.exposure: a camera. Exposure X = E t (radiance times exposure
      time), then the response curve Z = f(X) clamped to [0, 1] (Debevec &
      Malik 1997, section 2): gamma 2.2, Z = X^(1/2.2); sRGB (IEC 61966-2-1,
      gfx::srgb_encode); or a tabulated camera curve, linear between samples.
   2. hdr.reinhard: Reinhard et al. 2002, "Photographic Tone Reproduction
      for Digital Images": the log-average luminance
          L_avg = exp( (1/N) sum log(delta + L_w(x, y)) ),  delta = 1e-6   (eq. 1)
      sets the scene's key; L = (a / L_avg) L_w maps it to the key value a
      (eq. 2); L_d = L (1 + L / L_white^2) / (1 + L) compresses (eq. 4);
      colour is kept by scaling RGB by L_d / L_w.
   3. hdr.auto_exposure: the eye adapts over time: adapted luminance moves
      toward L_avg exponentially with time constant tau, in log space.
   4. hdr.blur, hdr.glow, hdr.vignette: effects of a real lens, applied in
      HDR, before tone mapping. A glow (bloom) spreads the light of bright
      parts only: threshold in HDR, blur the excess with a Gaussian, add it
      back. Clamping to [0, 1] first would make a 1e5 sun glow no more than a
      white wall. Natural vignetting darkens the corners by cos^4 of the
      angle off axis.
*/
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <glm/common.hpp>

#include <gfx/todo.h>

#include "given.h"
#include "hdr.h"

namespace hdr {

float apply_response(float exposure, const Response& f) {
    // TODO hdr.exposure: the response curve Z = f(X) of a camera.
    //  - X <= 0 or NaN gives 0; clamp X to at most 1 (the sensor saturates).
    //  - gamma22: Z = X^(1 / 2.2).   srgb: Z = gfx::srgb_encode(X).
    //  - table (n = f.table.size() >= 2 samples at X_i = i / (n - 1)): with
    //    s = X (n - 1), i = min(floor(s), n - 2), t = s - i:
    //        Z = table[i] + t (table[i + 1] - table[i])   (linear between samples).
    // (Debevec & Malik 1997, section 2: Z = f(E dt).) Stub: Z = X, no curve.
    GFX_TODO("hdr.exposure");
    (void)f;
    return std::clamp(exposure, 0.0f, 1.0f);
}

ImageRgbF expose(const ImageRgbF& radiance, float t, const Response& f) {
    // TODO hdr.exposure: every channel c of every pixel becomes
    // apply_response(c * t, f). Returns values already encoded by f, in [0, 1].
    // Stub: the radiance as it is (the given code clamps it).
    GFX_TODO("hdr.exposure");
    (void)t;
    (void)f;
    return radiance;
}

float log_average_luminance(const ImageRgbF& radiance) {
    // TODO hdr.reinhard: Reinhard et al. 2002, equation 1:
    //     L_avg = exp( (1 / N) sum over pixels of log(log_average_delta + L_w) )
    // with L_w = luminance(pixel) (hdr.h) and N the pixel count; 0 for an
    // empty image. Sum in double: millions of logs lose digits in float.
    // Stub: 1.
    GFX_TODO("hdr.reinhard");
    (void)radiance;
    return 1.0f;
}

ImageRgbF reinhard(ImageRgbF radiance, float key, float white, float log_average) {
    // TODO hdr.reinhard: the photographic operator, per pixel with L_w its luminance:
    //     L   = (key / log_average) L_w                       (equation 2)
    //     L_d = L (1 + L / white^2) / (1 + L)                 (equation 4)
    // and the output colour = pixel * (L_d / L_w), which keeps its hue.
    //  - white = +infinity (or not finite, or <= 0): the 1 / white^2 term is 0,
    //    L_d = L / (1 + L) (equation 3).
    //  - L_w <= 0, key <= 0 or log_average <= 0: the pixel is black (0, 0, 0);
    //    never divide by 0.
    // Returns linear display values, not clamped (the given code clamps and
    // encodes to sRGB). `radiance` is your own copy: change its pixels and
    // return it. Stub: the radiance unchanged.
    GFX_TODO("hdr.reinhard");
    (void)key;
    (void)white;
    (void)log_average;
    return radiance;
}

float adapt_luminance(float adapted, float target, float dt, float tau) {
    // TODO hdr.auto_exposure: one frame (dt seconds) of exponential adaptation
    // with time constant tau, in log space:
    //     k = 1 - exp(-dt / tau)
    //     adapted' = exp( log(adapted) + k (log(target) - log(adapted)) )
    // tau <= 0 or adapted <= 0: return target (adapt at once).
    // Stub: adapts at once.
    GFX_TODO("hdr.auto_exposure");
    (void)adapted;
    (void)dt;
    (void)tau;
    return target;
}

ImageRgbF gaussian_blur(const ImageRgbF& image, float sigma) {
    // TODO hdr.blur: a separable Gaussian on HDR values (never clamp them).
    //  - radius r = ceil(3 sigma); weights w_k = exp(-k^2 / (2 sigma^2)) for
    //    k = -r .. r, divided by their sum (so a constant image stays constant
    //    and the total energy is kept).
    //  - a horizontal pass, then a vertical pass on its result; a tap beyond
    //    the border reads the edge pixel (clamp the coordinate).
    //  - sigma <= 0 (or NaN): return the image unchanged.
    // Stub: no blur.
    GFX_TODO("hdr.blur");
    (void)sigma;
    return image;
}

ImageRgbF bright_pass(const ImageRgbF& radiance, float threshold) {
    // TODO hdr.glow: per channel, max(0, c - threshold), in HDR (a sun at 1e5
    // keeps 1e5 - threshold). Stub: nothing is bright.
    GFX_TODO("hdr.glow");
    (void)threshold;
    return ImageRgbF(radiance.width(), radiance.height());
}

ImageRgbF add_glow(ImageRgbF radiance, float threshold, float sigma, float strength, int scale) {
    // TODO hdr.glow: the glow of the bright parts, added back:
    //     bright  = bright_pass(radiance, threshold)
    //     small   = downsample_box(bright, scale)            (given.h)
    //     blurred = gaussian_blur(small, sigma / scale)
    //     glow    = upsample_bilinear(blurred, w, h, scale)  (given.h)
    //     out     = radiance + strength * glow
    // Blurring a smaller image with a smaller sigma is the HDR talk's trick: the
    // same glow (nearly) for scale^2 less work. Stub: no glow.
    GFX_TODO("hdr.glow");
    (void)threshold;
    (void)sigma;
    (void)strength;
    (void)scale;
    return radiance;
}

ImageRgbF vignette(ImageRgbF radiance, float fov) {
    // TODO hdr.vignette: natural vignetting (the cos^4 law). With the image
    // centre (cx, cy) = ((w - 1) / 2, (h - 1) / 2), d^2 = (x - cx)^2 + (y - cy)^2
    // in pixels, and the focal length f = (h / 2) / tan(fov / 2) in pixels:
    //     out = radiance * cos^4(theta) = radiance / (1 + d^2 / f^2)^2.
    // Compute the factor in double. fov <= 0: return the image unchanged.
    // Stub: no vignette.
    GFX_TODO("hdr.vignette");
    (void)fov;
    return radiance;
}

}  // namespace hdr
