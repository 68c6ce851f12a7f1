#pragma once
// The display path of the GPU: the render kernel writes straight into an
// OpenGL pixel buffer object that CUDA has registered and mapped, so a frame
// never leaves the GPU (CUDA C++ Programming Guide, "OpenGL
// Interoperability"): register the PBO once (cudaGraphicsGLRegisterBuffer),
// then per frame map it, get its device pointer, render, unmap, and let
// OpenGL copy it into a texture drawn over the framebuffer.
//
// One module, two OpenGL contexts: the --window viewer's (GLFW, through GLX
// on X11) and an offscreen one (EGL, a pbuffer on the driver's surfaceless
// platform), for machines with a GPU and no X server that the GPU drives.
// NVIDIA's GLX needs its own X driver (the NV-GLX extension): under Xvfb no
// GLX window opens on an NVIDIA GPU, while its EGL renders on the GPU
// (bench/julia/README.md).
#include <string>
#include <vector>

#include <gfx/error.h>
#include <gfx/image.h>
#include <gfx/scene.h>

#include "julia_render.h"

namespace julia {

// Built with CUDA and GLFW (the viewer itself still needs a display and a GPU).
bool interop_available();

// No OpenGL context on the CUDA device opened here (no display, no GLX
// visual, an EGL without the GPU's driver, a context that CUDA cannot
// register buffers of): thrown before the first frame, naming the reason.
class InteropUnavailable : public gfx::InputError {
  public:
    using gfx::InputError::InputError;
};

// Opens the window on the julia scene; orbit with the mouse as in the
// framework's viewer. The volume is built once and kept while only the camera
// moves. Returns the exit code when closed.
int show_in_interop_window(const gfx::Scene& scene, const gfx::RenderRequest& request);

enum class InteropSurface { window, headless };

// A scripted run for tests: `frames` frames at the request's size, the camera
// turned by `yaw_step` degrees between frames; each frame read back from the
// context's framebuffer (glReadPixels, top row first) after it is drawn.
struct InteropRun {
    std::vector<gfx::ImageRgba8> frames;
    std::vector<FrameSettings> settings;  // what each frame rendered (to render it again on the CPU)
    int volume_builds = 0;
    std::string gl_renderer;  // GL_RENDERER of the context that drew them
};
InteropRun run_interop(const gfx::RenderRequest& request, InteropSurface surface, int frames, float yaw_step);

}  // namespace julia
