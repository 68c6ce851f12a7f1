#include "assets.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <glm/geometric.hpp>

#include <gfx/error.h>

#include "given.h"

namespace hdr {
namespace {

constexpr double pi = std::numbers::pi;

glm::dvec3 direction(double u, double v) {
    // u, v in [0, 1): the continuous version of texel_direction.
    const double phi = 2.0 * pi * u, theta = pi * v;
    return {std::sin(theta) * std::sin(phi), std::cos(theta), std::sin(theta) * std::cos(phi)};
}

// Renders f(direction) into an equirect map, with n x n samples in each
// texel where `needs_samples` says the texel holds an edge (a small bright
// source must keep its energy at every size), one sample elsewhere.
template <class Radiance, class Edge>
gfx::ImageRgbF render_panorama(int w, int h, Radiance f, Edge needs_samples, int n) {
    gfx::ImageRgbF img(w, h);
    for (int row = 0; row < h; ++row)
        for (int x = 0; x < w; ++x) {
            const double u = (x + 0.5) / w, v = (row + 0.5) / h;
            if (!needs_samples(direction(u, v), 2.0 * pi / w)) {
                img.at(x, row) = f(direction(u, v));
                continue;
            }
            glm::dvec3 sum(0.0);
            double weight = 0.0;
            for (int j = 0; j < n; ++j)
                for (int i = 0; i < n; ++i) {
                    const double vs = (row + (j + 0.5) / n) / h;
                    const double a = std::sin(pi * vs);  // solid-angle weight within the texel
                    sum += a * glm::dvec3(f(direction((x + (i + 0.5) / n) / w, vs)));
                    weight += a;
                }
            img.at(x, row) = weight > 0 ? RgbF(sum / weight) : f(direction(u, v));
        }
    return img;
}

double angle_between(const glm::dvec3& a, const glm::dvec3& b) {
    return std::acos(std::clamp(glm::dot(a, b), -1.0, 1.0));
}

}  // namespace

glm::vec3 sun_direction() {
    // 30 degrees up, behind the camera and to its right (azimuth 45 degrees
    // from +z toward +x): the Fresnel sphere shows its reflection.
    const double up = 30.0 * pi / 180.0, az = 45.0 * pi / 180.0;
    return {static_cast<float>(std::cos(up) * std::sin(az)), static_cast<float>(std::sin(up)),
            static_cast<float>(std::cos(up) * std::cos(az))};
}

gfx::ImageRgbF make_sky(int width, int height) {
    const glm::dvec3 sun(sun_direction());
    const double sun_r = sun_radius_degrees * pi / 180.0;
    auto radiance = [&](const glm::dvec3& d) -> RgbF {
        const double a = angle_between(d, sun);
        if (a <= sun_r) return sun_radiance * RgbF(1.0f, 0.96f, 0.88f);
        glm::dvec3 c;
        if (d.y >= 0.0) {
            const double t = std::pow(d.y, 0.4);  // horizon haze fades quickly upward
            c = (1.0 - t) * glm::dvec3(1.6, 1.7, 1.9) + t * glm::dvec3(0.25, 0.45, 1.1);
        } else {
            const double t = std::min(1.0, -d.y * 8.0);
            c = (1.0 - t) * glm::dvec3(0.5, 0.45, 0.4) + t * glm::dvec3(0.12, 0.1, 0.08);
        }
        // The aureole: forward scattering around the sun, falling off fast.
        c += glm::dvec3(1.0, 0.9, 0.7) * (40.0 / (1.0 + std::pow(a / (3.0 * sun_r), 2.0)));
        return RgbF(c);
    };
    auto near_sun = [&](const glm::dvec3& d, double texel) {
        return angle_between(d, sun) < sun_r + 2.0 * texel;
    };
    return render_panorama(width, height, radiance, near_sun, 16);
}

gfx::ImageRgbF make_studio(int width, int height) {
    // Lights as rectangles in (azimuth, elevation), degrees.
    struct Light {
        double az0, az1, el0, el1;
        glm::dvec3 radiance;
    };
    const Light lights[] = {
        {-40, -10, 20, 50, {40.0, 34.0, 26.0}},   // key, front left, warm
        {30, 70, 5, 25, {6.0, 7.0, 8.5}},          // fill, front right, cool
        {160, 200, 60, 66, {300.0, 300.0, 300.0}}, // strip, behind and high
    };
    auto angles = [](const glm::dvec3& d, double& az, double& el) {
        az = std::atan2(d.x, -d.z) * 180.0 / pi;  // 0 straight ahead (-z), +90 to +x
        if (az < -180) az += 360;
        el = std::asin(std::clamp(d.y, -1.0, 1.0)) * 180.0 / pi;
    };
    auto inside = [](const Light& l, double az, double el) {
        double a = az;
        if (l.az1 > 180 && a < 0) a += 360;
        return a >= l.az0 && a <= l.az1 && el >= l.el0 && el <= l.el1;
    };
    auto radiance = [&](const glm::dvec3& d) -> RgbF {
        double az = 0, el = 0;
        angles(d, az, el);
        for (const Light& l : lights)
            if (inside(l, az, el)) return RgbF(l.radiance);
        if (d.y < 0.0) {
            // A floor that brightens toward the key light's side.
            const double t = 0.5 + 0.5 * std::sin((az + 25.0) * pi / 180.0);
            return RgbF(glm::dvec3(0.05, 0.048, 0.045) * (1.0 + 1.5 * t));
        }
        return RgbF(0.03f, 0.03f, 0.032f);
    };
    auto near_edge = [&](const glm::dvec3& d, double texel) {
        double az = 0, el = 0;
        angles(d, az, el);
        const double m = 2.5 * texel * 180.0 / pi / std::max(0.05, std::sqrt(1.0 - d.y * d.y));
        const double me = 2.5 * texel * 180.0 / pi;
        for (const Light& l : lights) {
            double a = az;
            if (l.az1 > 180 && a < 0) a += 360;
            if (a >= l.az0 - m && a <= l.az1 + m && el >= l.el0 - me && el <= l.el1 + me) return true;
        }
        return std::abs(d.y) < 2.0 * texel;
    };
    return render_panorama(width, height, radiance, near_edge, 4);
}

gfx::ImageRgbF make_chart(int width, int height, float lo, float hi) {
    gfx::ImageRgbF img(width, height);
    const double llo = std::log10(static_cast<double>(lo)), lhi = std::log10(static_cast<double>(hi));
    const int stripes = 17;
    const int top = std::max(1, (3 * height + 3) / 4);  // rows of the stripes
    for (int row = 0; row < height; ++row)
        for (int x = 0; x < width; ++x) {
            const double u = (x + 0.5) / width;
            if (row < top || height == 1) {
                const int k = std::min(stripes - 1, static_cast<int>(u * stripes));
                const double v = std::pow(10.0, llo + (lhi - llo) * k / (stripes - 1));
                img.at(x, row) = RgbF(static_cast<float>(v));
            } else {
                const double v = std::pow(10.0, llo + (lhi - llo) * u);
                const int band = std::min(2, (row - top) * 3 / std::max(1, height - top));
                RgbF tint(0.25f);
                tint[band] = 1.0f;
                img.at(x, row) = static_cast<float>(v) * tint;
            }
        }
    return img;
}

std::vector<std::string> asset_names() { return {"sky", "studio", "chart", "black"}; }

gfx::ImageRgbF make_asset(const std::string& name, int width, int height) {
    if (name == "sky") return make_sky(width, height);
    if (name == "studio") return make_studio(width, height);
    if (name == "chart") return make_chart(width, height);
    if (name == "black") return gfx::ImageRgbF(width, height);
    throw gfx::InputError("--param image=" + name + ": no such image (sky, studio, chart, black, or a .hdr/.pfm/.exr file)");
}

gfx::ImageRgbF with_bad_pixels(const gfx::ImageRgbF& image) {
    gfx::ImageRgbF out = image;
    const float bad[4] = {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(),
                          -std::numeric_limits<float>::infinity(), -1.0f};
    std::size_t k = 0;
    for (std::size_t i = 0; i < out.pixels().size(); i += 17, ++k)
        out.pixels()[i][static_cast<int>(k % 3)] = bad[k % 4];
    return out;
}

}  // namespace hdr
