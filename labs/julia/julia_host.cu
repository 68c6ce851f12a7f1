/* julia_host.cu: the GPU path's host code and kernels. This is the file you edit.

   Built only where CUDA is (the CPU path, which CI grades, never reaches it);
   graded by the cases that ask for device=gpu on a machine with a GPU.

   The kernels are given: each calls a body from julia.h / julia_render.h, the
   same function the CPU path runs. You write the host side:

     julia.gpu_volume  the volume: the coalesced or strided kernel into linear
                       device memory, copied into a cudaArray, read through a
                       texture object with trilinear filtering (CUDA 13 has no
                       texture references); built again only when the frame
                       needs another volume (same_volume), never for a camera move
     julia.gpu_render  the frame: c, the slice and the iterations in constant
                       memory (cudaMemcpyToSymbol), the render kernel launched
                       over the image, every call's error checked

   CUDA C++ Programming Guide: "Texture Object API", "3D memory copies"
   (cudaMemcpy3D), "Constant memory", "Events". Every CUDA call goes through
   JULIA_CUDA_CHECK; after each launch, JULIA_CUDA_CHECK(cudaGetLastError()).
*/
#include "cuda_check.h"
#include "gpu.h"
#include "julia_render.h"

namespace julia {

// ---- given: what the kernels read, and the kernels ------------------------------------------------

// The frame's constants, the same for every thread: one copy in constant
// memory (cached and broadcast when a warp reads one address).
struct FrameConstants {
    Fractal fractal;
    VolumeGrid grid;
    View view;
    RenderSettings render;
};
__constant__ FrameConstants frame_constants;

__global__ void volume_kernel(float* out) {
    volume_coalesced(ThreadIndex::current(), frame_constants.fractal, frame_constants.grid, out);
}
__global__ void volume_strided_kernel(float* out) {
    volume_strided(ThreadIndex::current(), frame_constants.fractal, frame_constants.grid, out);
}
__global__ void render_direct_kernel(std::uint32_t* pixels) {
    const FrameConstants& k = frame_constants;
    render_thread(ThreadIndex::current(), DirectField{k.fractal}, k.view, k.render, pixels);
}
__global__ void render_volume_kernel(GpuTexture3D texture, std::uint32_t* pixels) {
    const FrameConstants& k = frame_constants;
    render_thread(ThreadIndex::current(), VolumeField<GpuTexture3D>{texture}, k.view, k.render, pixels);
}

inline dim3 to_dim3(Dim3 d) { return dim3(d.x, d.y, d.z); }


// ---- the renderer's state -------------------------------------------------------------------------

struct GpuRenderer::State {
    float* linear = nullptr;           // the volume kernel's output
    cudaArray_t array = nullptr;       // the same values, laid out for the texture unit
    cudaTextureObject_t texture = 0;   // trilinear, clamped, unnormalised coordinates
    FrameSettings volume_of;           // what the volume was built for
    bool have_volume = false;
    int builds = 0;
    float volume_ms = 0, render_ms = 0;
    CudaTimer timer;

    // Frees the volume. Each call's result is checked (a failure throws),
    // except from the destructor (check = false), which must not throw.
    void free_volume(bool check = true) {
        const cudaError_t texture_destroyed = texture ? cudaDestroyTextureObject(texture) : cudaSuccess;
        const cudaError_t array_freed = array ? cudaFreeArray(array) : cudaSuccess;
        const cudaError_t linear_freed = linear ? cudaFree(linear) : cudaSuccess;
        texture = 0;
        array = nullptr;
        linear = nullptr;
        have_volume = false;
        if (!check) return;
        JULIA_CUDA_CHECK(texture_destroyed);
        JULIA_CUDA_CHECK(array_freed);
        JULIA_CUDA_CHECK(linear_freed);
    }
    void build_volume(const FrameSettings& s);
};

GpuRenderer::GpuRenderer() : state_(std::make_unique<State>()) {}
GpuRenderer::~GpuRenderer() {
    state_->free_volume(false);
    if (image_pixels_) cudaFree(image_pixels_);
}
int GpuRenderer::volume_builds() const { return state_->builds; }
float GpuRenderer::volume_ms() const { return state_->volume_ms; }
float GpuRenderer::render_ms() const { return state_->render_ms; }

// ---- julia.gpu_volume ---------------------------------------------------------------------------

// Builds the volume for s (frame_constants already hold s): the kernel writes
// nx·ny·nz floats, x fastest; they are copied into a 3D cudaArray of floats
// and a texture object reads them with cudaFilterModeLinear,
// cudaAddressModeClamp on all three axes and unnormalised coordinates.
void GpuRenderer::State::build_volume(const FrameSettings& s) {
    // TODO julia.gpu_volume:
    //  1. free_volume(), then cudaMalloc `linear` for nx·ny·nz floats;
    //  2. launch volume_kernel (or volume_strided_kernel when s.strided) over
    //     the whole grid (volume_blocks(g, s.strided) blocks of volume_block()
    //     threads, or a configuration of your own), check cudaGetLastError(),
    //     and time it with `timer` into volume_ms;
    //  3. cudaMalloc3DArray a float array of extent (nx, ny, nz) and copy
    //     `linear` into it with cudaMemcpy3D (a pitched pointer of pitch
    //     nx · sizeof(float), device to device);
    //  4. cudaCreateTextureObject on the array: linear filtering, clamp on all
    //     three axes, element-type reads, unnormalised coordinates;
    //  5. volume_of = s, have_volume = true, ++builds.
    // Stub: no volume (the render stub never reads one).
    GFX_TODO("julia.gpu_volume");
    (void)s;
}

// ---- julia.gpu_render -----------------------------------------------------------------------------

void GpuRenderer::render(const FrameSettings& s, std::uint32_t* device_pixels) {
    // TODO julia.gpu_render:
    //  1. copy FrameConstants{s.fractal, s.grid, s.view, s.render} into
    //     frame_constants (cudaMemcpyToSymbol);
    //  2. if s.use_volume and there is no volume yet or !same_volume(s,
    //     state_->volume_of): state_->build_volume(s) (a camera move alone must
    //     not rebuild it: the tests count volume_builds());
    //  3. launch render_volume_kernel (with a GpuTexture3D of the texture and
    //     the grid's size) or render_direct_kernel over the image in 16 x 16
    //     blocks (render_blocks / render_block), check cudaGetLastError(), time
    //     it with state_->timer into state_->render_ms;
    //  4. collect_device_todos().
    // Stub: a black frame.
    GFX_TODO("julia.gpu_render");
    JULIA_CUDA_CHECK(cudaMemset(device_pixels, 0, static_cast<std::size_t>(s.view.width) * s.view.height * 4));
    JULIA_CUDA_CHECK(cudaDeviceSynchronize());
}

}  // namespace julia
