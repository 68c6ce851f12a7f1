#pragma once
// Given code of the pipeline lab: what the vertex and fragment programs share
// (their base classes, the attribute layouts, the worked examples), and the
// declarations of what you write in programs.cpp.
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "pipeline.h"

namespace pipeline {

// ---- attribute layouts -----------------------------------------------------
// The slots of Vertex::attributes (and Fragment::attributes) each pair of
// programs agrees on. A vertex program writes them, the rasterizer
// interpolates them perspective-correctly, the fragment program reads them.
//
//   ConstColorVP, SmoothShadedVP      colour 0-2                            (3)
//   TexturedSmoothShadedVP            colour 0-2, uv 3-4                     (5)
//   FragmentShadedVP                  colour 0-2, normal 3-5, position 6-8   (9)
//   TexturedFragmentShadedVP          as FragmentShadedVP, uv 9-10          (11)
//   NormalMappedVP (extra)            as TexturedFragmentShadedVP,
//                                     tangent 11-13, handedness 14          (15)
// Normals and positions are in EYE space.
namespace slot {
inline constexpr int color = 0;
inline constexpr int uv = 3;  // TexturedSmoothShadedVP
inline constexpr int normal = 3;
inline constexpr int position = 6;
inline constexpr int textured_uv = 9;  // TexturedFragmentShadedVP, NormalMappedVP
inline constexpr int tangent = 11;
inline constexpr int handedness = 14;
}  // namespace slot

inline void write2(Vertex& v, int slot, const glm::vec2& value) {
    v.attributes[slot] = value.x;
    v.attributes[slot + 1] = value.y;
}
inline void write3(Vertex& v, int slot, const glm::vec3& value) {
    v.attributes[slot] = value.x;
    v.attributes[slot + 1] = value.y;
    v.attributes[slot + 2] = value.z;
}
inline glm::vec2 read2(const Fragment& f, int slot) {
    return {f.attributes[slot], f.attributes[slot + 1]};
}
inline glm::vec3 read3(const Fragment& f, int slot) {
    return {f.attributes[slot], f.attributes[slot + 1], f.attributes[slot + 2]};
}
// d(slot, slot + 1) per window pixel along x and y; zero when the pipeline
// computed no derivatives (FragmentProcessor::needs_derivatives).
inline glm::vec2 read2_ddx(const Fragment& f, int slot) {
    return f.ddx ? glm::vec2(f.ddx[slot], f.ddx[slot + 1]) : glm::vec2(0.0f);
}
inline glm::vec2 read2_ddy(const Fragment& f, int slot) {
    return f.ddy ? glm::vec2(f.ddy[slot], f.ddy[slot + 1]) : glm::vec2(0.0f);
}

// ---- base classes ----------------------------------------------------------

// A vertex program with the uniforms at hand: `uniforms` points at the
// pipeline's, and `mvp` = projection * modelview is kept up to date.
class VertexProgram : public VertexProcessor {
  public:
    void update_transforms(const Uniforms& u) override {
        uniforms = &u;
        mvp = u.projection * u.modelview;
    }
    void update_light_model(const Uniforms& u) override { uniforms = &u; }

  protected:
    // The clip-space position of an object-space point (gl_Position).
    glm::vec4 clip_position(const glm::vec3& p) const { return mvp * glm::vec4(p, 1.0f); }
    // Object space to eye space: a point, and a direction (normals,
    // tangents: the rotation part only; not normalised).
    glm::vec3 eye_position(const glm::vec3& p) const {
        return glm::vec3(uniforms->modelview * glm::vec4(p, 1.0f));
    }
    glm::vec3 eye_direction(const glm::vec3& d) const { return uniforms->normal_matrix * d; }

    const Uniforms* uniforms = nullptr;
    glm::mat4 mvp{1.0f};
};

// A fragment program with the uniforms at hand. It asks for derivatives
// (Fragment::ddx, ddy) exactly when a trilinear texture is bound.
class FragmentProgram : public FragmentProcessor {
  public:
    void update_uniforms(const Uniforms& u) override { uniforms = &u; }
    bool needs_derivatives(const Uniforms& u) const override {
        return u.texture && u.texture->filter() == Texture::Filter::trilinear;
    }

  protected:
    const Uniforms* uniforms = nullptr;
};

// ---- the worked examples (given) -------------------------------------------

// Transforms the vertex and passes its colour on, unlit.
class ConstColorVP : public VertexProgram {
  public:
    int attribute_count() const override { return 3; }
    void vertex(const VertexInput& in, Vertex& out) const override {
        out.position = clip_position(in.position);
        write3(out, slot::color, in.color);
    }
};

// Writes the interpolated colour, with no depth test: the last fragment drawn
// at a pixel wins (the painter's algorithm, in drawing order).
class TrivialColorFP : public FragmentProgram {
  public:
    int attribute_count() const override { return 3; }
    void fragment(const Fragment& f, FrameBuffer& fb) const override {
        fb.set_color(f.x, f.y, read3(f, slot::color));
    }
};

// ---- yours (programs.cpp) --------------------------------------------------

// Blinn-Phong with a local viewer and local lights, several lights and the
// ambient term (README.md, "Lighting"): at eye-space `position` with the
// eye-space `normal` (any length; zero-length: ambient only) and the diffuse
// colour k_d,
//   k_d * ambient + sum over lights i of
//       k_d * I_i * max(0, N.L_i) + [N.L_i > 0] k_s * max(0, N.H_i)^p.
// Not clamped.
glm::vec3 blinn_phong(const Uniforms& u, const glm::vec3& position, const glm::vec3& normal,
                      const glm::vec3& diffuse_color);

// The depth test of every z-buffered fragment program: true, with the
// fragment's depth written, when f.z is nearer (smaller) than what the frame
// buffer holds at (f.x, f.y); false otherwise.
bool depth_test(const Fragment& f, FrameBuffer& fb);

// Every program of this lab by its class name ("ConstColorVP",
// "SmoothShadedVP", ..., "PhongShadedFP"); null for an unknown name.
std::unique_ptr<VertexProcessor> make_vertex_program(std::string_view name);
std::unique_ptr<FragmentProcessor> make_fragment_program(std::string_view name);

}  // namespace pipeline
