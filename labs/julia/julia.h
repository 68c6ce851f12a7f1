/* julia.h: quaternion Julia sets, rendered by sphere tracing. This is the file you edit.

   Every function here is JULIA_HD (__host__ __device__): nvcc compiles it
   into the GPU kernels of julia_host.cu, and the host compiler into the CPU
   path that runs the same kernels' bodies on threads. So write plain float
   code: no std:: containers, no exceptions, no globals.

   The set (Norton 1982; Hart, Sandin & Kauffman 1989): the quaternions q for
   which z_0 = q, z_{n+1} = z_n² + c stays bounded. A 3D slice of it (julia_math.h,
   Slice / pos_to_quat) is rendered through the distance estimator

       d(q) = |z_n| log|z_n| / (2 |z'_n|),      z'_0 = 1,  z'_{n+1} = 2 z_n z'_n,

   (Hart, Sandin & Kauffman 1989, eq. 6; Quilez, "Distance to fractals"), a
   lower bound of the distance from q to the set, used to step along rays
   without passing through the surface (sphere tracing, Hart 1996).

   Tasks, each graded by the cases julia.<task>.* (README.md has the details):
     julia.distance        distance_estimate
     julia.volume          volume_coalesced: the volume kernel, x fastest
     julia.volume_strided  volume_strided: the same values, thread x along z
     julia.volume_lookup   VolumeField: a point to texture coordinates
     julia.march           march: sphere tracing through any distance field
     julia.normal          estimate_normal: the gradient by central differences
     julia.shade           shade: Blinn-Phong with two lights, three colourings
     julia.shadow          shadow (extra): a second march towards the light
     julia.cubic           distance_estimate_cubic (extra): z³ + c
*/
#pragma once

#include "julia_math.h"

