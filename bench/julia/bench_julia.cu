// bench-julia: the julia lab's GPU measurements, each against its floor.
//
//   bench-julia [--manifest labs/julia/lab.toml] [--quick]
//
// 1. The chip's two ceilings, measured here: FP32 fused multiply-add rate
//    (independent FMA chains in every thread) and device-memory bandwidth (a
//    1 GiB device-to-device copy, bytes read plus written).
// 2. The volume kernel (the solution's volume_coalesced / volume_strided through
//    GpuRenderer) at 256^3 and 512^3, CUDA-event time of the kernel alone.
//    Floor: max(FLOPs / FP32 rate, 4 bytes per voxel / bandwidth), with the
//    FLOPs counted from the iterations each voxel really runs (a counting
//    kernel over the same grid).
// 3. One 1920x1080 frame of direct marching and of volume marching (256^3),
//    render kernel only, for several block shapes. Floor: the FLOPs of the
//    distance-estimator calls and march steps each pixel really makes,
//    counted by a counting field over the same frame.
// 4. --manifest: every julia-scene case of lab.toml rendered on the CPU and the
//    GPU; the largest channel difference and the share of pixels over the
//    case's tolerance.
// Prints a table; the last line is one JSON object with every number.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include <gfx/manifest.h>
#include <nlohmann/json.hpp>

#include "cpu_render.h"
#include "cuda_check.h"
#include "gpu.h"
#include "julia_render.h"
#include "scenes.h"
#include "window_interop.h"

using namespace julia;

