#pragma once
// The --window viewer of the GPU path: the render kernel writes straight into
// an OpenGL pixel buffer object that CUDA has registered and mapped, so a
// frame never leaves the GPU (CUDA C++ Programming Guide, "OpenGL
// Interoperability"): register the PBO once (cudaGraphicsGLRegisterBuffer),
// then per frame map it, get its device pointer, render, unmap, and let
// OpenGL copy it into a texture drawn over the window.
#include <functional>
#include <vector>

#include <gfx/image.h>
#include <gfx/scene.h>

#include "julia_render.h"

namespace julia {

// Built with CUDA and GLFW (the viewer itself still needs a display and a GPU).
bool interop_available();

// Opens the window on the julia scene; orbit with the mouse as in the
// framework's viewer. The volume is built once and kept while only the camera
// moves. Returns the exit code when closed.
int show_in_interop_window(const gfx::Scene& scene, const gfx::RenderRequest& request);

// A scripted run for tests: `frames` frames at the request's size, the camera
// turned by `yaw_step` degrees between frames; each frame read back from the
// window (glReadPixels, top row first) after it is drawn.
struct InteropRun {
    std::vector<gfx::ImageRgba8> frames;
    std::vector<FrameSettings> settings;  // what each frame rendered (to render it again on the CPU)
    int volume_builds = 0;
};
InteropRun run_interop_window(const gfx::RenderRequest& request, int frames, float yaw_step);

}  // namespace julia
