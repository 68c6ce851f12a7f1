/* view.cpp: the pool as the eye sees it. This is the file you edit.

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
#include <gfx/todo.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>

#include "caustics.h"
#include "given.h"

namespace caustics {

RgbF shade_water(const PoolView& view, const glm::vec3& eye, const glm::vec3& p,
                 const glm::vec3& n) {
    // TODO caustics.view: with v = normalize(p - eye), cos_i = max(-v . n, 0),
    //     F = F0 + (1 - F0) (1 - cos_i)^5,   F0 = ((ior - 1) / (ior + 1))^2,   ior = view.ior.g
    //     reflected: sky_radiance(v + 2 cos_i n, view.light)
    //     refracted: refract(v, n, 1 / ior), then hit_floor from p at q:
    //         floor_albedo(q) (sample_map(q) / pi + floor_ambient) water_transmittance(|q - p|)
    //     radiance = F reflected + (1 - F) refracted
    // F = 1 where the refraction is totally reflected; the refracted part is
    // black where it reaches no floor; black for p at the eye. (given.h for
    // every lookup.)
    // Stub: the floor straight below, unlit.
    GFX_TODO("caustics.view");
    (void)view;
    (void)eye;
    (void)n;
    return 0.5f * floor_albedo(p.x, p.z);
}

RgbF shade_water_dispersed(const PoolView& view, const glm::vec3& eye, const glm::vec3& p,
                           const glm::vec3& n) {
    // TODO caustics.dispersion: shade_water's radiance channel by channel:
    // channel c with F0, the refraction and its floor point q_c from
    // ior = view.ior[c], and channel c of the albedo, the map and the
    // transmittance at q_c. (The reflected direction is the same for all.)
    // Stub: one index for all three channels.
    GFX_TODO("caustics.dispersion");
    return shade_water(view, eye, p, n);
}

}  // namespace caustics