namespace {

// ---- ceilings ---------------------------------------------------------------------------------------

__global__ void fma_kernel(float* out, int rounds, float a, float b) {
    float x[8];
    for (int i = 0; i < 8; ++i) x[i] = threadIdx.x * 1e-3f + i;
    for (int r = 0; r < rounds; ++r)
#pragma unroll
        for (int i = 0; i < 8; ++i) x[i] = fmaf(x[i], a, b);
    float s = 0;
    for (int i = 0; i < 8; ++i) s += x[i];
    if (s == 1234.5f) out[0] = s;  // keeps the work; never true in practice
}

double fp32_tflops() {
    cudaDeviceProp prop{};
    JULIA_CUDA_CHECK(cudaGetDeviceProperties(&prop, 0));
    float* out = nullptr;
    JULIA_CUDA_CHECK(cudaMalloc(&out, 4));
    const int blocks = prop.multiProcessorCount * 8, threads = 256, rounds = 8192;
    CudaTimer timer;
    double best = 0;
    for (int run = 0; run < 5; ++run) {
        timer.start();
        fma_kernel<<<blocks, threads>>>(out, rounds, 0.999f, 1e-4f);
        JULIA_CUDA_CHECK(cudaGetLastError());
        timer.stop();
        double ms = timer.milliseconds();
        double flops = 2.0 * 8 * rounds * double(blocks) * threads;
        if (run > 0) best = std::max(best, flops / (ms * 1e-3) / 1e12);
    }
    JULIA_CUDA_CHECK(cudaFree(out));
    return best;
}

double bandwidth_gbs() {
    const std::size_t bytes = std::size_t(1) << 30;
    void *a = nullptr, *b = nullptr;
    JULIA_CUDA_CHECK(cudaMalloc(&a, bytes));
    JULIA_CUDA_CHECK(cudaMalloc(&b, bytes));
    JULIA_CUDA_CHECK(cudaMemset(a, 1, bytes));
    CudaTimer timer;
    double best = 0;
    for (int run = 0; run < 6; ++run) {
        timer.start();
        JULIA_CUDA_CHECK(cudaMemcpy(b, a, bytes, cudaMemcpyDeviceToDevice));
        timer.stop();
        double ms = timer.milliseconds();
        if (run > 0) best = std::max(best, 2.0 * bytes / (ms * 1e-3) / 1e9);
    }
    JULIA_CUDA_CHECK(cudaFree(a));
    JULIA_CUDA_CHECK(cudaFree(b));
    return best;
}

// ---- FLOP counts --------------------------------------------------------------------------------------

// FLOPs of the solution's distance_estimate (julia.h), counted from its source
// (a fused multiply-add counts 2): per iteration mul_quat 28, the factor 2 4,
// sqr_quat 13, + c 4, norm2 7: 56. Per call: pos_to_quat 24, the two lengths,
// the quotient, the log and the clamp ~50: 74. Per march step: p = o + t d,
// the threshold, t += a d: 10. Per pixel: ray, box, normal's differences,
// shading: ~150 (direct) (the normal's six calls are counted as calls).
constexpr double flops_per_iteration = 56, flops_per_call = 74, flops_per_step = 10, flops_per_pixel = 150;

__device__ int iterations_run(Quat z, const Fractal& f) {
    const float escape2 = f.escape_radius * f.escape_radius;
    for (int n = 0; n < f.iterations; ++n) {
        z = sqr_quat(z) + f.c;
        if (norm2(z) > escape2) return n + 1;
    }
    return f.iterations;
}

// A distance field that counts, per pixel (the thread's own slot), the calls and
// the iterations they run, then answers as the direct field does.
struct CountingField {
    DirectField field;
    unsigned long long* calls;
    unsigned long long* iterations;
    int width;
    __device__ float operator()(Vec3 p) const {
        const int x = blockIdx.x * blockDim.x + threadIdx.x, row = blockIdx.y * blockDim.y + threadIdx.y;
        const long long i = static_cast<long long>(row) * width + x;
        calls[i] += 1;
        iterations[i] += iterations_run(pos_to_quat(p, field.fractal.slice), field.fractal);
        return field(p);
    }
};

__global__ void counting_render(CountingField field, View view, RenderSettings s, std::uint32_t* pixels) {
    render_thread(ThreadIndex::current(), field, view, s, pixels);
}

// total[0]: the iterations the voxels run. total[1]: what a warp must run, its
// slowest lane's iterations times 32 (lanes step together; the ones done wait),
// with the warps laid out as the volume kernel's (x fastest, or z for strided).
__global__ void volume_iterations(Fractal f, VolumeGrid g, bool strided, unsigned long long* total) {
    __shared__ unsigned long long block_sum, block_simt;
    if (threadIdx.x == 0 && threadIdx.y == 0 && threadIdx.z == 0) block_sum = block_simt = 0;
    __syncthreads();
    int x = blockIdx.x * blockDim.x + threadIdx.x, y = blockIdx.y * blockDim.y + threadIdx.y,
        z = blockIdx.z * blockDim.z + threadIdx.z;
    if (strided) {
        const int t = x;
        x = z;
        z = t;
    }
    int n = 0;
    if (x < g.nx && y < g.ny && z < g.nz) n = iterations_run(pos_to_quat(grid_point(x, y, z, g), f.slice), f);
    atomicAdd(&block_sum, static_cast<unsigned long long>(n));
    int slowest = n;
    for (int lane = 16; lane > 0; lane /= 2) slowest = max(slowest, __shfl_xor_sync(0xffffffffu, slowest, lane));
    if ((threadIdx.x & 31) == 0) atomicAdd(&block_simt, 32ull * static_cast<unsigned long long>(slowest));
    __syncthreads();
    if (threadIdx.x == 0 && threadIdx.y == 0 && threadIdx.z == 0) {
        atomicAdd(&total[0], block_sum);
        atomicAdd(&total[1], block_simt);
    }
}

struct FrameCount {
    double calls = 0, iterations = 0, pixels = 0;
    double simt_flops = 0;  // each warp of a 16x16 block at its slowest lane's FLOPs, times 32
    // The heaviest warp's FLOPs (32 x its slowest lane): a warp issues at most
    // one instruction a cycle on one of an SM's 4 schedulers, so no schedule
    // ends before that warp has run at a quarter of one SM's rate.
    double heaviest_warp_flops = 0;
    std::vector<float> pixel_flops;  // per pixel, row-major (the tile orders below)
    double flops() const {
        return iterations * flops_per_iteration + calls * (flops_per_call + flops_per_step) + pixels * flops_per_pixel;
    }
};

FrameCount count_direct_frame(const FrameSettings& s) {
    const long long n = static_cast<long long>(s.view.width) * s.view.height;
    unsigned long long *calls = nullptr, *its = nullptr;
    std::uint32_t* pixels = nullptr;
    JULIA_CUDA_CHECK(cudaMalloc(&calls, n * 8));
    JULIA_CUDA_CHECK(cudaMalloc(&its, n * 8));
    JULIA_CUDA_CHECK(cudaMalloc(&pixels, n * 4));
    JULIA_CUDA_CHECK(cudaMemset(calls, 0, n * 8));
    JULIA_CUDA_CHECK(cudaMemset(its, 0, n * 8));
    CountingField field{DirectField{s.fractal}, calls, its, s.view.width};
    counting_render<<<dim3(render_blocks(s.view).x, render_blocks(s.view).y), dim3(16, 16)>>>(field, s.view, s.render, pixels);
    JULIA_CUDA_CHECK(cudaGetLastError());
    std::vector<unsigned long long> c(n), i(n);
    JULIA_CUDA_CHECK(cudaMemcpy(c.data(), calls, n * 8, cudaMemcpyDeviceToHost));
    JULIA_CUDA_CHECK(cudaMemcpy(i.data(), its, n * 8, cudaMemcpyDeviceToHost));
    FrameCount out;
    for (long long k = 0; k < n; ++k) {
        out.calls += double(c[k]);
        out.iterations += double(i[k]);
    }
    out.pixels = double(n);
    // A 16x16 block's warp w holds its rows 2w and 2w + 1 (threads numbered x + 16 y).
    const int w = s.view.width, h = s.view.height;
    auto pixel_flops = [&](int x, int row) {
        if (x >= w || row >= h) return 0.0;
        const long long k = static_cast<long long>(row) * w + x;
        return double(i[k]) * flops_per_iteration + double(c[k]) * (flops_per_call + flops_per_step) + flops_per_pixel;
    };
    out.pixel_flops.resize(static_cast<std::size_t>(n));
    for (int row = 0; row < h; ++row)
        for (int x = 0; x < w; ++x) out.pixel_flops[static_cast<std::size_t>(row) * w + x] = float(pixel_flops(x, row));
    for (int by = 0; by < h; by += 16)
        for (int bx = 0; bx < w; bx += 16)
            for (int r = 0; r < 16; r += 2) {
                double slowest = 0;
                for (int lane = 0; lane < 32; ++lane) slowest = std::max(slowest, pixel_flops(bx + lane % 16, by + r + lane / 16));
                out.simt_flops += 32 * slowest;
                out.heaviest_warp_flops = std::max(out.heaviest_warp_flops, 32 * slowest);
            }
    cudaFree(calls);
    cudaFree(its);
    cudaFree(pixels);
    return out;
}

// A volume field that counts its calls (texture fetches) per pixel.
struct CountingVolumeField {
    VolumeField<GpuTexture3D> field;
    unsigned long long* calls;
    int width;
    __device__ float operator()(Vec3 p) const {
        const int x = blockIdx.x * blockDim.x + threadIdx.x, row = blockIdx.y * blockDim.y + threadIdx.y;
        calls[static_cast<long long>(row) * width + x] += 1;
        return field(p);
    }
};
__global__ void counting_volume_render(CountingVolumeField field, View view, RenderSettings s, std::uint32_t* pixels) {
    render_thread(ThreadIndex::current(), field, view, s, pixels);
}

// The distance and field scenes' work on the GPU (the lab runs them on the
// CPU only): the same bodies, to compare the device's arithmetic with the host's.
__global__ void distance_scene_kernel(Fractal f, int width, int height, float plane, float scale,
                                      std::uint32_t* pixels) {
    const int x = blockIdx.x * blockDim.x + threadIdx.x, row = blockIdx.y * blockDim.y + threadIdx.y;
    if (x >= width || row >= height) return;
    pixels[row * width + x] = pack_rgba8(distance_pixel(f, x, row, width, height, plane, scale));
}
__global__ void field_volume_kernel(Fractal f, VolumeGrid g, bool strided, float* out) {
    if (strided) volume_strided(ThreadIndex::current(), f, g, out);
    else volume_coalesced(ThreadIndex::current(), f, g, out);
}

// A volume of the bench's own behind a texture object, built as julia_host.cu
// builds the renderer's (the coalesced kernel, a 3D cudaArray, trilinear).
struct BenchVolume {
    float* linear = nullptr;
    cudaArray_t array = nullptr;
    cudaTextureObject_t texture = 0;
    VolumeGrid grid;
    BenchVolume(const Fractal& f, VolumeGrid g) : grid(g) {
        const std::size_t count = std::size_t(g.nx) * g.ny * g.nz;
        JULIA_CUDA_CHECK(cudaMalloc(&linear, count * sizeof(float)));
        const Dim3 b = volume_block(), n = volume_blocks(g, false);
        field_volume_kernel<<<dim3(n.x, n.y, n.z), dim3(b.x, b.y, b.z)>>>(f, g, false, linear);
        JULIA_CUDA_CHECK(cudaGetLastError());
        const cudaChannelFormatDesc channel = cudaCreateChannelDesc<float>();
        const cudaExtent extent = make_cudaExtent(std::size_t(g.nx), g.ny, g.nz);
        JULIA_CUDA_CHECK(cudaMalloc3DArray(&array, &channel, extent));
        cudaMemcpy3DParms copy = {};
        copy.srcPtr = make_cudaPitchedPtr(linear, g.nx * sizeof(float), g.nx, g.ny);
        copy.dstArray = array;
        copy.extent = extent;
        copy.kind = cudaMemcpyDeviceToDevice;
        JULIA_CUDA_CHECK(cudaMemcpy3D(&copy));
        cudaResourceDesc resource = {};
        resource.resType = cudaResourceTypeArray;
        resource.res.array.array = array;
        cudaTextureDesc desc = {};
        desc.addressMode[0] = desc.addressMode[1] = desc.addressMode[2] = cudaAddressModeClamp;
        desc.filterMode = cudaFilterModeLinear;
        desc.readMode = cudaReadModeElementType;
        JULIA_CUDA_CHECK(cudaCreateTextureObject(&texture, &resource, &desc, nullptr));
    }
    ~BenchVolume() {
        cudaDestroyTextureObject(texture);
        cudaFreeArray(array);
        cudaFree(linear);
    }
    BenchVolume(const BenchVolume&) = delete;
    BenchVolume& operator=(const BenchVolume&) = delete;
    GpuTexture3D gpu_texture() const { return {texture, grid.nx, grid.ny, grid.nz}; }
};

// Texture fetches per frame of volume marching (each VolumeField call is one
// trilinear fetch).
double count_volume_frame(const FrameSettings& s, const BenchVolume& v) {
    const long long n = static_cast<long long>(s.view.width) * s.view.height;
    unsigned long long* calls = nullptr;
    std::uint32_t* pixels = nullptr;
    JULIA_CUDA_CHECK(cudaMalloc(&calls, n * 8));
    JULIA_CUDA_CHECK(cudaMalloc(&pixels, n * 4));
    JULIA_CUDA_CHECK(cudaMemset(calls, 0, n * 8));
    CountingVolumeField field{VolumeField<GpuTexture3D>{v.gpu_texture()}, calls, s.view.width};
    const Dim3 b = render_block(), g = render_blocks(s.view);
    counting_volume_render<<<dim3(g.x, g.y), dim3(b.x, b.y)>>>(field, s.view, s.render, pixels);
    JULIA_CUDA_CHECK(cudaGetLastError());
    std::vector<unsigned long long> c(n);
    JULIA_CUDA_CHECK(cudaMemcpy(c.data(), calls, n * 8, cudaMemcpyDeviceToHost));
    double total = 0;
    for (unsigned long long k : c) total += double(k);
    JULIA_CUDA_CHECK(cudaFree(calls));
    JULIA_CUDA_CHECK(cudaFree(pixels));
    return total;
}

// ---- timed kernels: the render kernel at several block shapes ---------------------------------------

__global__ void direct_kernel(Fractal f, View view, RenderSettings s, std::uint32_t* pixels) {
    render_thread(ThreadIndex::current(), DirectField{f}, view, s, pixels);
}
__global__ void volume_kernel_bench(GpuTexture3D t, View view, RenderSettings s, std::uint32_t* pixels) {
    render_thread(ThreadIndex::current(), VolumeField<GpuTexture3D>{t}, view, s, pixels);
}

// The direct march with the blocks taken in another order: block i of a 1D
// launch renders tile order[i]. The hardware starts blocks in index order; in
// raster order the tiles over the set, whose rays run longest, start midway
// and trail the frame. Taken first, their latency overlaps the light tiles'.
__global__ void direct_kernel_ordered(Fractal f, View view, RenderSettings s, const uint2* order,
                                      std::uint32_t* pixels) {
    ThreadIndex t = ThreadIndex::current();
    const uint2 tile = order[blockIdx.x];
    t.block = {tile.x, tile.y, 0};
    render_thread(t, DirectField{f}, view, s, pixels);
}

double median(std::vector<double> v);

// Tiles of b x b pixels, in raster order, centre first (by the tile centre's
// distance from the image's: a guess that needs no counts) or heaviest first
// (by the FLOPs the counting kernel found in each: the previous frame's costs,
// which an interactive viewer has).
std::vector<uint2> tile_order(const FrameCount& count, int w, int h, unsigned b, const std::string& how) {
    const unsigned tx = (unsigned(w) + b - 1) / b, ty = (unsigned(h) + b - 1) / b;
    std::vector<uint2> tiles;
    std::vector<double> key;
    for (unsigned y = 0; y < ty; ++y)
        for (unsigned x = 0; x < tx; ++x) {
            tiles.push_back(make_uint2(x, y));
            double cost = 0;
            for (unsigned r = y * b; r < std::min(unsigned(h), (y + 1) * b); ++r)
                for (unsigned c = x * b; c < std::min(unsigned(w), (x + 1) * b); ++c)
                    cost += count.pixel_flops[std::size_t(r) * w + c];
            const double dx = (x + 0.5) * b - 0.5 * w, dy = (y + 0.5) * b - 0.5 * h;
            key.push_back(how == "heaviest first" ? -cost : how == "centre first" ? dx * dx + dy * dy : 0.0);
        }
    std::vector<std::size_t> index(tiles.size());
    for (std::size_t i = 0; i < index.size(); ++i) index[i] = i;
    std::stable_sort(index.begin(), index.end(), [&](std::size_t a, std::size_t c) { return key[a] < key[c]; });
    std::vector<uint2> out;
    for (std::size_t i : index) out.push_back(tiles[i]);
    return out;
}

// The 1920x1080 direct frame in three tile orders at two block sizes: the same
// pixels (checked against raster order's) in a different start order.
nlohmann::json time_tile_orders(const FrameSettings& s, const FrameCount& count, double floor_ms, bool quick) {
    nlohmann::json rows = nlohmann::json::array();
    const int w = s.view.width, h = s.view.height;
    std::uint32_t *pixels = nullptr, *reference = nullptr;
    JULIA_CUDA_CHECK(cudaMalloc(&pixels, std::size_t(w) * h * 4));
    JULIA_CUDA_CHECK(cudaMalloc(&reference, std::size_t(w) * h * 4));
    std::vector<std::uint32_t> a(std::size_t(w) * h), b(a.size());
    for (unsigned size : {16u, 8u}) {
        for (const std::string how : {"raster", "centre first", "heaviest first"}) {
            const std::vector<uint2> order = tile_order(count, w, h, size, how);
            uint2* dev = nullptr;
            JULIA_CUDA_CHECK(cudaMalloc(&dev, order.size() * sizeof(uint2)));
            JULIA_CUDA_CHECK(cudaMemcpy(dev, order.data(), order.size() * sizeof(uint2), cudaMemcpyHostToDevice));
            CudaTimer timer;
            std::vector<double> times;
            for (int run = 0; run < (quick ? 4 : 12); ++run) {
                timer.start();
                direct_kernel_ordered<<<unsigned(order.size()), dim3(size, size)>>>(s.fractal, s.view, s.render, dev,
                                                                                   how == "raster" ? reference : pixels);
                JULIA_CUDA_CHECK(cudaGetLastError());
                timer.stop();
                const double ms = timer.milliseconds();
                if (run > 0) times.push_back(ms);
            }
            JULIA_CUDA_CHECK(cudaFree(dev));
            bool same = true;
            if (how != "raster") {
                JULIA_CUDA_CHECK(cudaMemcpy(a.data(), reference, a.size() * 4, cudaMemcpyDeviceToHost));
                JULIA_CUDA_CHECK(cudaMemcpy(b.data(), pixels, b.size() * 4, cudaMemcpyDeviceToHost));
                same = a == b;
            }
            const double ms = median(times);
            std::printf("%-16s %2ux%-2u %-14s %8.3f %10.3f %8.2f%s\n", "direct, order", size, size, how.c_str(), ms,
                        floor_ms, ms / floor_ms, same ? "" : "  PIXELS DIFFER");
            rows.push_back({{"block", std::to_string(size) + "x" + std::to_string(size)}, {"order", how}, {"ms", ms},
                            {"same_pixels", same}});
        }
    }
    JULIA_CUDA_CHECK(cudaFree(pixels));
    JULIA_CUDA_CHECK(cudaFree(reference));
    return rows;
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

FrameSettings hd_frame(bool volume, int n, int width = 1920, int height = 1080) {
    gfx::RenderRequest r;
    r.width = width;
    r.height = height;
    r.params.set("mode", volume ? "volume" : "direct");
    r.params.set("volume", std::to_string(n));
    r.params.set("max_steps", "256");
    return frame_settings(r);
}

// One frame read back from an interop context against a reference image: the
// largest channel difference and the share of pixels more than `tolerance` apart.
struct Difference {
    int worst = 0;
    double share = 0;
};
Difference difference(const gfx::ImageRgba8& a, const gfx::ImageRgba8& b, int tolerance) {
    Difference d;
    long long over = 0;
    for (std::size_t i = 0; i < a.pixels().size(); ++i) {
        const gfx::Rgba8 &p = a.pixels()[i], &q = b.pixels()[i];
        const int m = std::max({std::abs(p.r - q.r), std::abs(p.g - q.g), std::abs(p.b - q.b)});
        d.worst = std::max(d.worst, m);
        over += m > tolerance;
    }
    d.share = double(over) / double(a.pixels().size());
    return d;
}

// --interop: the CUDA-OpenGL path (window_interop.cu) in a GLFW window and in
// an EGL pbuffer. Each frame read back from the context is compared with the
// CPU's render of the same settings (the marched cases' tolerance: 4 steps,
// at most 2 % of the pixels over) and with the GPU's own image (which it
// must equal: the interop path only moves the pixels). A window that cannot
// open (Xvfb has no NVIDIA GLX) is reported in one line; the EGL path must pass.
int interop_check() {
    int failures = 0;
    nlohmann::json out;
    for (const InteropSurface surface : {InteropSurface::window, InteropSurface::headless}) {
        const char* where = surface == InteropSurface::window ? "window" : "egl";
        for (const char* mode : {"direct", "volume"}) {
            gfx::RenderRequest r;
            r.width = 320;
            r.height = 240;
            r.params.set("mode", mode);
            r.params.set("volume", "64");
            InteropRun run;
            try {
                run = run_interop(r, surface, 4, 15.0f);
            } catch (const InteropUnavailable& e) {
                std::printf("interop %s: unavailable: %s\n", where, e.what());
                out[where]["unavailable"] = e.what();
                failures += surface == InteropSurface::headless;
                break;
            }
            std::printf("interop %s %s: OpenGL renderer %s\n", where, mode, run.gl_renderer.c_str());
            out[where]["renderer"] = run.gl_renderer;
            GpuRenderer gpu;
            for (std::size_t f = 0; f < run.frames.size(); ++f) {
                const gfx::ImageRgba8 cpu = CpuRenderer().render(run.settings[f]);
                const gfx::ImageRgba8 own = gpu.render_to_image(run.settings[f]);
                const gfx::ImageRgba8& got = run.frames[f];
                if (got.width() != cpu.width() || got.height() != cpu.height()) {
                    std::printf("interop %s %s frame %zu: framebuffer %dx%d, image %dx%d FAIL\n", where, mode, f,
                                got.width(), got.height(), cpu.width(), cpu.height());
                    ++failures;
                    continue;
                }
                const Difference c = difference(got, cpu, 4), g = difference(got, own, 0);
                const bool ok = c.share <= 0.02 && g.worst == 0;
                failures += ok ? 0 : 1;
                std::printf("interop %s %s frame %zu: vs CPU max %d, share over 4 %.4f (allowed 0.02); vs the GPU's "
                            "own image max %d (must be 0) %s\n",
                            where, mode, f, c.worst, c.share, g.worst, ok ? "ok" : "FAIL");
                out[where][mode]["frames"].push_back({{"cpu_max", c.worst}, {"cpu_share", c.share}, {"gpu_max", g.worst}});
            }
            std::printf("interop %s %s: %d frames, volume builds %d (camera moves only: 1 for volume)\n", where, mode,
                        int(run.frames.size()), run.volume_builds);
            out[where][mode]["volume_builds"] = run.volume_builds;
            if (std::string(mode) == "volume" && run.volume_builds != 1) ++failures;
        }
    }
    out["passed"] = failures == 0;
    std::printf("interop: %s\n%s\n", failures ? "FAILED" : "passed", out.dump().c_str());
    return failures ? 1 : 0;
}

// The volume kernel at 256^3 and 512^3, coalesced and strided, against its floors.
void time_volume_kernel(nlohmann::json& out, double tflops, double gbs, bool quick) {
    std::printf("\n%-10s %-10s %10s %10s %8s\n", "volume", "layout", "ms", "floor ms", "ratio");
    for (int n : {256, 512}) {
        FrameSettings s = hd_frame(true, n);
        s.view.width = s.view.height = 16;  // the frame is not what is timed here
        unsigned long long* total = nullptr;
        unsigned long long counts[2][2] = {};
        JULIA_CUDA_CHECK(cudaMalloc(&total, 16));
        for (int strided = 0; strided < 2; ++strided) {
            JULIA_CUDA_CHECK(cudaMemset(total, 0, 16));
            volume_iterations<<<dim3((n + 31) / 32, (n + 3) / 4, (n + 1) / 2), dim3(32, 4, 2)>>>(s.fractal, s.grid,
                                                                                               strided, total);
            JULIA_CUDA_CHECK(cudaGetLastError());
            JULIA_CUDA_CHECK(cudaMemcpy(counts[strided], total, 16, cudaMemcpyDeviceToHost));
        }
        cudaFree(total);
        const unsigned long long iterations = counts[0][0];
        const double voxels = double(n) * n * n;
        const double flops = double(iterations) * flops_per_iteration + voxels * (flops_per_call + 10);
        const double floor_ms = std::max(flops / (tflops * 1e12), 4.0 * voxels / (gbs * 1e9)) * 1e3;
        double simt_floor_ms[2];
        for (int strided = 0; strided < 2; ++strided)
            simt_floor_ms[strided] = double(counts[strided][1]) * flops_per_iteration / (tflops * 1e12) * 1e3 +
                                     voxels * (flops_per_call + 10) / (tflops * 1e12) * 1e3;
        GpuRenderer gpu;
        double ms[2];
        for (int strided = 0; strided < 2; ++strided) {
            std::vector<double> times;
            for (int run = 0; run < (quick ? 3 : 7); ++run) {
                FrameSettings a = s;
                a.strided = strided;
                a.fractal.iterations = s.fractal.iterations + (run % 2);  // another volume each run
                gpu.render_to_image(a);
                if (run % 2 == 0) times.push_back(gpu.volume_ms());  // only the case's own iterations
            }
            ms[strided] = median(times);
            std::printf("%-10s %-10s %10.3f %10.3f %8.2f   SIMT floor %.3f ms, ratio %.2f\n",
                        (std::to_string(n) + "^3").c_str(), strided ? "strided" : "coalesced", ms[strided], floor_ms,
                        ms[strided] / floor_ms, simt_floor_ms[strided], ms[strided] / simt_floor_ms[strided]);
        }
        out["volume"][std::to_string(n)] = {{"coalesced_ms", ms[0]}, {"strided_ms", ms[1]},
                                            {"floor_ms", floor_ms}, {"iterations", double(iterations)},
                                            {"flops", flops}, {"coalesced_speedup", ms[1] / ms[0]},
                                            {"simt_floor_ms", simt_floor_ms[0]},
                                            {"simt_floor_strided_ms", simt_floor_ms[1]}};
        std::printf("%-10s coalesced speed-up over strided: %.2fx; %.3g iterations (%.2f per voxel)\n", "",
                    ms[1] / ms[0], double(iterations), double(iterations) / voxels);
    }
}

// 1920x1080 frames of direct and volume marching at several block shapes.
void time_hd_frames(nlohmann::json& out, double tflops, const cudaDeviceProp& prop, bool quick) {
    std::printf("\n%-16s %-8s %10s %10s %8s\n", "frame 1920x1080", "block", "ms", "floor ms", "ratio");
    for (int volume = 0; volume < 2; ++volume) {
        FrameSettings s = hd_frame(volume, 256);
        GpuRenderer gpu;
        gpu.render_to_image(s);  // builds the volume (256^3) and warms up
        const FrameCount count = count_direct_frame(hd_frame(false, 256));
        // Volume marching replaces the estimator's iterations by one texture fetch per call.
        const double flops = volume ? count.calls * (flops_per_step + 20) + count.pixels * flops_per_pixel : count.flops();
        const double floor_ms = flops / (tflops * 1e12) * 1e3;
        const double simt_floor_ms = count.simt_flops / (tflops * 1e12) * 1e3;
        const double warp_floor_ms = count.heaviest_warp_flops / (tflops * 1e12 / (4.0 * prop.multiProcessorCount)) * 1e3;
        std::uint32_t* pixels = nullptr;
        JULIA_CUDA_CHECK(cudaMalloc(&pixels, 1920 * 1080 * 4));
        // The volume's texture: one more build through a renderer we can reach.
        struct Shape {
            unsigned x, y;
        };
        nlohmann::json rows = nlohmann::json::array();
        for (Shape b : {Shape{16, 16}, Shape{8, 8}, Shape{32, 4}, Shape{16, 8}, Shape{8, 4}}) {
            dim3 blocks((1920 + b.x - 1) / b.x, (1080 + b.y - 1) / b.y), threads(b.x, b.y);
            CudaTimer timer;
            std::vector<double> times;
            for (int run = 0; run < (quick ? 4 : 12); ++run) {
                timer.start();
                if (volume) {
                    // The renderer's own kernel through render(): block shape fixed at 16x16.
                    if (b.x != 16 || b.y != 16) break;
                    gpu.render(s, pixels);
                    times.push_back(gpu.render_ms());
                    timer.stop();
                    timer.milliseconds();
                    continue;
                }
                direct_kernel<<<blocks, threads>>>(s.fractal, s.view, s.render, pixels);
                JULIA_CUDA_CHECK(cudaGetLastError());
                timer.stop();
                if (run > 0) times.push_back(timer.milliseconds());
                else timer.milliseconds();
            }
            if (times.empty()) continue;
            const double ms = median(times);
            std::printf("%-16s %2ux%-5u %10.3f %10.3f %8.2f\n", volume ? "volume 256^3" : "direct", b.x, b.y, ms,
                        floor_ms, ms / floor_ms);
            rows.push_back({{"block", std::to_string(b.x) + "x" + std::to_string(b.y)}, {"ms", ms}});
        }
        cudaFree(pixels);
        out[volume ? "frame_volume" : "frame_direct"] = {{"floor_ms", floor_ms}, {"flops", flops},
                                                         {"calls", count.calls}, {"iterations", count.iterations},
                                                         {"times", rows}};
        if (!volume) {
            out["frame_direct"]["simt_floor_ms"] = simt_floor_ms;
            out["frame_direct"]["heaviest_warp_ms"] = warp_floor_ms;
            out["frame_direct"]["tile_orders"] = time_tile_orders(s, count, floor_ms, quick);
            std::printf("%-16s the heaviest warp alone at one scheduler's full FP32 rate: %.3f ms\n", "", warp_floor_ms);
            std::printf("%-16s %.3g estimator calls, %.3g iterations, %.3g FLOPs per frame; SIMT floor (16x16 "
                        "blocks, each warp at its slowest pixel) %.3f ms\n",
                        "", count.calls, count.iterations, flops, simt_floor_ms);
        }
    }
}

// Direct against volume marching (256^3 and 512^3) at four resolutions.
void time_resolutions(nlohmann::json& out, double tflops, bool quick) {
    std::printf("\n%-10s %-14s %9s %9s %7s %9s %11s %11s\n", "frame", "march", "ms", "floor ms", "ratio",
                "ns/pixel", "calls/pixel", "iters/call");
    {
        const FrameSettings base = hd_frame(false, 256);
        BenchVolume v256(base.fractal, {256, 256, 256}), v512(base.fractal, {512, 512, 512});
        struct Res {
            int w, h;
        };
        for (Res res : {Res{640, 360}, Res{1280, 720}, Res{1920, 1080}, Res{3840, 2160}}) {
            const FrameCount count = count_direct_frame(hd_frame(false, 256, res.w, res.h));
            std::uint32_t* pixels = nullptr;
            const long long n = static_cast<long long>(res.w) * res.h;
            JULIA_CUDA_CHECK(cudaMalloc(&pixels, n * 4));
            for (int variant = 0; variant < 3; ++variant) {
                const BenchVolume* v = variant == 1 ? &v256 : variant == 2 ? &v512 : nullptr;
                const FrameSettings s = hd_frame(v != nullptr, v ? v->grid.nx : 256, res.w, res.h);
                const double calls = v ? count_volume_frame(s, *v) : count.calls;
                const double flops =
                    v ? calls * (flops_per_step + 20) + double(n) * flops_per_pixel : count.flops();
                const double floor_ms = flops / (tflops * 1e12) * 1e3;
                const Dim3 b = render_block(), g = render_blocks(s.view);
                CudaTimer timer;
                std::vector<double> times;
                for (int run = 0; run < (quick ? 4 : 11); ++run) {
                    timer.start();
                    if (v) volume_kernel_bench<<<dim3(g.x, g.y), dim3(b.x, b.y)>>>(v->gpu_texture(), s.view, s.render, pixels);
                    else direct_kernel<<<dim3(g.x, g.y), dim3(b.x, b.y)>>>(s.fractal, s.view, s.render, pixels);
                    JULIA_CUDA_CHECK(cudaGetLastError());
                    timer.stop();
                    const double ms = timer.milliseconds();
                    if (run > 0) times.push_back(ms);  // the first is the warm-up
                }
                const double ms = median(times);
                const std::string march = v ? "volume " + std::to_string(v->grid.nx) + "^3" : "direct";
                const std::string size = std::to_string(res.w) + "x" + std::to_string(res.h);
                std::printf("%-10s %-14s %9.3f %9.3f %7.2f %9.3f %11.1f %11.2f\n", size.c_str(), march.c_str(), ms,
                            floor_ms, ms / floor_ms, ms * 1e6 / double(n), calls / double(n),
                            v ? 0.0 : count.iterations / count.calls);
                out["frames"][size][march] = {{"ms", ms},       {"floor_ms", floor_ms},
                                              {"flops", flops}, {"calls", calls},
                                              {"iterations", v ? 0.0 : count.iterations}};
            }
            JULIA_CUDA_CHECK(cudaFree(pixels));
        }
    }
}

// A distance case: the CPU's pixels in a, the same body's in a kernel in b.
void distance_case(const FrameSettings& s, const gfx::RenderRequest& r, std::vector<gfx::Rgba8>& a,
                   std::vector<gfx::Rgba8>& b) {
    const float plane = float(r.params.get_double("plane", 0.0)), scale = float(r.params.get_double("scale", 0.5));
    const int w = s.view.width, h = s.view.height;
    a.resize(std::size_t(w) * h);
    b.resize(std::size_t(w) * h);
    auto* host = reinterpret_cast<std::uint32_t*>(a.data());
    for (int row = 0; row < h; ++row)
        for (int x = 0; x < w; ++x)
            host[row * w + x] = pack_rgba8(distance_pixel(s.fractal, x, row, w, h, plane, scale));
    std::uint32_t* dev = nullptr;
    JULIA_CUDA_CHECK(cudaMalloc(&dev, std::size_t(w) * h * 4));
    distance_scene_kernel<<<dim3((w + 15) / 16, (h + 15) / 16), dim3(16, 16)>>>(s.fractal, w, h, plane, scale, dev);
    JULIA_CUDA_CHECK(cudaGetLastError());
    JULIA_CUDA_CHECK(cudaMemcpy(b.data(), dev, std::size_t(w) * h * 4, cudaMemcpyDeviceToHost));
    JULIA_CUDA_CHECK(cudaFree(dev));
}

// A field case: the volume the kernel writes against the CPU's, sample by
// sample (the numbers returned), and as the scene's colours in a and b.
nlohmann::json field_case(const std::string& name, const FrameSettings& s, const gfx::RenderRequest& r,
                          std::vector<gfx::Rgba8>& a, std::vector<gfx::Rgba8>& b) {
    const VolumeGrid& g = s.grid;
    const std::vector<float> host = cpu_build_volume(s.fractal, g, s.strided);
    const std::size_t count = host.size();
    float* dev = nullptr;
    JULIA_CUDA_CHECK(cudaMalloc(&dev, count * 4));
    JULIA_CUDA_CHECK(cudaMemset(dev, 0xff, count * 4));  // NaN: a sample never written shows
    const Dim3 blk = volume_block(), n = volume_blocks(g, s.strided);
    field_volume_kernel<<<dim3(n.x, n.y, n.z), dim3(blk.x, blk.y, blk.z)>>>(s.fractal, g, s.strided, dev);
    JULIA_CUDA_CHECK(cudaGetLastError());
    std::vector<float> got(count);
    JULIA_CUDA_CHECK(cudaMemcpy(got.data(), dev, count * 4, cudaMemcpyDeviceToHost));
    JULIA_CUDA_CHECK(cudaFree(dev));
    double worst_abs = 0, worst_rel = 0;
    long long differ = 0, unwritten = 0;
    a.resize(count);
    b.resize(count);
    for (std::size_t i = 0; i < count; ++i) {
        if (got[i] != got[i]) ++unwritten;
        const double d = std::fabs(double(got[i]) - double(host[i]));
        if (got[i] != host[i]) ++differ;
        worst_abs = std::max(worst_abs, d);
        if (host[i] != 0) worst_rel = std::max(worst_rel, d / std::fabs(double(host[i])));
        const float scale = float(r.params.get_double("scale", 0.5));
        const Vec3 p = distance_colour(host[i], scale), q = distance_colour(got[i], scale);
        a[i] = {std::uint8_t(to_unorm8(p.x)), std::uint8_t(to_unorm8(p.y)), std::uint8_t(to_unorm8(p.z)), 255};
        b[i] = {std::uint8_t(to_unorm8(q.x)), std::uint8_t(to_unorm8(q.y)), std::uint8_t(to_unorm8(q.z)), 255};
    }
    const nlohmann::json extra = {{"samples", double(count)},    {"samples_differ", double(differ)},
                                  {"unwritten", double(unwritten)}, {"max_abs", worst_abs},
                                  {"max_rel", worst_rel}};
    std::printf("  %s: %lld of %zu samples differ, max |d| %.3g, max relative %.3g, unwritten %lld\n",
                name.c_str(), differ, count, worst_abs, worst_rel, unwritten);
    return extra;
}

// --manifest: every case on the CPU and the GPU.
void compare_cases(nlohmann::json& out, const std::string& manifest_path) {
    // Every case: julia ones through GpuRenderer (the lab's GPU path), the
    // distance ones through the same per-pixel body in a kernel, the field
    // ones as the volume the kernel writes (float values, and the 8-bit
    // colours the scene maps them to).
    gfx::LabManifest m = gfx::load_manifest(manifest_path);
    std::printf("\n%-38s %-8s %6s %8s %8s %9s %8s %4s\n", "case (CPU vs GPU)", "scene", "max", "mean", "differ",
                "share>tol", "allowed", "ok");
    GpuRenderer gpu;
    bool all_ok = true;
    for (const gfx::CaseSpec& c : m.cases) {
        gfx::RenderRequest r;
        r.width = c.width;
        r.height = c.height;
        for (const auto& [k, v] : c.params) r.params.set(k, v);
        const FrameSettings s = frame_settings(r);
        // Pixels, not images: a field case's samples (n³) exceed an image's side limit.
        std::vector<gfx::Rgba8> a, b;
        nlohmann::json extra;
        if (c.scene == "julia") {
            a = CpuRenderer().render(s).pixels();
            b = gpu.render_to_image(s).pixels();
        } else if (c.scene == "distance") {
            distance_case(s, r, a, b);
        } else if (c.scene == "field") {
            extra = field_case(c.name, s, r, a, b);
        } else {
            continue;
        }
        int worst = 0;
        long long over = 0, differ = 0;
        double sum = 0;
        for (std::size_t i = 0; i < a.size(); ++i) {
            const gfx::Rgba8 &p = a[i], &q = b[i];
            const int dr = std::abs(p.r - q.r), dg = std::abs(p.g - q.g), db = std::abs(p.b - q.b);
            const int d = std::max({dr, dg, db});
            worst = std::max(worst, d);
            sum += dr + dg + db;
            differ += d > 0;
            if (d > c.tolerance.tolerance) ++over;
        }
        const double px = double(a.size());
        const double share = double(over) / px, mean = sum / (3 * px);
        const bool ok = share <= c.tolerance.max_fail_share;
        all_ok = all_ok && ok;
        std::printf("%-38s %-8s %6d %8.4f %8.4f %9.4f %8.4f %4s\n", c.name.c_str(), c.scene.c_str(), worst, mean,
                    double(differ) / px, share, c.tolerance.max_fail_share, ok ? "yes" : "NO");
        nlohmann::json row = {{"scene", c.scene}, {"max", worst},       {"mean", mean}, {"differ", double(differ) / px},
                              {"share", share},   {"tolerance", c.tolerance.tolerance}, {"ok", ok}};
        if (!extra.is_null()) row["volume"] = extra;
        out["cases"][c.name] = row;
    }
    out["cases_ok"] = all_ok;
}

int bench(int argc, char** argv) {
    std::string manifest_path;
    bool quick = false, interop = false;
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--manifest") && i + 1 < argc) manifest_path = argv[++i];
        else if (!std::strcmp(argv[i], "--quick")) quick = true;
        else if (!std::strcmp(argv[i], "--interop")) interop = true;
        else {
            std::fprintf(stderr, "bench-julia: unknown flag %s\n", argv[i]);
            return 2;
        }
    }
    std::string why;
    if (!gpu_available(&why)) {
        std::fprintf(stderr, "bench-julia: %s\n", why.c_str());
        return 2;
    }
    if (interop) return interop_check();
    nlohmann::json out;
    cudaDeviceProp prop{};
    JULIA_CUDA_CHECK(cudaGetDeviceProperties(&prop, 0));
    out["device"] = prop.name;
    out["sms"] = prop.multiProcessorCount;
    const double tflops = fp32_tflops(), gbs = bandwidth_gbs();
    out["fp32_tflops"] = tflops;
    out["bandwidth_gbs"] = gbs;
    std::printf("device %s, %d SMs: FP32 FMA %.1f TFLOP/s, copy %.0f GB/s (measured)\n", prop.name,
                prop.multiProcessorCount, tflops, gbs);

    time_volume_kernel(out, tflops, gbs, quick);
    time_hd_frames(out, tflops, prop, quick);
    time_resolutions(out, tflops, quick);
    if (!manifest_path.empty()) compare_cases(out, manifest_path);
    std::printf("\n%s\n", out.dump().c_str());
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    try {
        return bench(argc, argv);
    } catch (const std::exception& e) {  // a failed CUDA or OpenGL call: its message, not an abort
        std::fprintf(stderr, "bench-julia: %s\n", e.what());
        return 1;
    }
}
