// The pipeline lab's binary: every scene of scenes.cpp behind gfx::LabApp.
#include <gfx/app.h>

#include "scenes.h"
#include "sweep.h"

int main(int argc, char** argv) {
    gfx::LabApp app;
    for (gfx::Scene& scene : pipeline::all_scenes()) app.add_scene(std::move(scene));
    app.set_sweep(pipeline::run_sweep);  // --sweep [DIR]: sweep.h
    return app.run(argc, argv);
}
