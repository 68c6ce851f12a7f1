/* caustics.cpp: light focused by the water onto the pool floor. The
   reference solution.

   The bright web on a pool's floor is sunlight bent by the wavy surface:
   where the surface curves like a converging lens the refracted rays bunch
   together, where it curves the other way they spread. Following the light
   through a triangle mesh of the surface (the real-time caustics case study
   of the HDR talk the lab builds on; Stam 1996, "Random Caustics: Natural
   Textures and Wave Theory Revisited", for the periodic caustic texture):

   1. caustics.refract: each vertex's ray from the light, refracted about the
      vertex normal by Snell's law, n1 sin(theta_i) = n2 sin(theta_t); in
      vector form, with eta = n1 / n2, cos_i = -d.n and
          k = 1 - eta^2 (1 - cos_i^2)         (k < 0: total internal reflection)
          t = eta d + (eta cos_i - sqrt(k)) n
      (B. de Greve 2006, "Reflections and Refractions in Ray Tracing";
      GLSL's refract), then followed to the floor y = 0:
      o + s t with s = -o_y / t_y.
   2. caustics.focus: energy is conserved along the way. The flux the
      surface triangle intercepts, E_perp * A_beam with A_beam = -d . A_vec
      (A_vec the triangle's vector area, half the cross product of two
      edges: its area as the beam sees it), lands on the floor triangle of
      area A_floor, so the floor there gets irradiance
          E = E_perp * A_beam / |A_floor|.
      A fold (a caustic's cusp) turns the floor triangle over: A_floor
      changes sign and passes through 0, where E would be infinite. The
      ratio A_beam / |A_floor| is capped at max_concentration.
   3. caustics.map: each floor triangle adds its E to the caustic map, an
      orthographic view of one tile of the floor from above, rasterized
      (gfx::rasterize) with additive blending, wrapping around the tile's
      edges so that the map repeats.
*/
#include "caustics.h"

#include <gfx/camera.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "given.h"

namespace caustics {

bool refract(const glm::vec3& incident, const glm::vec3& normal, float eta, glm::vec3* refracted) {
    const float cos_i = -glm::dot(incident, normal);
    const float k = 1.0f - eta * eta * (1.0f - cos_i * cos_i);
    if (!(k >= 0.0f)) return false;  // total internal reflection (or NaN input)
    *refracted = eta * incident + (eta * cos_i - std::sqrt(k)) * normal;
    return true;
}

FloorHit hit_floor(const glm::vec3& origin, const glm::vec3& direction) {
    const float s = -origin.y / direction.y;
    FloorHit hit;
    // s <= 0: the floor is behind the ray; d.y = 0 gives +-Inf or NaN.
    if (!(s > 0.0f) || !std::isfinite(s)) return hit;
    const glm::vec3 p = origin + s * direction;
    if (!std::isfinite(p.x) || !std::isfinite(p.z)) return hit;
    hit.valid = true;
    hit.position = glm::vec3(p.x, 0.0f, p.z);
    return hit;
}

FloorHit refract_to_floor(const Light& light, const glm::vec3& p, const glm::vec3& n, float ior) {
    const LightRay ray = light_ray(light, p);
    // The light must reach the surface from above: from below (a light under
    // the water) it leaves through the surface and never comes down to the floor.
    if (!(glm::dot(ray.direction, n) < 0.0f)) return {};
    glm::vec3 t;
    if (!refract(ray.direction, n, 1.0f / ior, &t)) return {};
    return hit_floor(p, t);
}

float triangle_irradiance(const glm::vec3 surface[3], const glm::vec3 floor[3],
                          const LightRay& light, float max_concentration) {
    const glm::vec3 area = 0.5f * glm::cross(surface[1] - surface[0], surface[2] - surface[0]);
    const float beam = -glm::dot(light.direction, area);
    if (!(beam > 0.0f)) return 0.0f;  // lit from behind, edge-on, or NaN
    const glm::vec3 e1 = floor[1] - floor[0], e2 = floor[2] - floor[0];
    const float floor_area = 0.5f * (e1.z * e2.x - e1.x * e2.z);  // (e1 x e2).y / 2, signed
    const float spread = std::max(std::abs(floor_area), beam / max_concentration);
    const float e = light.irradiance * (beam / spread);
    return std::isfinite(e) ? e : 0.0f;
}

void splat_triangle(ImageRgbF& map, const glm::vec3 floor[3], float tile, const RgbF& irradiance) {
    const int w = map.width(), h = map.height();
    const glm::dvec2 a = floor_to_window(floor[0], tile, w, h);
    const glm::dvec2 b = floor_to_window(floor[1], tile, w, h);
    const glm::dvec2 c = floor_to_window(floor[2], tile, w, h);
    rasterize_periodic(a, b, c, w, h,
                       [&](int x, int y) { map.at(x, gfx::window_y_to_row(y, h)) += irradiance; });
}

}  // namespace caustics
