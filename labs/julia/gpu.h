#pragma once
// The GPU path's interface, seen from host code that nvcc does not compile
// (scenes.cpp, main.cpp). Built with CUDA, gpu_common.cu and the student's
// julia_host.cu implement it; built without, gpu_none.cpp says why not.
#include <cstdint>
#include <memory>
#include <string>

#include <gfx/image.h>

#include "julia_render.h"

namespace julia {

// Whether frames can be rendered on a GPU here: built with CUDA and a device
// answers. Otherwise `why` says what is missing (one line). Asked once.
bool gpu_available(std::string* why = nullptr);

// Renders frames with CUDA (julia_host.cu). One renderer keeps its volume
// (a cudaArray behind a texture object) between frames and builds it again
// only when same_volume says the frame needs another.
class GpuRenderer {
  public:
    GpuRenderer();
    ~GpuRenderer();
    GpuRenderer(const GpuRenderer&) = delete;
    GpuRenderer& operator=(const GpuRenderer&) = delete;

    // Renders into device memory: width · height RGBA8 pixels, row 0 the top
    // row (the window passes its mapped pixel buffer object). Throws
    // std::runtime_error naming the failed CUDA call.
    void render(const FrameSettings& s, std::uint32_t* device_pixels);
    // render() into a device buffer of its own, copied back.
    gfx::ImageRgba8 render_to_image(const FrameSettings& s);

    int volume_builds() const;
    // CUDA-event times of the last volume build and the last frame's render
    // kernel, in milliseconds.
    float volume_ms() const;
    float render_ms() const;

    struct State;  // julia_host.cu's

  private:
    std::unique_ptr<State> state_;
    std::uint32_t* image_pixels_ = nullptr;  // render_to_image's buffer
    long long image_capacity_ = 0;
};

}  // namespace julia
