/* programs.cpp: the vertex and fragment programs. This is one of the two
   files you edit (the other is filtering.cpp).

   A programmable GPU runs two small programs for every primitive: a vertex
   program once per vertex (transform to clip space, per-vertex lighting,
   attributes for the fragments) and a fragment program once per covered
   pixel (the colour from the interpolated attributes, the depth test). The
   given pipeline (pipeline.h) does the rest. Lighting is Blinn-Phong
   (Blinn, "Models of Light Reflection for Computer Synthesized Pictures",
   SIGGRAPH 1977) as OpenGL's fixed function computes it with a local viewer
   (OpenGL 2.1 specification, section 2.14.1); reflection mapping uses
   OpenGL's sphere map (section 2.11.4, GL_SPHERE_MAP). See README.md.

   Conventions (pipeline.h, programs.h): a vertex program writes
   out.position = clip_position(p) (projection * modelview * p) and its
   attributes in the slots of programs.h's table; normals and positions for
   lighting are in EYE space (eye_position, eye_direction), where the eye is
   at the origin. Window depth f.z: 0 near, 1 far, smaller is nearer.
   Each TODO is a task; `--case pipeline.<task>` runs its cases.
*/
#include "programs.h"

#include <algorithm>
#include <cmath>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <gfx/todo.h>

