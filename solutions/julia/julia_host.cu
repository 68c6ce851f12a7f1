/* julia_host.cu: the GPU path's host code and kernels. The reference solution.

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
    free_volume();
    const VolumeGrid& g = s.grid;
    const std::size_t count = static_cast<std::size_t>(g.nx) * g.ny * g.nz;
    JULIA_CUDA_CHECK(cudaMalloc(&linear, count * sizeof(float)));

    timer.start();
    if (s.strided) volume_strided_kernel<<<to_dim3(volume_blocks(g, true)), to_dim3(volume_block())>>>(linear);
    else volume_kernel<<<to_dim3(volume_blocks(g, false)), to_dim3(volume_block())>>>(linear);
    JULIA_CUDA_CHECK(cudaGetLastError());
    timer.stop();
    volume_ms = timer.milliseconds();

    const cudaChannelFormatDesc channel = cudaCreateChannelDesc<float>();
    const cudaExtent extent = make_cudaExtent(static_cast<std::size_t>(g.nx), g.ny, g.nz);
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
    desc.normalizedCoords = 0;
    JULIA_CUDA_CHECK(cudaCreateTextureObject(&texture, &resource, &desc, nullptr));

    volume_of = s;
    have_volume = true;
    ++builds;
}

// ---- julia.gpu_render -----------------------------------------------------------------------------

void GpuRenderer::render(const FrameSettings& s, std::uint32_t* device_pixels) {
    State& st = *state_;
    const FrameConstants k{s.fractal, s.grid, s.view, s.render};
    JULIA_CUDA_CHECK(cudaMemcpyToSymbol(frame_constants, &k, sizeof k));
    if (s.use_volume && (!st.have_volume || !same_volume(s, st.volume_of))) st.build_volume(s);

    const dim3 blocks = to_dim3(render_blocks(s.view)), threads = to_dim3(render_block());
    st.timer.start();
    if (s.use_volume) {
        const GpuTexture3D texture{st.texture, s.grid.nx, s.grid.ny, s.grid.nz};
        render_volume_kernel<<<blocks, threads>>>(texture, device_pixels);
    } else {
        render_direct_kernel<<<blocks, threads>>>(device_pixels);
    }
    JULIA_CUDA_CHECK(cudaGetLastError());
    st.timer.stop();
    st.render_ms = st.timer.milliseconds();  // waits for the frame
    collect_device_todos();
}

}  // namespace julia
