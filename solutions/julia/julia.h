/* julia.h: quaternion Julia sets, rendered by sphere tracing. The reference solution.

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
    float dr = 1.0f;
    const float escape2 = f.escape_radius * f.escape_radius;
    bool escaped = false;
    for (int n = 0; n < f.iterations; ++n) {
        float r = length(z);
        dr = 3.0f * r * r * dr;
        z = mul_quat(sqr_quat(z), z) + f.c;
        if (norm2(z) > escape2) {
            escaped = true;
            break;
        }
    }
    if (!escaped) return 0.0f;
    const float r = length(z);
    if (!(dr < INFINITY)) return 0.0f;  // NaN or overflowed: closer than float can tell
    if (dr == 0.0f) return max_distance;
    float d = 0.5f * (r / dr) * logf(r);
    return d < max_distance ? d : max_distance;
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
    Quat dz{1.0f, 0.0f, 0.0f, 0.0f};
    const float escape2 = f.escape_radius * f.escape_radius;
    bool escaped = false;
    for (int n = 0; n < f.iterations; ++n) {
        dz = 2.0f * mul_quat(z, dz);  // uses z_n: before z moves on
        z = sqr_quat(z) + f.c;
        if (norm2(z) > escape2) {
            escaped = true;
            break;
        }
    }
    if (!escaped) return 0.0f;
    const float r = length(z), dr = length(dz);
    if (!(dr < INFINITY)) return 0.0f;
    if (dr == 0.0f) return max_distance;
    float d = 0.5f * (r / dr) * logf(r);
    return d < max_distance ? d : max_distance;
}

// julia.volume: the volume kernel's body, one thread per sample, x fastest so
// that the 32 threads of a warp write 32 neighbouring floats (coalesced):
//   x = block.x · block_dim.x + thread.x, likewise y and z;
//   threads past the grid's edge do nothing;
//   out[x + nx (y + ny z)] = distance_estimate(pos_to_quat(grid_point(x, y, z, g), f.slice), f).
JULIA_HD inline void volume_coalesced(const ThreadIndex& t, const Fractal& f, const VolumeGrid& g, float* out) {
    const int x = static_cast<int>(t.block.x * t.block_dim.x + t.thread.x);
    const int y = static_cast<int>(t.block.y * t.block_dim.y + t.thread.y);
    const int z = static_cast<int>(t.block.z * t.block_dim.z + t.thread.z);
    if (x >= g.nx || y >= g.ny || z >= g.nz) return;
    const Quat q = pos_to_quat(grid_point(x, y, z, g), f.slice);
    out[x + g.nx * (y + g.ny * z)] = distance_estimate(q, f);
}

// julia.volume_strided: the same values into the same layout, but with the
// thread's x index running along z (and its z along x), so that neighbouring
// threads of a warp write floats nx·ny apart: the uncoalesced variant, to time
// against volume_coalesced.
JULIA_HD inline void volume_strided(const ThreadIndex& t, const Fractal& f, const VolumeGrid& g, float* out) {
    const int z = static_cast<int>(t.block.x * t.block_dim.x + t.thread.x);
    const int y = static_cast<int>(t.block.y * t.block_dim.y + t.thread.y);
    const int x = static_cast<int>(t.block.z * t.block_dim.z + t.thread.z);
    if (x >= g.nx || y >= g.ny || z >= g.nz) return;
    const Quat q = pos_to_quat(grid_point(x, y, z, g), f.slice);
    out[x + g.nx * (y + g.ny * z)] = distance_estimate(q, f);
}

// julia.volume_lookup: the distance field stored in the volume. A point p of
// the box maps to the texture coordinate of the grid point it equals:
//   u = (p.x + box_half) / (2 box_half) · (nx - 1) + 0.5   (texel centres at i + 0.5),
// likewise v, w; return texture.sample(u, v, w) (trilinear, clamped at the edges).
template <class Texture>
struct VolumeField {
    Texture texture;  // CpuTexture3D or GpuTexture3D, with the grid's nx, ny, nz
    JULIA_HD float operator()(Vec3 p) const {
        const float s = 1.0f / (2.0f * box_half);
        const float u = (p.x + box_half) * s * static_cast<float>(texture.nx - 1) + 0.5f;
        const float v = (p.y + box_half) * s * static_cast<float>(texture.ny - 1) + 0.5f;
        const float w = (p.z + box_half) * s * static_cast<float>(texture.nz - 1) + 0.5f;
        return texture.sample(u, v, w);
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
    float t = t_enter;
    for (int step = 0; step < m.max_steps; ++step) {
        const Vec3 p = ray.origin + t * ray.dir;
        const float d = field(p);
        if (d < fmaxf(m.epsilon, t * relative_epsilon)) return Hit{true, t, p, step};
        t += m.step_factor * d;
        if (t > t_exit) break;
    }
    return Hit{};
}

// julia.normal: the surface normal at p, the normalised gradient of the field
// by central differences with step h:
//   g = (field(p + h x) - field(p - h x), ... y ..., ... z ...), n = normalize(g).
// A zero gradient (all six samples inside the set) gives (0, 0, 0); the caller
// then faces the normal towards the camera.
template <class Field>
JULIA_HD Vec3 estimate_normal(const Field& field, Vec3 p, float h) {
    const Vec3 dx{h, 0, 0}, dy{0, h, 0}, dz{0, 0, h};
    const Vec3 g{field(p + dx) - field(p - dx), field(p + dy) - field(p - dy), field(p + dz) - field(p - dz)};
    return normalize(g);
}

// julia.shade: the colour of a surface point p with unit normal n, seen from
// the direction `to_eye` (unit), Blinn-Phong (Blinn 1977) with two lights:
//   base = grey (0.8, 0.8, 0.8) | normal 0.5 + 0.5 n | position (p + box_half) / (2 box_half),
//   colour = base · (ambient + Σ_l vis_l max(0, n·l) colour_l)
//          + Σ_l vis_l specular max(0, n·h_l)^shininess colour_l,   h_l = normalize(l + to_eye),
// each channel clamped to [0, 1]. visibility[l] is 1 for a lit point, 0 in shadow.
JULIA_HD inline Vec3 shade(Vec3 p, Vec3 n, Vec3 to_eye, const ShadeSettings& s, const float visibility[2]) {
    Vec3 base{0.8f, 0.8f, 0.8f};
    if (s.colouring == Colouring::normal) base = Vec3{0.5f, 0.5f, 0.5f} + 0.5f * n;
    else if (s.colouring == Colouring::position)
        base = (1.0f / (2.0f * box_half)) * (p + Vec3{box_half, box_half, box_half});
    Vec3 diffuse{s.ambient, s.ambient, s.ambient}, highlight{0, 0, 0};
    for (int l = 0; l < 2; ++l) {
        const Light& light = s.lights[l];
        const float ndotl = fmaxf(0.0f, dot(n, light.dir));
        diffuse = diffuse + (visibility[l] * ndotl) * light.colour;
        const Vec3 h = normalize(light.dir + to_eye);
        const float spec = ndotl > 0 ? powf(fmaxf(0.0f, dot(n, h)), s.shininess) : 0.0f;
        highlight = highlight + (visibility[l] * s.specular * spec) * light.colour;
    }
    const Vec3 c = base * diffuse + highlight;
    return {clamp01(c.x), clamp01(c.y), clamp01(c.z)};
}

// julia.shadow (extra): 1 when the light in direction l (unit) reaches the
// surface point p with normal n, 0 when the set is in the way: a second march
// with the same settings, from p + 4 max(m.epsilon, |p| relative_epsilon) n
// (off the surface, or it would hit at once) towards l, up to where that ray
// leaves the box. A hit is a shadow.
template <class Field>
JULIA_HD float shadow(const Field& field, Vec3 p, Vec3 n, Vec3 l, const MarchSettings& m) {
    const float offset = 4.0f * fmaxf(m.epsilon, length(p) * relative_epsilon);
    const Ray ray{p + offset * n, l};
    float t_enter = 0, t_exit = 0;
    if (!intersect_box(ray, box_half, t_enter, t_exit)) return 1.0f;
    return march(field, ray, t_enter, t_exit, m).hit ? 0.0f : 1.0f;
}

}  // namespace julia
