// The caustics lab's binary: every scene of scenes.cpp behind gfx::LabApp,
// and --sweep (the caustic map's error against run time, sweep.cpp).
#include <gfx/app.h>

#include "scenes.h"

int main(int argc, char** argv) {
    gfx::LabApp app;
    for (gfx::Scene& scene : caustics::all_scenes()) app.add_scene(std::move(scene));
    app.set_sweep(
        [](const gfx::LabApp::SweepRequest& r) { return caustics::caustic_sweep(r.request); });
    return app.run(argc, argv);
}