namespace pipeline {

glm::vec3 blinn_phong(const Uniforms& u, const glm::vec3& position, const glm::vec3& normal,
                      const glm::vec3& kd) {
    // TODO pipeline.blinn_phong: Blinn-Phong at an eye-space point (OpenGL 2.1
    // section 2.14.1 with GL_LIGHT_MODEL_LOCAL_VIEWER; README.md, "Lighting").
    //   N = normal / |normal|, V = -position / |position| (the eye at the
    //   origin), for each light L = (light.position - position) / |...|,
    //   H = (L + V) / |L + V|;
    //   colour = kd * u.ambient + sum over u.lights of
    //            kd * light.color * max(0, N.L)
    //            + (N.L > 0 ? u.specular_color * max(0, N.H)^u.specular_exponent : 0).
    //   A zero-length vector normalises to zero (a zero-length normal gives
    //   the ambient term only; a light at the surface adds nothing). Do not
    //   clamp here. Never NaN for finite input.
    // Stub: the unlit diffuse colour.
    GFX_TODO("pipeline.blinn_phong");
    (void)u;
    (void)position;
    (void)normal;
    return kd;
}

bool depth_test(const Fragment& f, FrameBuffer& fb) {
    // TODO pipeline.depth_test: if f.z < fb.depth(f.x, f.y) (strictly: equal
    // depths keep the fragment drawn first, as GL_LESS; NaN never passes),
    // store f.z with fb.set_depth and return true; otherwise return false.
    // Stub: every fragment passes and nothing is stored (the painter's algorithm).
    GFX_TODO("pipeline.depth_test");
    (void)f;
    (void)fb;
    return true;
}

namespace {

// ---- per-vertex shading -----------------------------------------------------

class SmoothShadedVP : public VertexProgram {
  public:
    int attribute_count() const override { return 3; }
    void vertex(const VertexInput& in, Vertex& out) const override {
        out.position = clip_position(in.position);
        // TODO pipeline.SmoothShadedVP: Gouraud shading. Write to slot::color
        // blinn_phong at the vertex (eye_position(in.position),
        // eye_direction(in.normal), diffuse colour in.color), clamped to
        // [0, 1] as OpenGL clamps vertex colours (2.1 section 2.14.6).
        // Stub: the unlit colour, as ConstColorVP.
        GFX_TODO("pipeline.SmoothShadedVP");
        write3(out, slot::color, in.color);
    }
};

class ColorZBufferFP : public FragmentProgram {
  public:
    int attribute_count() const override { return 3; }
    void fragment(const Fragment& f, FrameBuffer& fb) const override {
        // TODO pipeline.ColorZBufferFP: the interpolated colour (slot::color)
        // where depth_test passes; nothing where it fails.
        // Stub: TrivialColorFP, no depth test.
        GFX_TODO("pipeline.ColorZBufferFP");
        fb.set_color(f.x, f.y, read3(f, slot::color));
    }
};

class TexturedSmoothShadedVP : public VertexProgram {
  public:
    int attribute_count() const override { return 5; }
    void vertex(const VertexInput& in, Vertex& out) const override {
        out.position = clip_position(in.position);
        // TODO pipeline.TexturedSmoothShadedVP: as SmoothShadedVP (the clamped
        // lit colour in slot::color), plus in.uv in slot::uv.
        // Stub: the unlit colour and uv (0, 0).
        GFX_TODO("pipeline.TexturedSmoothShadedVP");
        write3(out, slot::color, in.color);
        write2(out, slot::uv, glm::vec2(0.0f));
    }
};

class TexturedFP : public FragmentProgram {
  public:
    int attribute_count() const override { return 5; }
    void fragment(const Fragment& f, FrameBuffer& fb) const override {
        // TODO pipeline.TexturedFP: where depth_test passes, the interpolated
        // colour times the texture (GL_MODULATE, 2.1 section 3.8.13):
        //   uniforms->texture->sample(read2(f, slot::uv), read2_ddx(f, slot::uv),
        //                             read2_ddy(f, slot::uv))
        // (the derivatives matter to the trilinear filter only).
        // Stub: the colour, untextured, no depth test.
        GFX_TODO("pipeline.TexturedFP");
        fb.set_color(f.x, f.y, read3(f, slot::color));
    }
};

// ---- per-fragment shading ---------------------------------------------------

class FragmentShadedVP : public VertexProgram {
  public:
    int attribute_count() const override { return 9; }
    void vertex(const VertexInput& in, Vertex& out) const override {
        out.position = clip_position(in.position);
        // TODO pipeline.FragmentShadedVP: pass what per-fragment lighting
        // needs: in.color to slot::color, the eye-space normal
        // (eye_direction(in.normal), not normalised) to slot::normal, the
        // eye-space position to slot::position.
        // Stub: the colour only.
        GFX_TODO("pipeline.FragmentShadedVP");
        write3(out, slot::color, in.color);
        write3(out, slot::normal, glm::vec3(0.0f));
        write3(out, slot::position, glm::vec3(0.0f));
    }
};

class PhongShadedFP : public FragmentProgram {
  public:
    int attribute_count() const override { return 9; }
    void fragment(const Fragment& f, FrameBuffer& fb) const override {
        // TODO pipeline.PhongShadedFP: where depth_test passes, blinn_phong
        // at the fragment: the interpolated position, normal (blinn_phong
        // normalises it: interpolation shortens it) and colour. Not clamped:
        // the frame buffer clamps.
        // Stub: the colour, unlit, no depth test.
        GFX_TODO("pipeline.PhongShadedFP");
        fb.set_color(f.x, f.y, read3(f, slot::color));
    }
};

class TexturedFragmentShadedVP : public VertexProgram {
  public:
    int attribute_count() const override { return 11; }
    void vertex(const VertexInput& in, Vertex& out) const override {
        out.position = clip_position(in.position);
        // TODO pipeline.TexturedFragmentShadedVP: as FragmentShadedVP, plus
        // in.uv in slot::textured_uv.
        // Stub: the colour only.
        GFX_TODO("pipeline.TexturedFragmentShadedVP");
        write3(out, slot::color, in.color);
        write3(out, slot::normal, glm::vec3(0.0f));
        write3(out, slot::position, glm::vec3(0.0f));
        write2(out, slot::textured_uv, glm::vec2(0.0f));
    }
};

class TexturedPhongFP : public FragmentProgram {
  public:
    int attribute_count() const override { return 11; }
    void fragment(const Fragment& f, FrameBuffer& fb) const override {
        // TODO pipeline.TexturedPhongFP: as PhongShadedFP, with the diffuse
        // colour k_d = interpolated colour times the texture at
        // slot::textured_uv (sample with read2_ddx / read2_ddy, as TexturedFP).
        // Stub: the colour, unlit, no depth test.
        GFX_TODO("pipeline.TexturedPhongFP");
        fb.set_color(f.x, f.y, read3(f, slot::color));
    }
};

class ReflectionMapFP : public FragmentProgram {
  public:
    int attribute_count() const override { return 9; }
    void fragment(const Fragment& f, FrameBuffer& fb) const override {
        // TODO pipeline.ReflectionMapFP: where depth_test passes, the mirror
        // reflection looked up in the sphere map uniforms->environment
        // (OpenGL 2.1 section 2.11.4, GL_SPHERE_MAP), per fragment:
        //   u = unit vector from the eye to the point (slot::position),
        //   n = unit normal (slot::normal), r = u - 2 (n.u) n,
        //   m = 2 sqrt(r.x^2 + r.y^2 + (r.z + 1)^2),
        //   (s, t) = (r.x / m + 1/2, r.y / m + 1/2), or (1, 1/2) when m = 0;
        //   the colour is environment->sample((s, t)), unlit.
        // Stub: the colour, no depth test.
        GFX_TODO("pipeline.ReflectionMapFP");
        fb.set_color(f.x, f.y, read3(f, slot::color));
    }
};

// ---- normal mapping (extra) -------------------------------------------------

class NormalMappedVP : public VertexProgram {
  public:
    int attribute_count() const override { return 15; }
    void vertex(const VertexInput& in, Vertex& out) const override {
        out.position = clip_position(in.position);
        // TODO pipeline.NormalMappedVP (extra): as TexturedFragmentShadedVP,
        // plus the eye-space tangent (eye_direction of in.tangent's xyz) in
        // slot::tangent and its handedness in.tangent.w in slot::handedness.
        // Stub: the colour only.
        GFX_TODO("pipeline.NormalMappedVP");
        write3(out, slot::color, in.color);
        write3(out, slot::normal, glm::vec3(0.0f));
        write3(out, slot::position, glm::vec3(0.0f));
        write2(out, slot::textured_uv, glm::vec2(0.0f));
        write3(out, slot::tangent, glm::vec3(0.0f));
        out.attributes[slot::handedness] = 1.0f;
    }
};

class NormalMappedFP : public FragmentProgram {
  public:
    int attribute_count() const override { return 15; }
    void fragment(const Fragment& f, FrameBuffer& fb) const override {
        // TODO pipeline.NormalMappedFP (extra): per-fragment Blinn-Phong with
        // the normal from uniforms->normal_map (README.md, "Normal mapping"):
        //   n = unit interpolated normal; t = unit (tangent - (n.tangent) n);
        //   b = w cross(n, t) with w = -1 if the handedness < 0, else +1;
        //   m = 2 normal_map->sample(uv) - 1; N' = m.x t + m.y b + m.z n;
        //   k_d = colour, times texture->sample(uv) if uniforms->texture;
        //   the colour is blinn_phong(position, N', k_d), where depth_test passes.
        // Stub: the colour, unlit, no depth test.
        GFX_TODO("pipeline.NormalMappedFP");
        fb.set_color(f.x, f.y, read3(f, slot::color));
    }
};

}  // namespace

// ---- the registry (given: keep it as it is) -------------------------------------

std::unique_ptr<VertexProcessor> make_vertex_program(std::string_view name) {
    if (name == "ConstColorVP") return std::make_unique<ConstColorVP>();
    if (name == "SmoothShadedVP") return std::make_unique<SmoothShadedVP>();
    if (name == "TexturedSmoothShadedVP") return std::make_unique<TexturedSmoothShadedVP>();
    if (name == "FragmentShadedVP") return std::make_unique<FragmentShadedVP>();
    if (name == "TexturedFragmentShadedVP") return std::make_unique<TexturedFragmentShadedVP>();
    if (name == "NormalMappedVP") return std::make_unique<NormalMappedVP>();
    return nullptr;
}

std::unique_ptr<FragmentProcessor> make_fragment_program(std::string_view name) {
    if (name == "TrivialColorFP") return std::make_unique<TrivialColorFP>();
    if (name == "ColorZBufferFP") return std::make_unique<ColorZBufferFP>();
    if (name == "TexturedFP") return std::make_unique<TexturedFP>();
    if (name == "PhongShadedFP") return std::make_unique<PhongShadedFP>();
    if (name == "TexturedPhongFP") return std::make_unique<TexturedPhongFP>();
    if (name == "ReflectionMapFP") return std::make_unique<ReflectionMapFP>();
    if (name == "NormalMappedFP") return std::make_unique<NormalMappedFP>();
    return nullptr;
}

}  // namespace pipeline
