/* surface.cpp: the water surface. The reference solution.

   caustics.surface: the pool's water is a height field over the floor,
       h(x, z, t) = depth + sum_k a_k noise(u_k, v_k),     k = 0 .. octaves - 1,
   a sum of octaves of gradient noise (Perlin 2002; given.h: gradient_noise)
   in the manner of fractal terrain (Musgrave's fBm): octave k has
   c_k = cells 2^k noise cells across a tile and amplitude
   a_k = amplitude gain^k. Each octave drifts along its own direction
   wave_direction(k) at s_k = speed 2^k tiles per second, a speed in
   proportion to its frequency, so small ripples run across the slow swell:
       (u_k, v_k) = c_k (x / tile - o_x, z / tile - o_z),
       (o_x, o_z) = fract(s_k t wave_direction(k))
   (the noise repeats every c_k cells, so only the fraction of the drift
   matters: taking it keeps u_k exact for any t). The normal is the height
   field's: n = normalize(-dh/dx, 1, -dh/dz), with
       dh/dx = sum_k a_k (c_k / tile) d noise / du,   and the same in z.
*/
#include <cmath>
#include <glm/geometric.hpp>

#include "caustics.h"
#include "given.h"

namespace caustics {

SurfacePoint water_surface(const Waves& waves, float x, float z, float t) {
    float height = waves.depth, dh_dx = 0.0f, dh_dz = 0.0f;
    float amplitude = waves.amplitude, speed = waves.speed;
    int cells = waves.cells;
    for (int k = 0; k < waves.octaves; ++k) {
        const glm::vec2 dir = wave_direction(k);
        const float drift_x = speed * t * dir.x, drift_z = speed * t * dir.y;
        const float ox = drift_x - std::floor(drift_x), oz = drift_z - std::floor(drift_z);
        const float c = static_cast<float>(cells);
        const NoiseSample s =
            gradient_noise(c * (x / waves.tile - ox), c * (z / waves.tile - oz), cells, k);
        height += amplitude * s.value;
        dh_dx += amplitude * (c / waves.tile) * s.d_du;
        dh_dz += amplitude * (c / waves.tile) * s.d_dv;
        amplitude *= waves.gain;
        speed *= 2.0f;
        cells *= 2;
    }
    SurfacePoint p;
    p.height = height;
    const glm::vec3 n(-dh_dx, 1.0f, -dh_dz);
    const float len = glm::length(n);
    // A NaN or infinite slope (from NaN parameters) leaves the normal up.
    p.normal = std::isfinite(len) ? n / len : glm::vec3(0.0f, 1.0f, 0.0f);
    return p;
}

}  // namespace caustics
