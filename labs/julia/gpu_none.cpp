// The GPU path where the lab was built without CUDA (configure found no nvcc).
#include <stdexcept>

#include "gpu.h"

namespace julia {

bool gpu_available(std::string* why) {
    if (why) *why = "this build has no CUDA path (configured without nvcc, or with GFX_CUDA=OFF)";
    return false;
}

struct GpuRenderer::State {};
GpuRenderer::GpuRenderer() = default;
GpuRenderer::~GpuRenderer() = default;
void GpuRenderer::render(const FrameSettings&, std::uint32_t*) { throw std::runtime_error("built without CUDA"); }
gfx::ImageRgba8 GpuRenderer::render_to_image(const FrameSettings&) { throw std::runtime_error("built without CUDA"); }
int GpuRenderer::volume_builds() const { return 0; }
float GpuRenderer::volume_ms() const { return 0; }
float GpuRenderer::render_ms() const { return 0; }

}  // namespace julia
