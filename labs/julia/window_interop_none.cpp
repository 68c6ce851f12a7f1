// Where the lab is built without CUDA or GLFW: no interop viewer.
#include "window_interop.h"

namespace julia {

bool interop_available() { return false; }
int show_in_interop_window(const gfx::Scene&, const gfx::RenderRequest&) {
    throw InteropUnavailable("this build has no CUDA-OpenGL viewer (built without CUDA or GLFW)");
}
InteropRun run_interop(const gfx::RenderRequest&, InteropSurface, int, float) {
    throw InteropUnavailable("this build has no CUDA-OpenGL viewer (built without CUDA or GLFW)");
}

}  // namespace julia
