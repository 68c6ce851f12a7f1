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
#include <bit>
#include <cmath>
#include <cstdint>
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

namespace {

// Natural log of a positive, normal float, by table: x = 2^e (1 + u), u in
// [0, 1), and log(1 + u) interpolated linearly between 1024 exact samples.
// The interpolation error is below 1.2e-7 (h^2 / 8 max |f''|, h = 1/1024),
// under a float's own rounding; the log-average of a frame then costs a few
// cycles a pixel instead of a library call (bench/hdr: the frame is bound by
// memory, not by logs).
double fast_log(float x) {
    static const std::vector<double> table = [] {
        std::vector<double> t(1025);
        for (std::size_t i = 0; i <= 1024; ++i) t[i] = std::log1p(static_cast<double>(i) / 1024.0);
        return t;
    }();
    const auto bits = std::bit_cast<std::uint32_t>(x);
    const int e = static_cast<int>(bits >> 23) - 127;
    const std::uint32_t mantissa = bits & 0x7fffffu;
    const std::uint32_t i = mantissa >> 13;                                  // top 10 bits
    const double t = static_cast<double>(mantissa & 0x1fffu) * (1.0 / 8192.0);  // the rest
    return e * 0.69314718055994530942 + table[i] + t * (table[i + 1] - table[i]);
}

}  // namespace

float log_average_luminance(const ImageRgbF& radiance) {
    if (radiance.empty()) return 0.0f;
    // Summed in double (a sum of millions of logs loses digits in float),
    // in four partial sums so that the additions do not wait on each other.
    const std::vector<RgbF>& px = radiance.pixels();
    double sum[4] = {0, 0, 0, 0};
    std::size_t i = 0;
    for (; i + 4 <= px.size(); i += 4)
        for (std::size_t k = 0; k < 4; ++k)
            sum[k] += fast_log(log_average_delta + std::max(0.0f, luminance(px[i + k])));
    for (; i < px.size(); ++i) sum[0] += fast_log(log_average_delta + std::max(0.0f, luminance(px[i])));
    const double mean = (sum[0] + sum[1] + sum[2] + sum[3]) / static_cast<double>(px.size());
    return static_cast<float>(std::exp(mean));
}

ImageRgbF reinhard(ImageRgbF radiance, float key, float white, float log_average) {
    // key / L_avg; L_avg >= delta > 0 for any image the given code passes.
    const float scale = log_average > 0.0f && key > 0.0f ? key / log_average : 0.0f;
    // 1 / L_white^2: 0 for an infinite white point (the simple operator).
    const float inv_white2 = std::isfinite(white) && white > 0.0f ? 1.0f / (white * white) : 0.0f;
    // In place: `radiance` is this function's own copy (or the caller's, moved in).
    for (RgbF& c : radiance.pixels()) {
        const float lw = luminance(c);
        const float l = scale * lw;
        // L_d / L_w = scale (1 + L / L_white^2) / (1 + L): one division, none by L_w.
        const float ratio = scale * (1.0f + l * inv_white2) / (1.0f + l);
        // Colour ratios kept: every channel scaled by L_d / L_w; black stays black.
        c = lw > 0.0f ? c * ratio : RgbF(0.0f);
    }
    return radiance;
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

ImageRgbF add_glow(ImageRgbF radiance, float threshold, float sigma, float strength, int scale) {
    // The bright part is never clamped: a pixel at 1e5 glows 1e5 times more
    // than one just over the threshold. Two passes over the full image, not
    // five: the bright pass is fused into the box downsampling, the bilinear
    // upsampling into the final sum. Each computes what downsample_box and
    // upsample_bilinear (given.cpp) would, in the same order.
    const int w = radiance.width(), h = radiance.height();
    if (scale <= 1) {
        const ImageRgbF glow = gaussian_blur(bright_pass(radiance, threshold), sigma);
        for (std::size_t i = 0; i < radiance.pixels().size(); ++i)
            radiance.pixels()[i] += strength * glow.pixels()[i];
        return radiance;
    }
    const int sw = (w + scale - 1) / scale, sh = (h + scale - 1) / scale;
    ImageRgbF small(sw, sh);
    for (int sy = 0; sy < sh; ++sy) {
        RgbF* acc = &small.at(0, sy);  // starts at 0; summed row by row, as downsample_box does
        const int y0 = sy * scale, y1 = std::min(h, y0 + scale);
        for (int y = y0; y < y1; ++y) {
            const RgbF* row = &radiance.at(0, y);
            for (int sx = 0, x = 0; sx < sw; ++sx)  // block by block: no division per pixel
                for (const int x1 = std::min(w, x + scale); x < x1; ++x)
                    acc[sx] += glm::max(row[x] - threshold, RgbF(0.0f));
        }
        for (int sx = 0; sx < sw; ++sx) {
            const int count = (std::min(w, (sx + 1) * scale) - sx * scale) * (y1 - y0);
            acc[sx] = acc[sx] / static_cast<float>(count);
        }
    }
    const ImageRgbF blurred = gaussian_blur(small, sigma / static_cast<float>(scale));

    const float inv = 1.0f / static_cast<float>(scale);
    std::vector<int> xa(static_cast<std::size_t>(w)), xb(xa.size());
    std::vector<float> xt(xa.size());
    for (int x = 0; x < w; ++x) {
        const float sx = std::clamp((static_cast<float>(x) + 0.5f) * inv - 0.5f, 0.0f, static_cast<float>(sw - 1));
        const int a = static_cast<int>(sx);
        xa[static_cast<std::size_t>(x)] = a;
        xb[static_cast<std::size_t>(x)] = std::min(a + 1, sw - 1);
        xt[static_cast<std::size_t>(x)] = sx - static_cast<float>(a);
    }
    for (int y = 0; y < h; ++y) {
        const float sy = std::clamp((static_cast<float>(y) + 0.5f) * inv - 0.5f, 0.0f, static_cast<float>(sh - 1));
        const int ya = static_cast<int>(sy), yb = std::min(ya + 1, sh - 1);
        const float ty = sy - static_cast<float>(ya);
        const RgbF* ra = &blurred.at(0, ya);
        const RgbF* rb = &blurred.at(0, yb);
        RgbF* o = &radiance.at(0, y);  // in place
        for (int x = 0; x < w; ++x) {
            const std::size_t i = static_cast<std::size_t>(x);
            const RgbF top = ra[xa[i]] + xt[i] * (ra[xb[i]] - ra[xa[i]]);
            const RgbF bottom = rb[xa[i]] + xt[i] * (rb[xb[i]] - rb[xa[i]]);
            o[x] += strength * (top + ty * (bottom - top));
        }
    }
    return radiance;
}

ImageRgbF vignette(ImageRgbF radiance, float fov) {
    if (!(fov > 0.0f)) return radiance;
    const int w = radiance.width(), h = radiance.height();
    const double f = (h / 2.0) / std::tan(fov / 2.0);
    const double cx = (w - 1) / 2.0, cy = (h - 1) / 2.0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const double d2 = ((x - cx) * (x - cx) + (y - cy) * (y - cy)) / (f * f);
            // cos^4(theta) with tan(theta) = d / f.
            const double c4 = 1.0 / ((1.0 + d2) * (1.0 + d2));
            radiance.at(x, y) *= static_cast<float>(c4);
        }
    return radiance;
}

}  // namespace hdr
