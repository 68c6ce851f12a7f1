/* surface.cpp: the water surface. This is the file you edit.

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
#include <gfx/todo.h>

#include <cmath>
#include <glm/geometric.hpp>

#include "caustics.h"
#include "given.h"

namespace caustics {

SurfacePoint water_surface(const Waves& waves, float x, float z, float t) {
    // TODO caustics.surface: the height and normal of the water at (x, z), time t.
    //     h = waves.depth + sum over k < waves.octaves of a_k noise_k.value
    // with, for octave k:
    //     c_k = waves.cells * 2^k,   a_k = waves.amplitude * waves.gain^k,
    //     s_k = waves.speed * 2^k,   (o_x, o_z) = fract(s_k t wave_direction(k)),
    //     noise_k = gradient_noise(c_k (x / tile - o_x), c_k (z / tile - o_z), c_k, k)
    // (given.h; the last two arguments: the noise's period, c_k cells, and a
    // seed of its own per octave). The normal: normalize(-dh/dx, 1, -dh/dz),
    // by the chain rule dh/dx = sum a_k (c_k / tile) noise_k.d_du (d_dv for z).
    // If the normal's length is not finite, return (0, 1, 0).
    // Stub: flat water at the mean depth.
    GFX_TODO("caustics.surface");
    (void)x;
    (void)z;
    (void)t;
    SurfacePoint p;
    p.height = waves.depth;
    return p;
}

}  // namespace caustics
