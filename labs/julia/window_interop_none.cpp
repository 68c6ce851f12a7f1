// Where the lab is built without CUDA or GLFW: no interop viewer.
#include <gfx/error.h>

#include "window_interop.h"

namespace julia {

bool interop_available() { return false; }
int show_in_interop_window(const gfx::Scene&, const gfx::RenderRequest&) {
    throw gfx::InputError("--window with device=gpu: this build has no CUDA-OpenGL viewer");
}
InteropRun run_interop_window(const gfx::RenderRequest&, int, float) {
    throw gfx::InputError("this build has no CUDA-OpenGL viewer");
}

}  // namespace julia
