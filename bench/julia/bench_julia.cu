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

__global__ void volume_iterations(Fractal f, VolumeGrid g, unsigned long long* total) {
    __shared__ unsigned long long block_sum;
    if (threadIdx.x == 0 && threadIdx.y == 0 && threadIdx.z == 0) block_sum = 0;
    __syncthreads();
    const int x = blockIdx.x * blockDim.x + threadIdx.x, y = blockIdx.y * blockDim.y + threadIdx.y,
              z = blockIdx.z * blockDim.z + threadIdx.z;
    if (x < g.nx && y < g.ny && z < g.nz)
        atomicAdd(&block_sum, static_cast<unsigned long long>(iterations_run(pos_to_quat(grid_point(x, y, z, g), f.slice), f)));
    __syncthreads();
    if (threadIdx.x == 0 && threadIdx.y == 0 && threadIdx.z == 0) atomicAdd(total, block_sum);
}

struct FrameCount {
    double calls = 0, iterations = 0, pixels = 0;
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
    cudaFree(calls);
    cudaFree(its);
    cudaFree(pixels);
    return out;
}

// ---- timed kernels: the render kernel at several block shapes ---------------------------------------

__global__ void direct_kernel(Fractal f, View view, RenderSettings s, std::uint32_t* pixels) {
    render_thread(ThreadIndex::current(), DirectField{f}, view, s, pixels);
}
__global__ void volume_kernel_bench(GpuTexture3D t, View view, RenderSettings s, std::uint32_t* pixels) {
    render_thread(ThreadIndex::current(), VolumeField<GpuTexture3D>{t}, view, s, pixels);
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

FrameSettings hd_frame(bool volume, int n) {
    gfx::RenderRequest r;
    r.width = 1920;
    r.height = 1080;
    r.params.set("mode", volume ? "volume" : "direct");
    r.params.set("volume", std::to_string(n));
    r.params.set("max_steps", "256");
    return frame_settings(r);
}

}  // namespace

