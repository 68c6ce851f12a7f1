#pragma once
// The CPU path: the kernels' bodies (julia.h, julia_render.h) run for every
// (block, thread) of the same launch configuration the GPU uses, the blocks
// spread over the machine's threads. Each output element is written by one
// body alone, so the image does not depend on the number of threads.
#include <cstdint>
#include <functional>
#include <vector>

#include <gfx/image.h>

#include "julia_render.h"

namespace julia {

// Calls body(index) for every thread of a grid x block launch; the blocks
// are shared out among std::thread::hardware_concurrency() workers (or
// GFX_THREADS, when set), each block's threads run in order on one worker.
void cpu_launch(Dim3 grid, Dim3 block, const std::function<void(const ThreadIndex&)>& body);

// The volume of the estimator over grid g (volume_coalesced or volume_strided).
std::vector<float> cpu_build_volume(const Fractal& f, const VolumeGrid& g, bool strided);

// Renders frames on the CPU, keeping the last volume: it is computed again only
// when c, the slice, the iterations, the resolution or the layout change
// (same_volume), never when only the camera or the march settings do.
class CpuRenderer {
  public:
    gfx::ImageRgba8 render(const FrameSettings& s);
    int volume_builds() const { return builds_; }

  private:
    std::vector<float> volume_;
    FrameSettings volume_of_;
    bool have_volume_ = false;
    int builds_ = 0;
};

// The float colours of a frame before 8-bit rounding (for tests: no NaN/Inf).
std::vector<Vec3> cpu_render_float(const FrameSettings& s, const std::vector<float>* volume);

}  // namespace julia
