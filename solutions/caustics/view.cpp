/* view.cpp: the pool as the eye sees it. The reference solution.

   caustics.view: at each pixel the given code has found the water surface
   point p and its normal n (the mesh rasterized through the camera). Two
   paths reach the eye from there (Whitted 1980):
    - through the water: the view ray refracted into the water (index n_w,
      eta = 1 / n_w), followed to the floor point q, whose radiance is that of
      a diffuse floor lit by the caustic map, albedo(q) (E(q) / pi + ambient),
      dimmed by the water along the way, water_transmittance(|q - p|);
    - off the surface: the sky in the mirror direction r = v + 2 cos_i n.
   They share the light by the Fresnel factor, in Schlick's approximation
   (Schlick 1994, "An Inexpensive BRDF Model for Physically-based Rendering"):
       F = F0 + (1 - F0) (1 - cos_i)^5,   F0 = ((n_w - 1) / (n_w + 1))^2,
       radiance = F sky(r) + (1 - F) floor,
   with cos_i = -v.n clamped at 0; where the refraction is totally
   internally reflected, F = 1.

   caustics.dispersion: the index of water depends on wavelength (1.331 for
   red to 1.338 for blue): each colour channel c refracts with its own
   index ior[c], lands at its own floor point and reads its own channel of
   the caustic map (made per channel by the given code), so the bright lines
   get coloured fringes.
*/
#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>

#include "caustics.h"
#include "given.h"

namespace caustics {
namespace {

constexpr float inv_pi = std::numbers::inv_pi_v<float>;

// The floor's radiance seen along the view ray refracted at p with index
// ior (every channel), and the Fresnel weight F.
struct Paths {
    RgbF floor{0.0f};
    float fresnel = 1.0f;
};

Paths refracted_path(const PoolView& view, const glm::vec3& v, const glm::vec3& p,
                     const glm::vec3& n, float cos_i, float ior) {
    Paths out;
    const float r0 = (ior - 1.0f) / (ior + 1.0f);
    const float f0 = r0 * r0;
    out.fresnel = f0 + (1.0f - f0) * std::pow(1.0f - cos_i, 5.0f);
    glm::vec3 t;
    if (!(out.fresnel < 1.0f) || !refract(v, n, 1.0f / ior, &t)) {
        out.fresnel = 1.0f;  // grazing, or totally reflected: all mirror
        return out;
    }
    const FloorHit q = hit_floor(p, t);
    if (!q.valid) return out;
    const RgbF e = sample_map(*view.caustic_map, view.tile, q.position.x, q.position.z);
    const RgbF albedo = floor_albedo(q.position.x, q.position.z);
    out.floor =
        albedo * (e * inv_pi + floor_ambient) * water_transmittance(glm::length(q.position - p));
    return out;
}

// The unit view direction toward p, or false where there is none.
bool view_direction(const glm::vec3& eye, const glm::vec3& p, glm::vec3* v) {
    const glm::vec3 to_p = p - eye;
    const float len = glm::length(to_p);
    if (!(len > 0.0f) || !std::isfinite(len)) return false;
    *v = to_p / len;
    return true;
}

}  // namespace

RgbF shade_water(const PoolView& view, const glm::vec3& eye, const glm::vec3& p,
                 const glm::vec3& n) {
    glm::vec3 v;
    if (!view_direction(eye, p, &v)) return RgbF(0.0f);
    const float cos_i = std::max(-glm::dot(v, n), 0.0f);
    const RgbF sky = sky_radiance(v + 2.0f * cos_i * n, view.light);
    const Paths path = refracted_path(view, v, p, n, cos_i, view.ior.g);
    return path.fresnel * sky + (1.0f - path.fresnel) * path.floor;
}

RgbF shade_water_dispersed(const PoolView& view, const glm::vec3& eye, const glm::vec3& p,
                           const glm::vec3& n) {
    glm::vec3 v;
    if (!view_direction(eye, p, &v)) return RgbF(0.0f);
    const float cos_i = std::max(-glm::dot(v, n), 0.0f);
    const RgbF sky = sky_radiance(v + 2.0f * cos_i * n, view.light);
    RgbF out;
    for (int c = 0; c < 3; ++c) {
        // Channel c of the path refracted with channel c's own index.
        const Paths path = refracted_path(view, v, p, n, cos_i, view.ior[c]);
        out[c] = path.fresnel * sky[c] + (1.0f - path.fresnel) * path.floor[c];
    }
    return out;
}

}  // namespace caustics