int main(int argc, char** argv) {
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
    if (interop) {
        // The CUDA-OpenGL window: frames read back from the window against
        // the CPU's render of the same settings (the lab's tolerance for marched cases).
        int failures = 0;
        for (const char* mode : {"direct", "volume"}) {
            gfx::RenderRequest r;
            r.width = 320;
            r.height = 240;
            r.params.set("mode", mode);
            r.params.set("volume", "64");
            const InteropRun run = run_interop_window(r, 4, 15.0f);
            for (std::size_t f = 0; f < run.frames.size(); ++f) {
                const gfx::ImageRgba8 cpu = CpuRenderer().render(run.settings[f]);
                const gfx::ImageRgba8& win = run.frames[f];
                if (win.width() != cpu.width() || win.height() != cpu.height()) {
                    std::printf("interop %s frame %zu: window %dx%d, image %dx%d\n", mode, f, win.width(),
                                win.height(), cpu.width(), cpu.height());
                    ++failures;
                    continue;
                }
                long long over = 0;
                int worst = 0;
                for (std::size_t i = 0; i < cpu.pixels().size(); ++i) {
                    const gfx::Rgba8 &p = cpu.pixels()[i], &q = win.pixels()[i];
                    const int d = std::max({std::abs(p.r - q.r), std::abs(p.g - q.g), std::abs(p.b - q.b)});
                    worst = std::max(worst, d);
                    if (d > 4) ++over;
                }
                const double share = double(over) / double(cpu.pixels().size());
                const bool ok = share <= 0.02;
                failures += ok ? 0 : 1;
                std::printf("interop %s frame %zu: max %d, share over 4: %.4f (allowed 0.02) %s\n", mode, f, worst,
                            share, ok ? "ok" : "FAIL");
            }
            std::printf("interop %s: %d frames, volume builds %d (camera moves only: 1 for volume)\n", mode,
                        int(run.frames.size()), run.volume_builds);
            if (std::string(mode) == "volume" && run.volume_builds != 1) ++failures;
        }
        std::printf("interop: %s\n", failures ? "FAILED" : "passed");
        return failures ? 1 : 0;
    }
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

    // ---- the volume kernel
    std::printf("\n%-10s %-10s %10s %10s %8s\n", "volume", "layout", "ms", "floor ms", "ratio");
    for (int n : {256, 512}) {
        FrameSettings s = hd_frame(true, n);
        s.view.width = s.view.height = 16;  // the frame is not what is timed here
        unsigned long long* total = nullptr;
        JULIA_CUDA_CHECK(cudaMalloc(&total, 8));
        JULIA_CUDA_CHECK(cudaMemset(total, 0, 8));
        volume_iterations<<<dim3((n + 31) / 32, (n + 3) / 4, (n + 1) / 2), dim3(32, 4, 2)>>>(s.fractal, s.grid, total);
        JULIA_CUDA_CHECK(cudaGetLastError());
        unsigned long long iterations = 0;
        JULIA_CUDA_CHECK(cudaMemcpy(&iterations, total, 8, cudaMemcpyDeviceToHost));
        cudaFree(total);
        const double voxels = double(n) * n * n;
        const double flops = double(iterations) * flops_per_iteration + voxels * (flops_per_call + 10);
        const double floor_ms = std::max(flops / (tflops * 1e12), 4.0 * voxels / (gbs * 1e9)) * 1e3;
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
            std::printf("%-10s %-10s %10.3f %10.3f %8.2f\n", (std::to_string(n) + "^3").c_str(),
                        strided ? "strided" : "coalesced", ms[strided], floor_ms, ms[strided] / floor_ms);
        }
        out["volume"][std::to_string(n)] = {{"coalesced_ms", ms[0]}, {"strided_ms", ms[1]},
                                            {"floor_ms", floor_ms}, {"iterations", double(iterations)},
                                            {"flops", flops}, {"coalesced_speedup", ms[1] / ms[0]}};
        std::printf("%-10s coalesced speed-up over strided: %.2fx; %.3g iterations (%.2f per voxel)\n", "",
                    ms[1] / ms[0], double(iterations), double(iterations) / voxels);
    }

    // ---- frames at 1920x1080
    std::printf("\n%-16s %-8s %10s %10s %8s\n", "frame 1920x1080", "block", "ms", "floor ms", "ratio");
    for (int volume = 0; volume < 2; ++volume) {
        FrameSettings s = hd_frame(volume, 256);
        GpuRenderer gpu;
        gpu.render_to_image(s);  // builds the volume (256^3) and warms up
        const FrameCount count = count_direct_frame(hd_frame(false, 256));
        // Volume marching replaces the estimator's iterations by one texture fetch per call.
        const double flops = volume ? count.calls * (flops_per_step + 20) + count.pixels * flops_per_pixel : count.flops();
        const double floor_ms = flops / (tflops * 1e12) * 1e3;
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
        if (!volume)
            std::printf("%-16s %.3g estimator calls, %.3g iterations, %.3g FLOPs per frame\n", "", count.calls,
                        count.iterations, flops);
    }

    // ---- the cases on both paths
    if (!manifest_path.empty()) {
        gfx::LabManifest m = gfx::load_manifest(manifest_path);
        std::printf("\n%-40s %8s %10s %10s %6s\n", "case (CPU vs GPU)", "max", "share>tol", "allowed", "ok");
        GpuRenderer gpu;
        bool all_ok = true;
        for (const gfx::CaseSpec& c : m.cases) {
            if (c.scene != "julia") continue;
            gfx::RenderRequest r;
            r.width = c.width;
            r.height = c.height;
            for (const auto& [k, v] : c.params) r.params.set(k, v);
            const FrameSettings s = frame_settings(r);
            const gfx::ImageRgba8 a = CpuRenderer().render(s), b = gpu.render_to_image(s);
            int worst = 0;
            long long over = 0;
            for (std::size_t i = 0; i < a.pixels().size(); ++i) {
                const gfx::Rgba8 &p = a.pixels()[i], &q = b.pixels()[i];
                int d = std::max({std::abs(p.r - q.r), std::abs(p.g - q.g), std::abs(p.b - q.b)});
                worst = std::max(worst, d);
                if (d > c.tolerance.tolerance) ++over;
            }
            const double share = double(over) / double(a.pixels().size());
            const bool ok = share <= c.tolerance.max_fail_share;
            all_ok = all_ok && ok;
            std::printf("%-40s %8d %10.4f %10.4f %6s\n", c.name.c_str(), worst, share, c.tolerance.max_fail_share,
                        ok ? "yes" : "NO");
            out["cases"][c.name] = {{"max", worst}, {"share", share}, {"ok", ok}};
        }
        out["cases_ok"] = all_ok;
    }
    std::printf("\n%s\n", out.dump().c_str());
    return 0;
}