namespace julia {

// julia.cubic (extra): the estimator for z_{n+1} = z_n³ + c, with the scalar
// derivative |z'_{n+1}| = 3 |z_n|² |z'_n| (Quilez) and the same final formula
// and special cases as distance_estimate.
JULIA_HD inline float distance_estimate_cubic(Quat z, const Fractal& f) {
    // TODO julia.cubic (extra): as distance_estimate, with z = z³ + c
    // (mul_quat(sqr_quat(z), z) + f.c) and the scalar derivative
    // dr = 3 |z|² dr, updated before z moves on. Stub: 0 everywhere (inside).
    GFX_TODO("julia.cubic");
    (void)z, (void)f;
    return 0.0f;
}

// julia.distance: the distance estimate at the quaternion z (already mapped
// through the slice), for the Julia set of f.c.
//  - Iterate z' = 2 z z' (mul_quat, in this order), then z = z² + c, at most
//    f.iterations times; stop as soon as |z|² > f.escape_radius².
//  - Never escaped: the point counts as inside, d = 0.
//  - Escaped: r = |z| (length, which cannot overflow), dr = |z'|;
//    d = 0.5 (r / dr) log r, written in this order so that an overflowed dr
//    (+inf) gives 0 and never inf / inf.
//  - dr not finite (NaN after inf · 0 in the product): 0, the point is closer
//    to the set than float can tell. dr == 0 (underflow, or z passed through
//    0 exactly, where the estimate is infinite): max_distance.
//  - The result is at most max_distance.
JULIA_HD inline float distance_estimate(Quat z, const Fractal& f) {
    if (f.power == 3) return distance_estimate_cubic(z, f);
    // TODO julia.distance: iterate and return the estimate as specified above.
    // Stub: every point inside the set (0): the march hits at its first step.
    GFX_TODO("julia.distance");
    (void)z;
    return 0.0f;
}

// julia.volume: the volume kernel's body, one thread per sample, x fastest so
// that the 32 threads of a warp write 32 neighbouring floats (coalesced):
//   x = block.x · block_dim.x + thread.x, likewise y and z;
//   threads past the grid's edge do nothing;
//   out[x + nx (y + ny z)] = distance_estimate(pos_to_quat(grid_point(x, y, z, g), f.slice), f).
JULIA_HD inline void volume_coalesced(const ThreadIndex& t, const Fractal& f, const VolumeGrid& g, float* out) {
    // TODO julia.volume: x, y, z from the block and thread indices as above,
    // the bounds check, and one estimate per thread into out[x + nx (y + ny z)].
    // Stub: the first thread writes the first sample; every other sample keeps
    // whatever the memory held.
    GFX_TODO("julia.volume");
    if (t.block.x == 0 && t.block.y == 0 && t.block.z == 0 && t.thread.x == 0 && t.thread.y == 0 && t.thread.z == 0)
        out[0] = distance_estimate(pos_to_quat(grid_point(0, 0, 0, g), f.slice), f);
}

// julia.volume_strided: the same values into the same layout, but with the
// thread's x index running along z (and its z along x), so that neighbouring
// threads of a warp write floats nx·ny apart: the uncoalesced variant, to time
// against volume_coalesced.
JULIA_HD inline void volume_strided(const ThreadIndex& t, const Fractal& f, const VolumeGrid& g, float* out) {
    // TODO julia.volume_strided: z from the thread's x index, y from its y,
    // x from its z; the same bounds check and the same write as volume_coalesced.
    // Stub: as volume_coalesced's, the first sample alone.
    GFX_TODO("julia.volume_strided");
    if (t.block.x == 0 && t.block.y == 0 && t.block.z == 0 && t.thread.x == 0 && t.thread.y == 0 && t.thread.z == 0)
        out[0] = distance_estimate(pos_to_quat(grid_point(0, 0, 0, g), f.slice), f);
}

// julia.volume_lookup: the distance field stored in the volume. A point p of
// the box maps to the texture coordinate of the grid point it equals:
//   u = (p.x + box_half) / (2 box_half) · (nx - 1) + 0.5   (texel centres at i + 0.5),
// likewise v, w; return texture.sample(u, v, w) (trilinear, clamped at the edges).
template <class Texture>
struct VolumeField {
    Texture texture;  // CpuTexture3D or GpuTexture3D, with the grid's nx, ny, nz
    JULIA_HD float operator()(Vec3 p) const {
        // TODO julia.volume_lookup: u, v, w as above, then texture.sample(u, v, w).
        // Stub: the texel at the volume's corner, wherever p is.
        GFX_TODO("julia.volume_lookup");
        (void)p;
        return texture.sample(0.5f, 0.5f, 0.5f);
    }
};

// julia.march: sphere tracing from t = t_enter to t_exit through any distance
// field (field(p) returns a lower bound of the distance from p to the surface):
//   for at most m.max_steps steps: p = o + t dir, d = field(p);
//     a hit when d < max(m.epsilon, t · relative_epsilon): return {true, t, p, steps};
//     t += m.step_factor · d; past t_exit: a miss.
// After max_steps, a miss. The relative threshold keeps the march from standing
// still where t + a d == t in float (an epsilon below float resolution at t).
template <class Field>
JULIA_HD Hit march(const Field& field, const Ray& ray, float t_enter, float t_exit, const MarchSettings& m) {
    // TODO julia.march: sphere tracing as specified above.
    // Stub: one sample where the ray enters the box, taken as a hit (the box's faces show).
    GFX_TODO("julia.march");
    (void)t_exit, (void)m;
    const Vec3 p = ray.origin + t_enter * ray.dir;
    (void)field(p);
    return Hit{true, t_enter, p, 0};
}

// julia.normal: the surface normal at p, the normalised gradient of the field
// by central differences with step h:
//   g = (field(p + h x) - field(p - h x), ... y ..., ... z ...), n = normalize(g).
// A zero gradient (all six samples inside the set) gives (0, 0, 0); the caller
// then faces the normal towards the camera.
template <class Field>
JULIA_HD Vec3 estimate_normal(const Field& field, Vec3 p, float h) {
    // TODO julia.normal: the six samples and the normalised difference.
    // Stub: one sample at p, and a zero normal (the given code then faces it
    // towards the camera).
    GFX_TODO("julia.normal");
    (void)h;
    (void)field(p);
    return Vec3{0, 0, 0};
}

// julia.shade: the colour of a surface point p with unit normal n, seen from
// the direction `to_eye` (unit), Blinn-Phong (Blinn 1977) with two lights:
//   base = grey (0.8, 0.8, 0.8) | normal 0.5 + 0.5 n | position (p + box_half) / (2 box_half),
//   colour = base · (ambient + Σ_l vis_l max(0, n·l) colour_l)
//          + Σ_l vis_l specular max(0, n·h_l)^shininess colour_l,   h_l = normalize(l + to_eye),
// each channel clamped to [0, 1]. visibility[l] is 1 for a lit point, 0 in shadow.
JULIA_HD inline Vec3 shade(Vec3 p, Vec3 n, Vec3 to_eye, const ShadeSettings& s, const float visibility[2]) {
    // TODO julia.shade: the base colour of s.colouring, the two lights'
    // diffuse and specular terms weighted by visibility, clamped to [0, 1].
    // Stub: the base colour unlit, grey.
    GFX_TODO("julia.shade");
    (void)p, (void)n, (void)to_eye, (void)s, (void)visibility;
    return Vec3{0.8f, 0.8f, 0.8f};
}

// julia.shadow (extra): 1 when the light in direction l (unit) reaches the
// surface point p with normal n, 0 when the set is in the way: a second march
// with the same settings, from p + 4 max(m.epsilon, |p| relative_epsilon) n
// (off the surface, or it would hit at once) towards l, up to where that ray
// leaves the box. A hit is a shadow.
template <class Field>
JULIA_HD float shadow(const Field& field, Vec3 p, Vec3 n, Vec3 l, const MarchSettings& m) {
    // TODO julia.shadow (extra): march from p + offset n towards l.
    // Stub: every point lit.
    GFX_TODO("julia.shadow");
    (void)field, (void)p, (void)n, (void)l, (void)m;
    return 1.0f;
}

}  // namespace julia
