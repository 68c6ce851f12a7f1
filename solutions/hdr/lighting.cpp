/* lighting.cpp: lighting with an HDR environment. The reference solution.

   An environment map holds the radiance arriving from every direction
   (Debevec 1998). Two uses of it, graded by their own cases:

   1. hdr.fresnel: a mirror-like coating reflects the environment in the
      mirror direction R = 2 (N.V) N - V, more at grazing angles: weight
      F = f0 + (1 - f0) (1 - V.N)^p (Schlick 1994 for p = 5). Computed in
      HDR: a reflected sun stays 1e5 times brighter than the sky until the
      exposure, applied after.
   2. hdr.irradiance_brute and hdr.sh: a diffuse surface sees the whole
      hemisphere around its normal: irradiance
          E(n) = integral over the sphere of L(w) max(0, n.w) dw,
      radiance out = albedo / pi * E(n). By brute force, a sum over every
      texel of a downsampled map (cost: texels squared); or with the nine
      spherical-harmonic coefficients of the environment (Ramamoorthi &
      Hanrahan 2001, "An Efficient Representation for Irradiance
      Environment Maps"): the cosine lobe is so smooth that bands 0, 1, 2
      hold all but about 1% of E (their section 3).
*/
#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/geometric.hpp>

#include "given.h"
#include "hdr.h"

namespace hdr {

float fresnel_weight(float cos_theta, float f0, float p) {
    const float c = std::clamp(cos_theta, 0.0f, 1.0f);  // NaN: clamp gives NaN, caught below
    const float w = f0 + (1.0f - f0) * std::pow(1.0f - c, p);
    return std::isfinite(w) ? w : f0;
}

RgbF fresnel_reflection(const ImageRgbF& env, const glm::vec3& n, const glm::vec3& v, float f0,
                        float p) {
    const float nv = glm::dot(n, v);
    const glm::vec3 r = 2.0f * nv * n - v;  // the mirror direction of v about n
    return fresnel_weight(nv, f0, p) * sample_env(env, r);
}

ImageRgbF irradiance_brute(const ImageRgbF& env, int width, int height) {
    // Every texel of env once: its direction, and L dOmega (radiance times
    // solid angle: the power per unit area it delivers head-on).
    std::vector<glm::vec3> dirs;
    std::vector<RgbF> power;
    for (int row = 0; row < env.height(); ++row) {
        const float d_omega = static_cast<float>(texel_solid_angle(row, env.width(), env.height()));
        for (int x = 0; x < env.width(); ++x) {
            dirs.push_back(texel_direction(x, row, env.width(), env.height()));
            power.push_back(env.at(x, row) * d_omega);
        }
    }
    ImageRgbF out(width, height);
    for (int row = 0; row < height; ++row)
        for (int x = 0; x < width; ++x) {
            const glm::vec3 n = texel_direction(x, row, width, height);
            RgbF e(0.0f);
            for (std::size_t j = 0; j < dirs.size(); ++j)
                e += std::max(0.0f, glm::dot(n, dirs[j])) * power[j];  // only the upper hemisphere
            out.at(x, row) = e;
        }
    return out;
}

namespace {

// The real spherical harmonics of bands 0..2 at unit w (Ramamoorthi &
// Hanrahan 2001, equation 3), in SH9's order.
std::array<float, 9> sh_basis(const glm::vec3& w) {
    const float x = w.x, y = w.y, z = w.z;
    return {0.282095f,
            0.488603f * y,
            0.488603f * z,
            0.488603f * x,
            1.092548f * x * y,
            1.092548f * y * z,
            0.315392f * (3.0f * z * z - 1.0f),
            1.092548f * x * z,
            0.546274f * (x * x - y * y)};
}

}  // namespace

SH9 project_sh(const ImageRgbF& env) {
    std::array<glm::dvec3, 9> sum{};
    for (int row = 0; row < env.height(); ++row) {
        const double d_omega = texel_solid_angle(row, env.width(), env.height());
        for (int x = 0; x < env.width(); ++x) {
            const std::array<float, 9> y = sh_basis(texel_direction(x, row, env.width(), env.height()));
            const glm::dvec3 l = glm::dvec3(env.at(x, row)) * d_omega;
            for (int k = 0; k < 9; ++k) sum[static_cast<std::size_t>(k)] += l * static_cast<double>(y[static_cast<std::size_t>(k)]);
        }
    }
    SH9 sh;
    for (std::size_t k = 0; k < 9; ++k) sh.c[k] = RgbF(sum[k]);
    return sh;
}

RgbF sh_irradiance(const SH9& sh, const glm::vec3& n) {
    // Equation 13, with the constants c1..c5 of the paper.
    const float c1 = 0.429043f, c2 = 0.511664f, c3 = 0.743125f, c4 = 0.886227f, c5 = 0.247708f;
    const float x = n.x, y = n.y, z = n.z;
    const auto& L = sh.c;  // L[0] = L_00, L[1] = L_1-1, L[2] = L_10, L[3] = L_11,
                           // L[4] = L_2-2, L[5] = L_2-1, L[6] = L_20, L[7] = L_21, L[8] = L_22
    return c1 * L[8] * (x * x - y * y) + c3 * L[6] * z * z + c4 * L[0] - c5 * L[6] +
           2.0f * c1 * (L[4] * x * y + L[7] * x * z + L[5] * y * z) +
           2.0f * c2 * (L[3] * x + L[1] * y + L[2] * z);
}

}  // namespace hdr
