/* caustics.cpp: light focused by the water onto the pool floor. This is the
   file you edit.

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
#include <gfx/todo.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "given.h"

namespace caustics {

bool refract(const glm::vec3& incident, const glm::vec3& normal, float eta, glm::vec3* refracted) {
    // TODO caustics.refract: Snell's law in vector form (de Greve 2006, section 3):
    //     cos_i = -incident . normal,   k = 1 - eta^2 (1 - cos_i^2)
    //     k < 0: total internal reflection, return false
    //     *refracted = eta incident + (eta cos_i - sqrt(k)) normal, return true
    // NaN input must give false, not a NaN direction.
    // Stub: no bending.
    GFX_TODO("caustics.refract");
    (void)normal;
    (void)eta;
    *refracted = incident;
    return true;
}

FloorHit hit_floor(const glm::vec3& origin, const glm::vec3& direction) {
    // TODO caustics.refract: the ray o + s d meets the floor y = 0 at
    //     s = -o.y / d.y,
    // a hit only when s > 0 (in front of the ray) and finite (d.y = 0: never),
    // and the point itself is finite. Its y is 0.
    // Stub: straight down.
    GFX_TODO("caustics.refract");
    (void)direction;
    return {true, glm::vec3(origin.x, 0.0f, origin.z)};
}

FloorHit refract_to_floor(const Light& light, const glm::vec3& p, const glm::vec3& n, float ior) {
    // TODO caustics.refract: the light's ray at p (given.h: light_ray),
    // refracted from air into water (eta = 1 / ior) about n, then hit_floor
    // from p. No hit where the light meets the surface from below (d . n >= 0:
    // a light under the water) or is totally reflected.
    // Stub: straight down.
    GFX_TODO("caustics.refract");
    (void)light;
    (void)n;
    (void)ior;
    return {true, glm::vec3(p.x, 0.0f, p.z)};
}

float triangle_irradiance(const glm::vec3 surface[3], const glm::vec3 floor[3],
                          const LightRay& light, float max_concentration) {
    // TODO caustics.focus: flux in = flux out (the top of this file):
    //     A_vec  = (s1 - s0) x (s2 - s0) / 2           the surface triangle's vector area
    //     A_beam = -light.direction . A_vec             0 or less: no light enters, return 0
    //     A_floor = ((f1 - f0) x (f2 - f0)).y / 2        signed: negative where the mesh folded
    //     E = light.irradiance * A_beam / max(|A_floor|, A_beam / max_concentration)
    // Return 0 for anything not finite.
    // Stub: the light as it arrives, no focusing.
    GFX_TODO("caustics.focus");
    (void)surface;
    (void)floor;
    (void)max_concentration;
    return light.irradiance;
}

void splat_triangle(ImageRgbF& map, const glm::vec3 floor[3], float tile, const RgbF& irradiance) {
    // TODO caustics.map: add `irradiance` to each pixel the floor triangle
    // covers: its corners through the orthographic view of the tile
    // (given.h: floor_to_window), drawn with given.h's rasterize_periodic,
    // which calls back with window (x, y), y up; the map's rows run from the
    // top (gfx::window_y_to_row, docs/conventions.md).
    // Stub: nothing drawn, a black map.
    GFX_TODO("caustics.map");
    (void)map;
    (void)floor;
    (void)tile;
    (void)irradiance;
}

}  // namespace caustics
