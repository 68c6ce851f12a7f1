#pragma once
// The julia lab's scenes and the settings they read from --param.
#include <vector>

#include <gfx/scene.h>

#include "julia_render.h"

namespace julia {

// Every --param of the lab, read (and checked) in one place; gfx::InputError
// names the parameter and the range. `camera` (the viewer's) overrides the
// camera parameters when set.
FrameSettings frame_settings(const gfx::RenderRequest& request);

// Where a frame is rendered: "cpu" (default) or "gpu" (--param device=gpu),
// which falls back to the CPU with one line on stderr when no GPU answers.
bool wants_gpu(const gfx::RenderRequest& request);

std::vector<gfx::Scene> all_scenes();

}  // namespace julia
