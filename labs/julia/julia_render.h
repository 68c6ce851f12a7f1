#pragma once
// julia_render.h: the given per-pixel work that ties the student's functions
// (julia.h) together. The kernels of the GPU path (julia_host.cu) and the
// threads of the CPU path (cpu_render.cpp) call these same bodies.
// The student's julia.h by angle brackets: the build's copy of it (first on the
// include path) and never the one beside this file, which is the stub.
#include <julia.h>

#include "julia_math.h"

namespace julia {

// The fractal itself as a distance field: direct marching calls the
// estimator at every step.
struct DirectField {
    Fractal fractal;
    JULIA_HD float operator()(Vec3 p) const { return distance_estimate(pos_to_quat(p, fractal.slice), fractal); }
};

struct RenderSettings {
    MarchSettings march;
    ShadeSettings shade;
    float normal_step = 1e-3f;  // h of the central differences
    Vec3 background{0.08f, 0.09f, 0.12f};
};

// Everything one frame depends on, for the CPU and the GPU renderer alike.
struct FrameSettings {
    Fractal fractal;
    bool use_volume = false;  // march the sampled volume (true) or the estimator itself
    VolumeGrid grid;          // the volume's resolution
    bool strided = false;     // build the volume with volume_strided
    View view;
    RenderSettings render;
};

// Whether two frames need the same volume: only c, the slice, the iteration
// count, escape radius, power, resolution and layout matter; the camera and
// the march settings never do.
inline bool same_volume(const FrameSettings& a, const FrameSettings& b) {
    auto same_q = [](const Quat& p, const Quat& q) { return p.r == q.r && p.i == q.i && p.j == q.j && p.k == q.k; };
    const Fractal &f = a.fractal, &g = b.fractal;
    return same_q(f.c, g.c) && same_q(f.slice.origin, g.slice.origin) && same_q(f.slice.ex, g.slice.ex) &&
           same_q(f.slice.ey, g.slice.ey) && same_q(f.slice.ez, g.slice.ez) && f.iterations == g.iterations &&
           f.escape_radius == g.escape_radius && f.power == g.power && a.grid.nx == b.grid.nx &&
           a.grid.ny == b.grid.ny && a.grid.nz == b.grid.nz && a.strided == b.strided;
}

// Blocks of threads for the volume kernels: 32 along the thread's x (a warp),
// 4 along y, 2 along z. For volume_strided the thread's x runs along the
// grid's z, so the grid of blocks is laid out over (nz, ny, nx).
inline Dim3 volume_block() { return {32, 4, 2}; }
inline Dim3 volume_blocks(const VolumeGrid& g, bool strided) {
    const Dim3 b = volume_block();
    const unsigned along_x = static_cast<unsigned>(strided ? g.nz : g.nx);
    const unsigned along_z = static_cast<unsigned>(strided ? g.nx : g.nz);
    return {(along_x + b.x - 1) / b.x, (static_cast<unsigned>(g.ny) + b.y - 1) / b.y, (along_z + b.z - 1) / b.z};
}
// Blocks of 16 x 16 pixels for the render kernel.
inline Dim3 render_block() { return {16, 16, 1}; }
inline Dim3 render_blocks(const View& v) {
    const Dim3 b = render_block();
    return {(static_cast<unsigned>(v.width) + b.x - 1) / b.x, (static_cast<unsigned>(v.height) + b.y - 1) / b.y, 1};
}

// One pixel: the camera ray, the box, the march, the normal, the shadows and
// the shading. A zero normal (the gradient vanished) faces the camera.
template <class Field>
JULIA_HD Vec3 render_pixel(const Field& field, const View& view, int x, int row, const RenderSettings& s) {
    const Ray ray = camera_ray(view, x, row);
    float t_enter = 0, t_exit = 0;
    if (!intersect_box(ray, box_half, t_enter, t_exit)) return s.background;
    const Hit hit = march(field, ray, t_enter, t_exit, s.march);
    if (!hit.hit) return s.background;
    Vec3 n = estimate_normal(field, hit.p, s.normal_step);
    if (dot(n, n) == 0.0f) n = -ray.dir;
    float visibility[2] = {1.0f, 1.0f};
    if (s.shade.shadows)
        for (int l = 0; l < 2; ++l) visibility[l] = shadow(field, hit.p, n, s.shade.lights[l].dir, s.march);
    return shade(hit.p, n, -ray.dir, s.shade, visibility);
}

// The render kernel's body: one thread per pixel, x fastest (image rows are
// contiguous), pixels[row · width + x] in RGBA8.
template <class Field>
JULIA_HD void render_thread(const ThreadIndex& t, const Field& field, const View& view, const RenderSettings& s,
                            std::uint32_t* pixels) {
    const int x = static_cast<int>(t.block.x * t.block_dim.x + t.thread.x);
    const int row = static_cast<int>(t.block.y * t.block_dim.y + t.thread.y);
    if (x >= view.width || row >= view.height) return;
    pixels[static_cast<long long>(row) * view.width + x] = pack_rgba8(render_pixel(field, view, x, row, s));
}

// The distance scene's picture of a distance value: grey = d / scale, with
// exact zeros (inside the set) in dark red so that they stand apart from
// small distances, and max_distance (the estimator's bound) in blue.
JULIA_HD inline Vec3 distance_colour(float d, float scale) {
    if (d == 0.0f) return {0.5f, 0.0f, 0.0f};
    if (d >= max_distance) return {0.0f, 0.0f, 1.0f};
    const float g = clamp01(d / scale);
    return {g, g, g};
}

// The distance scene: the estimator over the plane z = plane_z of the scene,
// x and y spanning [-box_half, box_half] across the image's pixel centres
// (the centre pixel of an odd-sized image lies exactly at x = y = 0).
JULIA_HD inline Vec3 distance_pixel(const Fractal& f, int x, int row, int width, int height, float plane_z,
                                    float scale) {
    const float px = width > 1 ? -box_half + 2.0f * box_half * static_cast<float>(x) / static_cast<float>(width - 1)
                               : 0.0f;
    const float py = height > 1 ? box_half - 2.0f * box_half * static_cast<float>(row) /
                                                 static_cast<float>(height - 1)
                                : 0.0f;
    return distance_colour(distance_estimate(pos_to_quat(Vec3{px, py, plane_z}, f.slice), f), scale);
}

}  // namespace julia
