/* tonemap.cpp: showing high dynamic range radiance on a low dynamic range
   screen. The reference solution.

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

#include "given.h"
#include "hdr.h"

namespace hdr {

float apply_response(float exposure, const Response& f) {
    // !(x > 0) also catches NaN: no light, or no meaningful light, is black.
    if (!(exposure > 0.0f)) return 0.0f;
    const float x = std::min(exposure, 1.0f);
    switch (f.kind) {
    case Response::Kind::gamma22:
        return std::pow(x, 1.0f / 2.2f);
    case Response::Kind::srgb:
        return gfx::srgb_encode(x);
    case Response::Kind::table: {
        const std::size_t n = f.table.size();
        if (n < 2) return n == 1 ? f.table[0] : x;
        const float s = x * static_cast<float>(n - 1);
        const std::size_t i = std::min(static_cast<std::size_t>(s), n - 2);
        const float t = s - static_cast<float>(i);
        return f.table[i] + t * (f.table[i + 1] - f.table[i]);
    }
    }
    return 0.0f;
}

ImageRgbF expose(const ImageRgbF& radiance, float t, const Response& f) {
    ImageRgbF out(radiance.width(), radiance.height());
    for (std::size_t i = 0; i < radiance.pixels().size(); ++i) {
        const RgbF& e = radiance.pixels()[i];
        out.pixels()[i] = {apply_response(e.r * t, f), apply_response(e.g * t, f),
                           apply_response(e.b * t, f)};
    }
    return out;
}

float log_average_luminance(const ImageRgbF& radiance) {
    if (radiance.empty()) return 0.0f;
    // In double: a sum of millions of logs loses digits in float.
    double sum = 0.0;
    for (const RgbF& p : radiance.pixels())
        sum += std::log(static_cast<double>(log_average_delta) + std::max(0.0f, luminance(p)));
    return static_cast<float>(std::exp(sum / static_cast<double>(radiance.pixels().size())));
}

ImageRgbF reinhard(const ImageRgbF& radiance, float key, float white, float log_average) {
    ImageRgbF out(radiance.width(), radiance.height());
    // key / L_avg; L_avg >= delta > 0 for any image the given code passes.
    const float scale = log_average > 0.0f ? key / log_average : 0.0f;
    // 1 / L_white^2: 0 for an infinite white point (the simple operator).
    const float inv_white2 = std::isfinite(white) && white > 0.0f ? 1.0f / (white * white) : 0.0f;
    for (std::size_t i = 0; i < radiance.pixels().size(); ++i) {
        const RgbF& c = radiance.pixels()[i];
        const float lw = luminance(c);
        if (!(lw > 0.0f) || !(scale > 0.0f)) {
            out.pixels()[i] = RgbF(0.0f);
            continue;
        }
        const float l = scale * lw;
        const float ld = l * (1.0f + l * inv_white2) / (1.0f + l);
        // Colour ratios kept: every channel scaled by L_d / L_w.
        out.pixels()[i] = c * (ld / lw);
    }
    return out;
}

float adapt_luminance(float adapted, float target, float dt, float tau) {
    if (!(tau > 0.0f) || !(adapted > 0.0f)) return target;
    const float k = 1.0f - std::exp(-dt / tau);
    return std::exp(std::log(adapted) + k * (std::log(target) - std::log(adapted)));
}

ImageRgbF gaussian_blur(const ImageRgbF& image, float sigma) {
    if (!(sigma > 0.0f) || image.empty()) return image;
    const int radius = static_cast<int>(std::ceil(3.0f * sigma));
    std::vector<float> weights(static_cast<std::size_t>(2 * radius + 1));
    double total = 0.0;
    for (int k = -radius; k <= radius; ++k) {
        const double wk = std::exp(-0.5 * (k * k) / (double(sigma) * sigma));
        weights[static_cast<std::size_t>(k + radius)] = static_cast<float>(wk);
        total += wk;
    }
    for (float& wk : weights) wk = static_cast<float>(wk / total);

    const int w = image.width(), h = image.height();
    // Horizontal pass into `across`, then vertical into `out`; edges clamped.
    ImageRgbF across(w, h), out(w, h);
    std::vector<RgbF> padded(static_cast<std::size_t>(w + 2 * radius));
    for (int y = 0; y < h; ++y) {
        const RgbF* row = &image.at(0, y);
        for (int i = 0; i < w + 2 * radius; ++i)
            padded[static_cast<std::size_t>(i)] = row[std::clamp(i - radius, 0, w - 1)];
        RgbF* o = &across.at(0, y);
        for (int x = 0; x < w; ++x) {
            RgbF sum(0.0f);
            const RgbF* p = &padded[static_cast<std::size_t>(x)];
            for (std::size_t k = 0; k < weights.size(); ++k) sum += weights[k] * p[k];
            o[x] = sum;
        }
    }
    // Vertical pass row by row (each output row a weighted sum of input
    // rows), so that memory is read in order.
    for (int y = 0; y < h; ++y) {
        RgbF* o = &out.at(0, y);
        std::fill(o, o + w, RgbF(0.0f));
        for (int k = -radius; k <= radius; ++k) {
            const float wk = weights[static_cast<std::size_t>(k + radius)];
            const RgbF* src = &across.at(0, std::clamp(y + k, 0, h - 1));
            for (int x = 0; x < w; ++x) o[x] += wk * src[x];
        }
    }
    return out;
}

ImageRgbF bright_pass(const ImageRgbF& radiance, float threshold) {
    ImageRgbF out(radiance.width(), radiance.height());
    for (std::size_t i = 0; i < radiance.pixels().size(); ++i)
        out.pixels()[i] = glm::max(radiance.pixels()[i] - threshold, RgbF(0.0f));
    return out;
}

ImageRgbF add_glow(const ImageRgbF& radiance, float threshold, float sigma, float strength,
                   int scale) {
    // The bright part is never clamped: a pixel at 1e5 glows 1e5 times more
    // than one just over the threshold.
    const ImageRgbF small = downsample_box(bright_pass(radiance, threshold), scale);
    const ImageRgbF blurred = gaussian_blur(small, sigma / static_cast<float>(scale));
    const ImageRgbF glow = upsample_bilinear(blurred, radiance.width(), radiance.height(), scale);
    ImageRgbF out(radiance.width(), radiance.height());
    for (std::size_t i = 0; i < out.pixels().size(); ++i)
        out.pixels()[i] = radiance.pixels()[i] + strength * glow.pixels()[i];
    return out;
}

ImageRgbF vignette(const ImageRgbF& radiance, float fov) {
    if (!(fov > 0.0f)) return radiance;
    const int w = radiance.width(), h = radiance.height();
    const double f = (h / 2.0) / std::tan(fov / 2.0);
    const double cx = (w - 1) / 2.0, cy = (h - 1) / 2.0;
    ImageRgbF out(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const double d2 = ((x - cx) * (x - cx) + (y - cy) * (y - cy)) / (f * f);
            // cos^4(theta) with tan(theta) = d / f.
            const double c4 = 1.0 / ((1.0 + d2) * (1.0 + d2));
            out.at(x, y) = radiance.at(x, y) * static_cast<float>(c4);
        }
    return out;
}

}  // namespace hdr
