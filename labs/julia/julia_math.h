#pragma once
// julia_math.h: the given maths of the julia lab, compiled twice: by nvcc for
// the GPU (where JULIA_HD is __host__ __device__) and by the host compiler for
// the CPU path that CI grades. Nothing here allocates or touches global state,
// so the same function gives the same float result on every CPU thread.
//
//   Vec3, Quat          3-vectors and quaternions (r + i·i + j·j + k·k)
//   mul_quat, sqr_quat  the Hamilton product and the square
//   Slice, pos_to_quat  the 3D slice of 4D space a point of the scene maps to
//   Fractal             c, the slice, the iterations and escape radius
//   View, camera_ray    one primary ray per pixel (pixel centres, y up)
//   intersect_box       the ray's [t_enter, t_exit] in the bounding box
//   ThreadIndex         blockIdx/threadIdx/blockDim/gridDim, on either path
#include <cmath>
#include <cstdint>

#ifdef __CUDACC__
#define JULIA_HD __host__ __device__
#else
#define JULIA_HD
#endif

#include <gfx/todo.h>

namespace julia {

// ---- vectors -----------------------------------------------------------------------------------

struct Vec3 {
    float x = 0, y = 0, z = 0;
};
JULIA_HD inline Vec3 make_vec3(float x, float y, float z) { return Vec3{x, y, z}; }
JULIA_HD inline Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
JULIA_HD inline Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
JULIA_HD inline Vec3 operator-(Vec3 a) { return {-a.x, -a.y, -a.z}; }
JULIA_HD inline Vec3 operator*(float s, Vec3 a) { return {s * a.x, s * a.y, s * a.z}; }
JULIA_HD inline Vec3 operator*(Vec3 a, float s) { return {s * a.x, s * a.y, s * a.z}; }
JULIA_HD inline Vec3 operator*(Vec3 a, Vec3 b) { return {a.x * b.x, a.y * b.y, a.z * b.z}; }
JULIA_HD inline float dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
JULIA_HD inline Vec3 cross(Vec3 a, Vec3 b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
JULIA_HD inline float length(Vec3 a) { return sqrtf(dot(a, a)); }
// A zero (or non-finite) vector stays zero: never a NaN from 0 / 0.
JULIA_HD inline Vec3 normalize(Vec3 a) {
    float len = length(a);
    return len > 0 && len < INFINITY ? (1.0f / len) * a : Vec3{0, 0, 0};
}
JULIA_HD inline float clamp01(float v) { return v < 0 ? 0.0f : (v > 1 ? 1.0f : v); }

// ---- quaternions ---------------------------------------------------------------------------------

// q = r + i·i + j·j + k·k, with i² = j² = k² = ijk = -1 (Hamilton).
struct Quat {
    float r = 0, i = 0, j = 0, k = 0;
};
JULIA_HD inline Quat operator+(Quat a, Quat b) { return {a.r + b.r, a.i + b.i, a.j + b.j, a.k + b.k}; }
JULIA_HD inline Quat operator*(float s, Quat a) { return {s * a.r, s * a.i, s * a.j, s * a.k}; }
// |q|² (may overflow to +inf for components beyond ~1.8e19; never NaN for finite q).
JULIA_HD inline float norm2(Quat q) { return q.r * q.r + q.i * q.i + q.j * q.j + q.k * q.k; }
// |q| without overflow or underflow of the squares: scaled by the largest
// component first, so any finite q gives a finite |q| (up to ~3.4e38).
JULIA_HD inline float length(Quat q) {
    float m = fmaxf(fmaxf(fabsf(q.r), fabsf(q.i)), fmaxf(fabsf(q.j), fabsf(q.k)));
    if (!(m > 0)) return m == 0 ? 0.0f : m;  // 0, or NaN passed on
    if (m == INFINITY) return INFINITY;
    float s = 1.0f / m;
    return m * sqrtf(norm2(s * q));
}
// The Hamilton product a b (not commutative).
JULIA_HD inline Quat mul_quat(Quat a, Quat b) {
    return {a.r * b.r - a.i * b.i - a.j * b.j - a.k * b.k,
            a.r * b.i + a.i * b.r + a.j * b.k - a.k * b.j,
            a.r * b.j - a.i * b.k + a.j * b.r + a.k * b.i,
            a.r * b.k + a.i * b.j - a.j * b.i + a.k * b.r};
}
// q² = (r² - i² - j² - k², 2 r i, 2 r j, 2 r k): cheaper than mul_quat(q, q).
JULIA_HD inline Quat sqr_quat(Quat q) {
    return {q.r * q.r - q.i * q.i - q.j * q.j - q.k * q.k, 2 * q.r * q.i, 2 * q.r * q.j, 2 * q.r * q.k};
}

// The 3D slice of quaternion space that the scene shows: a point p of the
// scene is the quaternion origin + p.x·ex + p.y·ey + p.z·ez. The default is
// the slice k = 0 with x, y, z along r, i, j (Norton 1982; Hart, Sandin &
// Kauffman 1989, section 3).
struct Slice {
    Quat origin{0, 0, 0, 0};
    Quat ex{1, 0, 0, 0};
    Quat ey{0, 1, 0, 0};
    Quat ez{0, 0, 1, 0};
};
JULIA_HD inline Quat pos_to_quat(Vec3 p, const Slice& s) {
    return s.origin + p.x * s.ex + p.y * s.ey + p.z * s.ez;
}

// What the distance estimator needs: the set is {q : z_{n+1} = z_n² + c,
// z_0 = q, stays bounded}; iterate at most `iterations` times, escaped once
// |z_n|² > escape_radius².
struct Fractal {
    Quat c{-0.2f, 0.6f, 0.2f, 0.2f};
    Slice slice;
    int iterations = 10;
    float escape_radius = 4.0f;
    int power = 2;  // 2: z² + c; 3: z³ + c (the julia.cubic extra)
};

// The scene's bounding box: the volume and every march cover [-box, box]³.
inline constexpr float box_half = 2.0f;
// The largest value the distance estimator returns (the box's width): the
// bound where the estimate breaks down (a vanishing derivative).
inline constexpr float max_distance = 4.0f;

// ---- rays ----------------------------------------------------------------------------------------

struct Ray {
    Vec3 origin, dir;  // dir has unit length
};

// A pinhole camera reduced to what a pixel's ray needs.
struct View {
    Vec3 eye{0, 0, 4};
    Vec3 forward{0, 0, -1}, right{1, 0, 0}, up{0, 1, 0};  // orthonormal
    float tan_half_fov = 0.41421356f;                      // tan(fov_y / 2)
    int width = 1, height = 1;
};

// The ray through the centre of pixel (x, row), row 0 the top row: window
// y = height - 1 - row (y up), pixel centres at integer window coordinates,
// NDC ±1 at the outer pixel edges (gfx/camera.h's mapping).
JULIA_HD inline Ray camera_ray(const View& v, int x, int row) {
    float ndc_x = (2.0f * (static_cast<float>(x) + 0.5f)) / static_cast<float>(v.width) - 1.0f;
    float wy = static_cast<float>(v.height - 1 - row);
    float ndc_y = (2.0f * (wy + 0.5f)) / static_cast<float>(v.height) - 1.0f;
    float aspect = static_cast<float>(v.width) / static_cast<float>(v.height);
    Vec3 d = v.forward + (ndc_x * aspect * v.tan_half_fov) * v.right + (ndc_y * v.tan_half_fov) * v.up;
    return Ray{v.eye, normalize(d)};
}

// The parameter interval [t_enter, t_exit] of the ray inside [-half, half]³
// (slab method, Kay & Kajiya 1986). t_enter is 0 when the origin is inside
// (the camera inside the box). Returns false when the ray misses. A zero
// direction component gives ±inf slabs, never NaN, unless the origin lies
// exactly on that slab's plane: that case is decided as inside.
JULIA_HD inline bool intersect_box(const Ray& ray, float half, float& t_enter, float& t_exit) {
    float lo = 0.0f, hi = INFINITY;
    const float o[3] = {ray.origin.x, ray.origin.y, ray.origin.z};
    const float d[3] = {ray.dir.x, ray.dir.y, ray.dir.z};
    for (int a = 0; a < 3; ++a) {
        if (d[a] == 0.0f) {
            if (o[a] < -half || o[a] > half) return false;
            continue;
        }
        float inv = 1.0f / d[a];
        float t0 = (-half - o[a]) * inv, t1 = (half - o[a]) * inv;
        if (t0 > t1) {
            float t = t0;
            t0 = t1;
            t1 = t;
        }
        lo = fmaxf(lo, t0);
        hi = fminf(hi, t1);
    }
    t_enter = lo;
    t_exit = hi;
    return lo <= hi;
}

// ---- the volume ---------------------------------------------------------------------------------

// nx x ny x nz samples of the distance estimator at the grid points of the
// box, vertex-centred: sample (x, y, z) lies at -box + 2 box (x, y, z) / (n - 1),
// so the box's corners are samples. Stored x fastest: i = x + nx (y + ny z).
struct VolumeGrid {
    int nx = 64, ny = 64, nz = 64;
};
JULIA_HD inline float grid_coordinate(int i, int n) {
    return n > 1 ? -box_half + (2.0f * box_half) * static_cast<float>(i) / static_cast<float>(n - 1) : 0.0f;
}
JULIA_HD inline Vec3 grid_point(int x, int y, int z, const VolumeGrid& g) {
    return {grid_coordinate(x, g.nx), grid_coordinate(y, g.ny), grid_coordinate(z, g.nz)};
}

// What tex3D<float>(texture, u, v, w) returns for a float texture with
// cudaFilterModeLinear, cudaAddressModeClamp and unnormalised coordinates
// (CUDA C++ Programming Guide, "Texture Fetching", linear filtering): texel
// (x, y, z) has its centre at (x + 0.5, y + 0.5, z + 0.5); with
// x_B = u - 0.5, i = floor(x_B) and alpha = frac(x_B) (likewise for v, w),
// the result blends the 8 texels i..i+1, indices clamped to the array, with
// weights held in 9-bit fixed point (8 fractional bits): alpha is rounded to
// a multiple of 1/256 here as on the GPU. The CPU path samples through this;
// the GPU through the texture unit.
struct CpuTexture3D {
    const float* data = nullptr;
    int nx = 0, ny = 0, nz = 0;
    JULIA_HD float texel(int x, int y, int z) const {
        x = x < 0 ? 0 : (x >= nx ? nx - 1 : x);
        y = y < 0 ? 0 : (y >= ny ? ny - 1 : y);
        z = z < 0 ? 0 : (z >= nz ? nz - 1 : z);
        return data[x + nx * (y + ny * z)];
    }
    JULIA_HD float sample(float u, float v, float w) const {
        float xb = u - 0.5f, yb = v - 0.5f, zb = w - 0.5f;
        // A NaN coordinate reads texel 0 rather than an undefined index.
        if (!(xb == xb) || !(yb == yb) || !(zb == zb)) return texel(0, 0, 0);
        xb = fminf(fmaxf(xb, -1.0f), static_cast<float>(nx));
        yb = fminf(fmaxf(yb, -1.0f), static_cast<float>(ny));
        zb = fminf(fmaxf(zb, -1.0f), static_cast<float>(nz));
        float fx = floorf(xb), fy = floorf(yb), fz = floorf(zb);
        int i = static_cast<int>(fx), j = static_cast<int>(fy), k = static_cast<int>(fz);
        float a = rintf((xb - fx) * 256.0f) / 256.0f;
        float b = rintf((yb - fy) * 256.0f) / 256.0f;
        float c = rintf((zb - fz) * 256.0f) / 256.0f;
        float c00 = (1 - a) * texel(i, j, k) + a * texel(i + 1, j, k);
        float c10 = (1 - a) * texel(i, j + 1, k) + a * texel(i + 1, j + 1, k);
        float c01 = (1 - a) * texel(i, j, k + 1) + a * texel(i + 1, j, k + 1);
        float c11 = (1 - a) * texel(i, j + 1, k + 1) + a * texel(i + 1, j + 1, k + 1);
        float c0 = (1 - b) * c00 + b * c10, c1 = (1 - b) * c01 + b * c11;
        return (1 - c) * c0 + c * c1;
    }
};

#ifdef __CUDACC__
// The same lookup through a CUDA texture object (the GPU path).
struct GpuTexture3D {
    cudaTextureObject_t texture = 0;
    int nx = 0, ny = 0, nz = 0;
    JULIA_HD float sample(float u, float v, float w) const {
#ifdef __CUDA_ARCH__
        return tex3D<float>(texture, u, v, w);
#else
        (void)u, (void)v, (void)w;
        return 0.0f;  // never called on the host
#endif
    }
};
#endif

// ---- marching and shading settings -----------------------------------------------------------

// Sphere tracing (Hart, Sandin & Kauffman 1989; Hart 1996): step by
// step_factor · d; a hit when d < max(epsilon, t · relative_epsilon).
struct MarchSettings {
    float step_factor = 0.9f;  // a: 1 is the estimator's bound, smaller is safer
    float epsilon = 1e-3f;     // the surface: d below this is a hit
    int max_steps = 128;       // then the ray counts as a miss
};
// The float resolution at distance t, relative: 2^-20 t is 8 units in the last
// place of t. Below it t + a d == t and the march would stand still.
inline constexpr float relative_epsilon = 9.5367431640625e-7f;  // 2^-20

struct Hit {
    bool hit = false;
    float t = 0;  // along the ray
    Vec3 p;       // origin + t dir
    int steps = 0;
};

enum class Colouring : int { grey = 0, normal = 1, position = 2 };

// A directional light: `dir` points towards the light (unit length).
struct Light {
    Vec3 dir;
    Vec3 colour;
};
struct ShadeSettings {
    Colouring colouring = Colouring::normal;
    Light lights[2] = {{{0.5773503f, 0.5773503f, 0.5773503f}, {0.85f, 0.85f, 0.8f}},
                       {{-0.7071068f, 0.0f, 0.7071068f}, {0.25f, 0.25f, 0.35f}}};
    float ambient = 0.15f;
    float specular = 0.3f;
    float shininess = 32.0f;
    bool shadows = false;  // the julia.shadow extra
};

// ---- pixels --------------------------------------------------------------------------------------

// gfx::to_unorm8 on the device: clamp to [0, 1], floor(255 v + 0.5), NaN to 0.
JULIA_HD inline std::uint32_t to_unorm8(float v) {
    if (!(v > 0)) return 0;
    if (v >= 1) return 255;
    return static_cast<std::uint32_t>(floorf(255.0f * v + 0.5f));
}
// RGBA8 in memory order r, g, b, a (gfx::Rgba8, CUDA's uchar4, GL_RGBA8).
JULIA_HD inline std::uint32_t pack_rgba8(Vec3 c) {
    return to_unorm8(c.x) | (to_unorm8(c.y) << 8) | (to_unorm8(c.z) << 16) | (255u << 24);
}

// ---- threads -------------------------------------------------------------------------------------

// CUDA's built-in indices as one value, so that a kernel's body is an
// ordinary function: on the GPU, ThreadIndex::current() reads blockIdx and
// friends; the CPU path runs the same body for every (block, thread) of the
// same launch configuration.
struct Dim3 {
    unsigned x = 1, y = 1, z = 1;
};
struct ThreadIndex {
    Dim3 block, thread, block_dim, grid_dim;
#ifdef __CUDACC__
    __device__ static ThreadIndex current() {
        return {{blockIdx.x, blockIdx.y, blockIdx.z},
                {threadIdx.x, threadIdx.y, threadIdx.z},
                {blockDim.x, blockDim.y, blockDim.z},
                {gridDim.x, gridDim.y, gridDim.z}};
    }
#endif
};

// ---- stubs on the GPU ----------------------------------------------------------------------------

// A GFX_TODO reached in device code cannot call the host's gfx::todo_reached:
// there it sets the task's bit in a device variable, and the host reads the
// bits back after each frame (collect_device_todos below, called by julia_host.cu) and
// reports them as the CPU path does.
inline constexpr const char* task_names[] = {
    "julia.distance", "julia.volume", "julia.volume_strided", "julia.volume_lookup", "julia.march",
    "julia.normal",   "julia.shade",  "julia.shadow",         "julia.cubic",         "julia.gpu_volume",
    "julia.gpu_render"};
inline constexpr int task_count = sizeof(task_names) / sizeof(task_names[0]);
JULIA_HD constexpr bool same_name(const char* a, const char* b) {
    while (*a && *a == *b) ++a, ++b;
    return *a == *b;
}
JULIA_HD constexpr int task_index(const char* name) {
    for (int i = 0; i < task_count; ++i)
        if (same_name(name, task_names[i])) return i;
    return task_count;  // unknown: bit task_count, reported as "julia.unknown_task"
}

}  // namespace julia

#ifdef __CUDACC__
// One copy per .cu file that includes this (only julia_host.cu launches kernels).
static __device__ unsigned int julia_device_todo_mask = 0;
#include "cuda_check.h"
namespace julia {
// Reports the stubs that device code reached (the mask's bits) as the CPU
// path's GFX_TODO does. Given code: julia_host.cu calls it after each frame;
// it sits here because the mask is one per .cu file, the kernels' own.
static inline void collect_device_todos() {
    unsigned mask = 0;
    JULIA_CUDA_CHECK(cudaMemcpyFromSymbol(&mask, julia_device_todo_mask, sizeof mask));
    for (int i = 0; i < task_count; ++i)
        if (mask & (1u << i)) gfx::todo_reached(task_names[i]);
}
}  // namespace julia
#endif
#ifdef __CUDA_ARCH__
#undef GFX_TODO
#define GFX_TODO(name) atomicOr(&julia_device_todo_mask, 1u << ::julia::task_index(name))
#endif
