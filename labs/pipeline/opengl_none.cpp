// Given code of the pipeline lab, built where the framework has no headless
// OpenGL context (neither OSMesa nor EGL was found): the comparison says so.
#include "opengl.h"

#include <gfx/error.h>

namespace pipeline {

namespace {
[[noreturn]] void no_gl() {
    throw gfx::InputError("OpenGL: this build has no headless context (OSMesa or EGL was not found)");
}
}  // namespace

bool opengl_supports(const std::string&, std::string* why) {
    if (why) *why = "this build has no headless OpenGL context";
    return false;
}
gfx::ImageRgba8 render_opengl(const SceneSetup&, int, int) { no_gl(); }
const char* phong_glsl_fragment_shader() { return ""; }
struct OpenGlRenderer::Impl {};
OpenGlRenderer::OpenGlRenderer(const SceneSetup&, int, int) { no_gl(); }
OpenGlRenderer::~OpenGlRenderer() = default;
void OpenGlRenderer::draw() {}
void OpenGlRenderer::finish() {}
gfx::ImageRgba8 OpenGlRenderer::read_back() { return {}; }
std::string OpenGlRenderer::renderer() const { return {}; }

}  // namespace pipeline
