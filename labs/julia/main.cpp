// The julia lab's binary: its scenes behind gfx::LabApp, its --sweep, and the
// CUDA-OpenGL viewer for --window --param device=gpu where CUDA and a display
// are there (the framework's viewer otherwise, rendering on the CPU).
#include <cstdio>

#include <gfx/app.h>
#include <gfx/window.h>

#include "julia_sweep.h"
#include "scenes.h"
#include "window_interop.h"

int main(int argc, char** argv) {
    gfx::LabApp app;
    for (gfx::Scene& scene : julia::all_scenes()) app.add_scene(std::move(scene));
    app.set_sweep(julia::sweep);
    app.set_window([](const gfx::Scene& scene, const gfx::RenderRequest& request) {
        if (scene.name == "julia" && julia::wants_gpu(request) && julia::interop_available()) {
            try {
                return julia::show_in_interop_window(scene, request);
            } catch (const julia::InteropUnavailable& e) {
                // No GL context on the GPU here (Xvfb has no NVIDIA GLX, say):
                // the framework's viewer still shows the scene, drawn by its renderer.
                std::fprintf(stderr, "julia: no CUDA-OpenGL window (%s); the framework's viewer shows the CPU render\n",
                             e.what());
            }
        }
        return gfx::show_scene_in_window(scene, request);
    });
    return app.run(argc, argv);
}
