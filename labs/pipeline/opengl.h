#pragma once
// Given code of the pipeline lab: the same SceneSetup drawn by OpenGL in the
// framework's headless context (gfx/headless.h: OSMesa, or EGL where OSMesa is
// missing; Mesa's software rasterizers), for the modes OpenGL can draw:
//   trivial, zbuffer   fixed function, unlit
//   smooth             fixed-function lighting (GL_LIGHTING, local viewer,
//                      GL_COLOR_MATERIAL), Gouraud shading
//   textured           the same, GL_MODULATE with the scene's texture
//                      (GL_NEAREST or GL_LINEAR, GL_REPEAT)
//   phong              a GLSL program equal to PhongShadedFP (phong_glsl)
// Same camera, window mapping (gfx::viewport's is glViewport's), lights and
// material as the software pipeline, so the two pictures can be compared
// (tests/pipeline_test.cpp and README.md, "OpenGL beside it").
#include <memory>
#include <string>

#include <gfx/image.h>

#include "scenes.h"

namespace pipeline {

// Whether OpenGL draws this shading mode here (and why not, in `why`).
bool opengl_supports(const std::string& shading, std::string* why = nullptr);

// One frame of `setup` through OpenGL. Throws gfx::InputError for a shading
// mode OpenGL cannot draw or when no headless context can be made.
gfx::ImageRgba8 render_opengl(const SceneSetup& setup, int width, int height);

// The GLSL fragment shader equal to PhongShadedFP (and blinn_phong).
const char* phong_glsl_fragment_shader();

// A context with the setup uploaded once (static vertex buffers), to draw
// many frames: the benchmark's peer.
class OpenGlRenderer {
  public:
    OpenGlRenderer(const SceneSetup& setup, int width, int height);
    ~OpenGlRenderer();
    OpenGlRenderer(const OpenGlRenderer&) = delete;
    OpenGlRenderer& operator=(const OpenGlRenderer&) = delete;
    void draw();            // one frame (clear, every item)
    void finish();          // glFinish
    gfx::ImageRgba8 read_back();
    std::string renderer() const;  // GL_RENDERER

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace pipeline
