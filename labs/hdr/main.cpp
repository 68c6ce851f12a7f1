// The hdr lab's binary: every scene of scenes.cpp behind gfx::LabApp, and
// --sweep (irradiance error against run time).
#include <gfx/app.h>

#include "scenes.h"

int main(int argc, char** argv) {
    gfx::LabApp app;
    for (gfx::Scene& scene : hdr::all_scenes()) app.add_scene(std::move(scene));
    app.set_sweep([](const gfx::LabApp::SweepRequest& r) { return hdr::irradiance_sweep(r.request); });
    return app.run(argc, argv);
}
