// The pipeline lab's binary: every scene of scenes.cpp behind gfx::LabApp.
#include <gfx/app.h>

#include "scenes.h"

int main(int argc, char** argv) {
    gfx::LabApp app;
    for (gfx::Scene& scene : pipeline::all_scenes()) app.add_scene(std::move(scene));
    return app.run(argc, argv);
}
