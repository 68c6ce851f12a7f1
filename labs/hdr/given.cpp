#include "given.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <numbers>

#include <gfx/error.h>

namespace hdr {

long long sanitize(ImageRgbF& radiance) {
    long long changed = 0;
    for (RgbF& p : radiance.pixels()) {
        bool bad = false;
        for (int c = 0; c < 3; ++c) {
            // !(v >= 0) is true for NaN as well as for negatives.
            if (!(p[c] >= 0.0f) || std::isinf(p[c])) {
                p[c] = 0.0f;
                bad = true;
            }
        }
        changed += bad ? 1 : 0;
    }
    return changed;
}

void sanitize_with_warning(ImageRgbF& radiance, const std::string& what) {
    if (long long n = sanitize(radiance); n > 0)
        std::cerr << "warning: " << what << ": " << n
                  << " pixel(s) with NaN, Inf or negative radiance set to 0\n";
}

ImageRgbF downsample_box(const ImageRgbF& image, int factor) {
    if (factor <= 1) return image;
    const int w = image.width(), h = image.height();
    const int sw = (w + factor - 1) / factor, sh = (h + factor - 1) / factor;
    ImageRgbF out(sw, sh);
    for (int sy = 0; sy < sh; ++sy) {
        const int y0 = sy * factor, y1 = std::min(h, y0 + factor);
        for (int sx = 0; sx < sw; ++sx) {
            const int x0 = sx * factor, x1 = std::min(w, x0 + factor);
            RgbF sum(0.0f);
            for (int y = y0; y < y1; ++y)
                for (int x = x0; x < x1; ++x) sum += image.at(x, y);
            out.at(sx, sy) = sum / static_cast<float>((x1 - x0) * (y1 - y0));
        }
    }
    return out;
}

ImageRgbF upsample_bilinear(const ImageRgbF& small, int width, int height, int factor) {
    if (factor <= 1) return small;
    ImageRgbF out(width, height);
    const int sw = small.width(), sh = small.height();
    const float inv = 1.0f / static_cast<float>(factor);
    // Per column: the two source columns and the weight, computed once.
    std::vector<int> xa(static_cast<std::size_t>(width)), xb(xa.size());
    std::vector<float> xt(xa.size());
    for (int x = 0; x < width; ++x) {
        const float sx = std::clamp((static_cast<float>(x) + 0.5f) * inv - 0.5f, 0.0f,
                                    static_cast<float>(sw - 1));
        const int a = static_cast<int>(sx);
        xa[static_cast<std::size_t>(x)] = a;
        xb[static_cast<std::size_t>(x)] = std::min(a + 1, sw - 1);
        xt[static_cast<std::size_t>(x)] = sx - static_cast<float>(a);
    }
    for (int y = 0; y < height; ++y) {
        const float sy = std::clamp((static_cast<float>(y) + 0.5f) * inv - 0.5f, 0.0f,
                                    static_cast<float>(sh - 1));
        const int ya = static_cast<int>(sy), yb = std::min(ya + 1, sh - 1);
        const float ty = sy - static_cast<float>(ya);
        const RgbF* ra = &small.at(0, ya);
        const RgbF* rb = &small.at(0, yb);
        RgbF* o = &out.at(0, y);
        for (int x = 0; x < width; ++x) {
            const std::size_t i = static_cast<std::size_t>(x);
            const float tx = xt[i];
            const RgbF top = ra[xa[i]] + tx * (ra[xb[i]] - ra[xa[i]]);
            const RgbF bottom = rb[xa[i]] + tx * (rb[xb[i]] - rb[xa[i]]);
            o[x] = top + ty * (bottom - top);
        }
    }
    return out;
}

gfx::ImageRgba8 to_display_8bit(const ImageRgbF& display) {
    gfx::ImageRgba8 out(display.width(), display.height());
    for (std::size_t i = 0; i < display.pixels().size(); ++i) {
        const RgbF& p = display.pixels()[i];
        out.pixels()[i] = {gfx::to_unorm8(gfx::srgb_encode(p.r)), gfx::to_unorm8(gfx::srgb_encode(p.g)),
                           gfx::to_unorm8(gfx::srgb_encode(p.b)), 255};
    }
    return out;
}

gfx::ImageRgba8 to_8bit(const ImageRgbF& encoded) {
    gfx::ImageRgba8 out(encoded.width(), encoded.height());
    for (std::size_t i = 0; i < encoded.pixels().size(); ++i) {
        const RgbF& p = encoded.pixels()[i];
        out.pixels()[i] = {gfx::to_unorm8(p.r), gfx::to_unorm8(p.g), gfx::to_unorm8(p.b), 255};
    }
    return out;
}

glm::vec3 texel_direction(int x, int row, int width, int height) {
    const double pi = std::numbers::pi;
    const double phi = 2.0 * pi * (x + 0.5) / width;
    const double theta = pi * (row + 0.5) / height;
    return {static_cast<float>(std::sin(theta) * std::sin(phi)), static_cast<float>(std::cos(theta)),
            static_cast<float>(std::sin(theta) * std::cos(phi))};
}

double texel_solid_angle(int row, int width, int height) {
    const double pi = std::numbers::pi;
    const double t0 = pi * row / height, t1 = pi * (row + 1) / height;
    return (2.0 * pi / width) * (std::cos(t0) - std::cos(t1));
}

RgbF sample_env(const ImageRgbF& env, const glm::vec3& dir) {
    const double pi = std::numbers::pi;
    const double len = std::sqrt(double(dir.x) * dir.x + double(dir.y) * dir.y + double(dir.z) * dir.z);
    if (!(len > 0.0) || env.empty()) return RgbF(0.0f);
    const double y = std::clamp(dir.y / len, -1.0, 1.0);
    double phi = std::atan2(double(dir.x), double(dir.z));
    if (phi < 0) phi += 2.0 * pi;
    const int w = env.width(), h = env.height();
    // Texel centres at (x + 0.5, row + 0.5): continuous coordinates minus 0.5.
    const double u = phi / (2.0 * pi) * w - 0.5;
    const double v = std::clamp(std::acos(y) / pi * h - 0.5, 0.0, double(h - 1));
    const double fu = std::floor(u);
    const int x0 = ((static_cast<int>(fu) % w) + w) % w, x1 = (x0 + 1) % w;
    const int r0 = static_cast<int>(v), r1 = std::min(r0 + 1, h - 1);
    const float tu = static_cast<float>(u - fu), tv = static_cast<float>(v - r0);
    const RgbF top = env.at(x0, r0) + tu * (env.at(x1, r0) - env.at(x0, r0));
    const RgbF bottom = env.at(x0, r1) + tu * (env.at(x1, r1) - env.at(x0, r1));
    return top + tv * (bottom - top);
}

ImageRgbF downsample_env(const ImageRgbF& env, int width, int height) {
    const int w = env.width(), h = env.height();
    if (width <= 0 || height <= 0 || w % width != 0 || h % height != 0)
        throw gfx::InputError("environment of " + std::to_string(w) + "x" + std::to_string(h) +
                              " cannot be downsampled to " + std::to_string(width) + "x" +
                              std::to_string(height) + " (each side must divide)");
    const int fx = w / width, fy = h / height;
    ImageRgbF out(width, height);
    for (int r = 0; r < height; ++r) {
        double big_area = 0.0;  // solid angle of one output texel
        for (int rr = r * fy; rr < (r + 1) * fy; ++rr) big_area += texel_solid_angle(rr, w, h) * fx;
        for (int x = 0; x < width; ++x) {
            double sum[3] = {0, 0, 0};
            for (int rr = r * fy; rr < (r + 1) * fy; ++rr) {
                const double a = texel_solid_angle(rr, w, h);
                for (int xx = x * fx; xx < (x + 1) * fx; ++xx)
                    for (int c = 0; c < 3; ++c) sum[c] += a * env.at(xx, rr)[c];
            }
            out.at(x, r) = {static_cast<float>(sum[0] / big_area), static_cast<float>(sum[1] / big_area),
                            static_cast<float>(sum[2] / big_area)};
        }
    }
    return out;
}

}  // namespace hdr
