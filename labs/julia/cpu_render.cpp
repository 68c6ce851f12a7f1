#include "cpu_render.h"

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <string>
#include <thread>

namespace julia {
namespace {

unsigned worker_count() {
    if (const char* env = std::getenv("GFX_THREADS")) {
        int n = std::atoi(env);
        if (n >= 1 && n <= 256) return static_cast<unsigned>(n);
    }
    return std::max(1u, std::thread::hardware_concurrency());
}

// Runs work(i) for i in [0, count) on the workers, each taking the next index.
void parallel_for(long long count, const std::function<void(long long)>& work) {
    const unsigned workers = static_cast<unsigned>(std::min<long long>(worker_count(), std::max(1LL, count)));
    std::atomic<long long> next{0};
    auto run = [&] {
        for (long long i; (i = next.fetch_add(1)) < count;) work(i);
    };
    std::vector<std::thread> threads;
    for (unsigned w = 1; w < workers; ++w) threads.emplace_back(run);
    run();
    for (std::thread& t : threads) t.join();
}

template <class Field>
void render_into(const FrameSettings& s, const Field& field, std::uint32_t* pixels) {
    const Dim3 grid = render_blocks(s.view), block = render_block();
    cpu_launch(grid, block, [&](const ThreadIndex& t) { render_thread(t, field, s.view, s.render, pixels); });
}

}  // namespace

void cpu_launch(Dim3 grid, Dim3 block, const std::function<void(const ThreadIndex&)>& body) {
    const long long blocks = static_cast<long long>(grid.x) * grid.y * grid.z;
    parallel_for(blocks, [&](long long b) {
        ThreadIndex t;
        t.grid_dim = grid;
        t.block_dim = block;
        t.block = {static_cast<unsigned>(b % grid.x), static_cast<unsigned>((b / grid.x) % grid.y),
                   static_cast<unsigned>(b / (static_cast<long long>(grid.x) * grid.y))};
        for (unsigned z = 0; z < block.z; ++z)
            for (unsigned y = 0; y < block.y; ++y)
                for (unsigned x = 0; x < block.x; ++x) {
                    t.thread = {x, y, z};
                    body(t);
                }
    });
}

std::vector<float> cpu_build_volume(const Fractal& f, const VolumeGrid& g, bool strided) {
    // NaN until written: a sample the kernel misses shows up in the tests.
    std::vector<float> out(static_cast<std::size_t>(g.nx) * g.ny * g.nz, NAN);
    float* data = out.data();
    cpu_launch(volume_blocks(g, strided), volume_block(), [&](const ThreadIndex& t) {
        if (strided) volume_strided(t, f, g, data);
        else volume_coalesced(t, f, g, data);
    });
    return out;
}

gfx::ImageRgba8 CpuRenderer::render(const FrameSettings& s) {
    gfx::ImageRgba8 image(s.view.width, s.view.height);
    auto* pixels = reinterpret_cast<std::uint32_t*>(image.pixels().data());
    static_assert(sizeof(gfx::Rgba8) == 4, "RGBA8 pixels are packed");
    if (!s.use_volume) {
        render_into(s, DirectField{s.fractal}, pixels);
        return image;
    }
    if (!have_volume_ || !same_volume(s, volume_of_)) {
        volume_ = cpu_build_volume(s.fractal, s.grid, s.strided);
        volume_of_ = s;
        have_volume_ = true;
        ++builds_;
    }
    render_into(s, VolumeField<CpuTexture3D>{{volume_.data(), s.grid.nx, s.grid.ny, s.grid.nz}}, pixels);
    return image;
}

std::vector<Vec3> cpu_render_float(const FrameSettings& s, const std::vector<float>* volume) {
    std::vector<Vec3> out(static_cast<std::size_t>(s.view.width) * s.view.height);
    auto each = [&](const auto& field) {
        cpu_launch(render_blocks(s.view), render_block(), [&](const ThreadIndex& t) {
            const int x = static_cast<int>(t.block.x * t.block_dim.x + t.thread.x);
            const int row = static_cast<int>(t.block.y * t.block_dim.y + t.thread.y);
            if (x < s.view.width && row < s.view.height)
                out[static_cast<std::size_t>(row) * s.view.width + x] = render_pixel(field, s.view, x, row, s.render);
        });
    };
    if (volume) each(VolumeField<CpuTexture3D>{{volume->data(), s.grid.nx, s.grid.ny, s.grid.nz}});
    else each(DirectField{s.fractal});
    return out;
}

}  // namespace julia
