// The given part of the GPU path: whether a device answers, and frames copied
// back to the host (the window instead hands render() its pixel buffer object).
#include <cstdio>

#include "cuda_check.h"
#include "gpu.h"

namespace julia {

bool gpu_available(std::string* why) {
    static int devices = -1;
    static std::string reason;
    if (devices < 0) {
        cudaError_t e = cudaGetDeviceCount(&devices);
        if (e != cudaSuccess) {
            reason = std::string("no CUDA device answers (") + cudaGetErrorString(e) + ")";
            devices = 0;
            cudaGetLastError();  // clear it
        } else if (devices == 0) {
            reason = "no CUDA device found";
        }
    }
    if (why) *why = reason;
    return devices > 0;
}

gfx::ImageRgba8 GpuRenderer::render_to_image(const FrameSettings& s) {
    const long long n = static_cast<long long>(s.view.width) * s.view.height;
    if (n > image_capacity_) {
        if (image_pixels_) JULIA_CUDA_CHECK(cudaFree(image_pixels_));
        image_pixels_ = nullptr;
        JULIA_CUDA_CHECK(cudaMalloc(&image_pixels_, static_cast<std::size_t>(n) * sizeof(std::uint32_t)));
        image_capacity_ = n;
    }
    render(s, image_pixels_);
    gfx::ImageRgba8 image(s.view.width, s.view.height);
    JULIA_CUDA_CHECK(cudaMemcpy(image.pixels().data(), image_pixels_, static_cast<std::size_t>(n) * 4,
                                cudaMemcpyDeviceToHost));
    return image;
}

}  // namespace julia
