#pragma once
// The caustics lab's functions: what the student files (surface.cpp,
// caustics.cpp, view.cpp) define and what the given code (given.cpp,
// scenes.cpp, sweep.cpp) calls.
//
// The pool: the floor is the plane y = 0, the water's mean surface is the
// plane y = depth, and the water is periodic in x and z with period `tile`:
// one tile is the square [-tile/2, tile/2)^2, and the caustic map covers that
// square, so that it repeats across the floor without a seam (Stam's
// periodic caustic textures). Units: metres; irradiance in W/m^2 for a light
// of unit strength.
#include <gfx/image.h>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace caustics {

using gfx::ImageRgbF;
using gfx::RgbF;

// The refractive index of water (of air: 1).
inline constexpr float water_ior = 1.33f;

// ---- the water surface (surface.cpp) -------------------------------------------

// The waves: `octaves` octaves of the given gradient noise (given.h). Octave
// k = 0, 1, ... has cells_k = cells * 2^k noise cells across a tile (so its
// frequency doubles with k), amplitude amplitude * gain^k, and translates
// along wave_direction(k) at speed * 2^k tiles per second: speed
// proportional to frequency.
struct Waves {
    float depth = 1.0f;       // the mean water height above the floor
    float tile = 2.0f;        // the period in x and z
    float amplitude = 0.02f;  // octave 0's amplitude, metres
    float gain = 0.5f;        // amplitude ratio between octaves
    int cells = 4;            // octave 0's noise cells across a tile
    int octaves = 4;
    float speed = 0.05f;  // octave 0's speed, tiles per second
};

// The surface's height above the floor and its unit normal (facing up, +y)
// at (x, z) and time t.
struct SurfacePoint {
    float height = 0.0f;
    glm::vec3 normal{0.0f, 1.0f, 0.0f};
};

// caustics.surface: the height y = depth + sum over octaves of
// a_k noise(u_k, v_k), and the normal from its gradient, normalize(-dh/dx, 1,
// -dh/dz).
SurfacePoint water_surface(const Waves& waves, float x, float z, float t);

// ---- light through the surface (caustics.cpp) ----------------------------------

// A light as OpenGL writes it: position (x, y, z, 1) for a point light,
// (x, y, z, 0) for a directional light shining from direction (x, y, z)
// (toward the light; any length but 0). `strength` is the irradiance it gives
// a surface facing it: at distance 1 for a point light (falling off as
// 1 / r^2), everywhere for a directional one.
struct Light {
    glm::vec4 position{0.3f, 1.0f, 0.2f, 0.0f};
    float strength = 1.0f;
};

// What arrives at a point from the light (given.h: light_ray): the unit
// direction the light travels (from the light to the point) and the
// irradiance on a surface facing the light there.
struct LightRay {
    glm::vec3 direction{0.0f, -1.0f, 0.0f};
    float irradiance = 0.0f;
};

// caustics.refract: Snell's law in vector form. `incident` unit, travelling
// toward the surface; `normal` unit, on the incident side (dot(incident,
// normal) < 0); eta = n1 / n2 (from the incident medium to the other).
// Writes the unit refracted direction to *refracted and returns true, or
// returns false on total internal reflection (and leaves *refracted alone).
bool refract(const glm::vec3& incident, const glm::vec3& normal, float eta, glm::vec3* refracted);

// Where a ray lands on the floor.
struct FloorHit {
    bool valid = false;
    glm::vec3 position{0.0f};
};

// caustics.refract: the floor point o + s d with s = -o.y / d.y, valid when
// s > 0 and finite.
FloorHit hit_floor(const glm::vec3& origin, const glm::vec3& direction);

// caustics.refract: the light's ray to the surface point p (normal n, facing
// up) refracted into water of index `ior` and followed to the floor. Invalid
// where no light goes through the surface to the floor at p.
FloorHit refract_to_floor(const Light& light, const glm::vec3& p, const glm::vec3& n, float ior);

// caustics.focus: the irradiance a refracted triangle brings to the floor:
// the light's flux through the surface triangle, spread over the floor
// triangle. `surface` and `floor` are the same three corners before and after
// refraction, counter-clockwise seen from above; `light` is what arrives at
// the surface triangle (given.h: light_ray at its centroid). The ratio of the
// two areas (the concentration) is capped at `max_concentration`.
float triangle_irradiance(const glm::vec3 surface[3], const glm::vec3 floor[3],
                          const LightRay& light, float max_concentration);

// caustics.map: adds `irradiance` to every pixel of the caustic map that the
// floor triangle covers, in the orthographic view from above of one tile
// (given.h: floor_to_window), and in its periodic copies (given.h:
// rasterize_periodic).
void splat_triangle(ImageRgbF& map, const glm::vec3 floor[3], float tile, const RgbF& irradiance);

// ---- the final image (view.cpp) --------------------------------------------------

// What shading a water pixel looks up: the caustic map of one tile (given.h:
// sample_map), the pool floor's albedo, the sky (given.h), the water's
// absorption. `ior` per colour channel: all three the same, or three indices
// for dispersion.
struct PoolView {
    const ImageRgbF* caustic_map = nullptr;
    float tile = 2.0f;
    glm::vec3 ior{water_ior};
    Light light;  // for the sun's reflection in the sky
};

// caustics.view: the radiance toward the eye from the water surface point p
// (unit normal n): the floor seen through the surface, lit by the caustic
// map, plus the sky reflected, weighted by Schlick's Fresnel approximation.
// One index of refraction, view.ior.g.
RgbF shade_water(const PoolView& view, const glm::vec3& eye, const glm::vec3& p,
                 const glm::vec3& n);

// caustics.dispersion: the same with each colour channel c refracted with
// its own index view.ior[c] and lit by its own channel of the caustic map.
RgbF shade_water_dispersed(const PoolView& view, const glm::vec3& eye, const glm::vec3& p,
                           const glm::vec3& n);

}  // namespace caustics
