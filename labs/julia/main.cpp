// The julia lab's binary: its scenes behind gfx::LabApp, its --sweep, and the
// CUDA-OpenGL viewer for --window --param device=gpu where CUDA and a display
// are there (the framework's viewer otherwise, rendering on the CPU).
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
        if (scene.name == "julia" && julia::wants_gpu(request) && julia::interop_available())
            return julia::show_in_interop_window(scene, request);
        return gfx::show_scene_in_window(scene, request);
    });
    return app.run(argc, argv);
}
