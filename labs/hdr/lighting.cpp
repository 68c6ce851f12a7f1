/* lighting.cpp: lighting with an HDR environment. This is the file you edit.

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

#include <gfx/todo.h>

#include "given.h"
#include "hdr.h"

namespace hdr {

float fresnel_weight(float cos_theta, float f0, float p) {
    // TODO hdr.fresnel: F = f0 + (1 - f0) (1 - c)^p with c = cos_theta
    // clamped to [0, 1] (a normal facing away reflects like a grazing one).
    // If the result is not finite (a NaN normal), return f0.
    // Stub: 0, no reflection.
    GFX_TODO("hdr.fresnel");
    (void)cos_theta;
    (void)f0;
    (void)p;
    return 0.0f;
}

RgbF fresnel_reflection(const ImageRgbF& env, const glm::vec3& n, const glm::vec3& v, float f0,
                        float p) {
    // TODO hdr.fresnel: with n the unit normal and v the unit direction toward
    // the eye: R = 2 (n.v) n - v (the mirror direction), and return
    //     fresnel_weight(n.v, f0, p) * sample_env(env, R)     (given.h)
    // in HDR: no clamping (the exposure comes after, in the given code).
    // Stub: black.
    GFX_TODO("hdr.fresnel");
    (void)env;
    (void)n;
    (void)v;
    (void)f0;
    (void)p;
    return RgbF(0.0f);
}

ImageRgbF irradiance_brute(const ImageRgbF& env, int width, int height) {
    // TODO hdr.irradiance_brute: a width x height irradiance map in the
    // environment's layout. At each output texel's direction
    // n = texel_direction(x, row, width, height):
    //     E(n) = sum over every texel j of env of  L_j max(0, n . w_j) dOmega_j
    // with w_j = texel_direction(x_j, row_j, env.width(), env.height()) and
    // dOmega_j = texel_solid_angle(row_j, env.width(), env.height()) (given.h).
    // Compute w_j and L_j dOmega_j once per env texel, not once per output
    // texel: the sum is (width x height) x (env texels) long.
    // Stub: black.
    GFX_TODO("hdr.irradiance_brute");
    (void)env;
    return ImageRgbF(width, height);
}

SH9 project_sh(const ImageRgbF& env) {
    // TODO hdr.sh: the nine coefficients, per colour channel,
    //     L_lm = sum over texels j of L_j Y_lm(w_j) dOmega_j
    // (Ramamoorthi & Hanrahan 2001, equation 10) with the real spherical
    // harmonics of equation 3, at w = (x, y, z):
    //     Y_00 = 0.282095
    //     Y_1-1 = 0.488603 y,   Y_10 = 0.488603 z,   Y_11 = 0.488603 x
    //     Y_2-2 = 1.092548 xy,  Y_2-1 = 1.092548 yz,  Y_21 = 1.092548 xz
    //     Y_20 = 0.315392 (3 z^2 - 1),   Y_22 = 0.546274 (x^2 - y^2)
    // stored in SH9's order (hdr.h). Sum in double. Stub: all 0.
    GFX_TODO("hdr.sh");
    (void)env;
    return {};
}

RgbF sh_irradiance(const SH9& sh, const glm::vec3& n) {
    // TODO hdr.sh: equation 13 of Ramamoorthi & Hanrahan 2001, at n = (x, y, z):
    //     E(n) = c1 L_22 (x^2 - y^2) + c3 L_20 z^2 + c4 L_00 - c5 L_20
    //          + 2 c1 (L_2-2 xy + L_21 xz + L_2-1 yz)
    //          + 2 c2 (L_11 x + L_1-1 y + L_10 z)
    // c1 = 0.429043, c2 = 0.511664, c3 = 0.743125, c4 = 0.886227, c5 = 0.247708.
    // Stub: black.
    GFX_TODO("hdr.sh");
    (void)sh;
    (void)n;
    return RgbF(0.0f);
}

}  // namespace hdr
