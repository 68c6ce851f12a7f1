/* programs.cpp: a second correct implementation of the pipeline lab's
   programs, written in other (equally correct) float orders than the
   reference solution: glm::normalize, pow as exp2(p log2 x), the lights
   summed last to first, the diffuse product grouped differently, the sphere
   map through an inverse square root. Graded against the reference
   solution (`gfx-grade grade solutions/pipeline/alt --lab pipeline`), its
   measured error is what the lab.toml gates must allow (lab.toml says so at
   each gate). Under solutions/, so that a student release leaves it out.

   Original header of the reference solution follows.

   A programmable GPU runs two small programs for every primitive: a vertex
   program once per vertex (transform to clip space, per-vertex lighting,
   attributes for the fragments) and a fragment program once per covered
   pixel (the colour from the interpolated attributes, the depth test). The
   given pipeline (pipeline.h) does the rest. Lighting is Blinn-Phong
   (Blinn, "Models of Light Reflection for Computer Synthesized Pictures",
   SIGGRAPH 1977) as OpenGL's fixed function computes it with a local viewer
   (OpenGL 2.1 specification, section 2.14.1); reflection mapping uses
   OpenGL's sphere map (section 2.11.4, GL_SPHERE_MAP). See README.md.
*/
#include "programs.h"

#include <algorithm>
#include <cmath>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

namespace pipeline {

namespace {

// v / |v|, or zero for a zero-length (or non-finite) vector: a light at the
// surface, a zero-length normal or the eye at the surface then adds nothing.
glm::vec3 unit_or_zero(const glm::vec3& v) {
    const float len2 = glm::dot(v, v);
    if (!(len2 > 0.0f) || !std::isfinite(len2)) return glm::vec3(0.0f);
    return v * (1.0f / std::sqrt(len2));
}

}  // namespace

glm::vec3 blinn_phong(const Uniforms& u, const glm::vec3& position, const glm::vec3& normal,
                      const glm::vec3& kd) {
    glm::vec3 color = kd * u.ambient;
    const glm::vec3 n = unit_or_zero(normal);
    if (n == glm::vec3(0.0f)) return color;
    // Local viewer: the eye is at the origin of eye space.
    const glm::vec3 v = unit_or_zero(-position);
    glm::vec3 diffuse(0.0f), specular(0.0f);
    for (std::size_t k = u.lights.size(); k-- > 0;) {
        const Light& light = u.lights[k];
        const glm::vec3 l = unit_or_zero(light.position - position);
        const float n_dot_l = n.x * l.x + n.y * l.y + n.z * l.z;
        if (!(n_dot_l > 0.0f)) continue;
        diffuse += light.color * n_dot_l;
        const glm::vec3 h = unit_or_zero(l + v);
        const float n_dot_h = std::max(glm::dot(h, n), 0.0f);
        const float s = n_dot_h > 0.0f ? std::exp2(u.specular_exponent * std::log2(n_dot_h))
                                       : (u.specular_exponent == 0.0f ? 1.0f : 0.0f);
        specular += glm::vec3(s);
    }
    return color + kd * diffuse + u.specular_color * specular;
}

bool depth_test(const Fragment& f, FrameBuffer& fb) {
    // Smaller is nearer (window z: 0 near, 1 far); strictly, as GL_LESS.
    if (!(f.z < fb.depth(f.x, f.y))) return false;
    fb.set_depth(f.x, f.y, f.z);
    return true;
}

namespace {

// ---- per-vertex shading -----------------------------------------------------

class SmoothShadedVP : public VertexProgram {
  public:
    int attribute_count() const override { return 3; }
    void vertex(const VertexInput& in, Vertex& out) const override {
        out.position = clip_position(in.position);
        const glm::vec3 c = blinn_phong(*uniforms, eye_position(in.position),
                                        eye_direction(in.normal), in.color);
        // OpenGL clamps vertex colours to [0, 1] before interpolating them.
        write3(out, slot::color, glm::clamp(c, 0.0f, 1.0f));
    }
};

class ColorZBufferFP : public FragmentProgram {
  public:
    int attribute_count() const override { return 3; }
    void fragment(const Fragment& f, FrameBuffer& fb) const override {
        if (depth_test(f, fb)) fb.set_color(f.x, f.y, read3(f, slot::color));
    }
};

// SmoothShadedVP's attributes, and the uv after them.
class TexturedSmoothShadedVP : public SmoothShadedVP {
  public:
    int attribute_count() const override { return 5; }
    void vertex(const VertexInput& in, Vertex& out) const override {
        SmoothShadedVP::vertex(in, out);
        write2(out, slot::uv, in.uv);
    }
};

class TexturedFP : public FragmentProgram {
  public:
    int attribute_count() const override { return 5; }
    void fragment(const Fragment& f, FrameBuffer& fb) const override {
        if (!depth_test(f, fb)) return;
        const glm::vec3 t = uniforms->texture->sample(read2(f, slot::uv), read2_ddx(f, slot::uv),
                                                      read2_ddy(f, slot::uv));
        // GL_MODULATE: the lit colour times the texture.
        fb.set_color(f.x, f.y, read3(f, slot::color) * t);
    }
};

// ---- per-fragment shading ---------------------------------------------------

class FragmentShadedVP : public VertexProgram {
  public:
    int attribute_count() const override { return 9; }
    void vertex(const VertexInput& in, Vertex& out) const override {
        out.position = clip_position(in.position);
        write3(out, slot::color, in.color);
        write3(out, slot::normal, eye_direction(in.normal));
        write3(out, slot::position, eye_position(in.position));
    }
};

class PhongShadedFP : public FragmentProgram {
  public:
    int attribute_count() const override { return 9; }
    void fragment(const Fragment& f, FrameBuffer& fb) const override {
        if (!depth_test(f, fb)) return;
        // The interpolated normal is shorter than 1 inside a triangle:
        // blinn_phong normalises it.
        fb.set_color(f.x, f.y,
                     blinn_phong(*uniforms, read3(f, slot::position), read3(f, slot::normal),
                                 read3(f, slot::color)));
    }
};

// FragmentShadedVP's attributes, and the uv after them.
class TexturedFragmentShadedVP : public FragmentShadedVP {
  public:
    int attribute_count() const override { return 11; }
    void vertex(const VertexInput& in, Vertex& out) const override {
        FragmentShadedVP::vertex(in, out);
        write2(out, slot::textured_uv, in.uv);
    }
};

class TexturedPhongFP : public FragmentProgram {
  public:
    int attribute_count() const override { return 11; }
    void fragment(const Fragment& f, FrameBuffer& fb) const override {
        if (!depth_test(f, fb)) return;
        const glm::vec3 t =
            uniforms->texture->sample(read2(f, slot::textured_uv), read2_ddx(f, slot::textured_uv),
                                      read2_ddy(f, slot::textured_uv));
        fb.set_color(f.x, f.y,
                     blinn_phong(*uniforms, read3(f, slot::position), read3(f, slot::normal),
                                 read3(f, slot::color) * t));
    }
};

class ReflectionMapFP : public FragmentProgram {
  public:
    int attribute_count() const override { return 9; }
    void fragment(const Fragment& f, FrameBuffer& fb) const override {
        if (!depth_test(f, fb)) return;
        // OpenGL's sphere map (2.1 section 2.11.4): u the unit vector from the
        // eye to the point, r its reflection about the unit normal.
        const glm::vec3 u = unit_or_zero(read3(f, slot::position));
        const glm::vec3 n = unit_or_zero(read3(f, slot::normal));
        const glm::vec3 r = u - 2.0f * glm::dot(n, u) * n;
        const float m2 = r.x * r.x + r.y * r.y + (r.z + 1.0f) * (r.z + 1.0f);
        const float k = 0.5f / std::sqrt(m2);
        const glm::vec2 st = m2 > 0.0f ? glm::vec2(0.5f + k * r.x, 0.5f + k * r.y)
                                       : glm::vec2(1.0f, 0.5f);
        fb.set_color(f.x, f.y, uniforms->environment->sample(st));
    }
};

// ---- normal mapping (extra) -------------------------------------------------

// TexturedFragmentShadedVP's attributes, and the tangent frame after them.
class NormalMappedVP : public TexturedFragmentShadedVP {
  public:
    int attribute_count() const override { return 15; }
    void vertex(const VertexInput& in, Vertex& out) const override {
        TexturedFragmentShadedVP::vertex(in, out);
        write3(out, slot::tangent, eye_direction(glm::vec3(in.tangent)));
        out.attributes[slot::handedness] = in.tangent.w;
    }
};

class NormalMappedFP : public FragmentProgram {
  public:
    int attribute_count() const override { return 15; }
    void fragment(const Fragment& f, FrameBuffer& fb) const override {
        if (!depth_test(f, fb)) return;
        const glm::vec2 uv = read2(f, slot::textured_uv);
        const glm::vec3 n = unit_or_zero(read3(f, slot::normal));
        // Gram-Schmidt: the interpolated tangent made perpendicular to n.
        const glm::vec3 t = unit_or_zero(read3(f, slot::tangent) - glm::dot(n, read3(f, slot::tangent)) * n);
        const float w = f.attributes[slot::handedness] < 0.0f ? -1.0f : 1.0f;
        const glm::vec3 b = w * glm::cross(n, t);
        // The map stores tangent-space normals as 0.5 + 0.5 n.
        const glm::vec3 m = 2.0f * uniforms->normal_map->sample(uv) - 1.0f;
        const glm::vec3 mapped = m.x * t + m.y * b + m.z * n;
        glm::vec3 kd = read3(f, slot::color);
        if (uniforms->texture) kd *= uniforms->texture->sample(uv);
        fb.set_color(f.x, f.y, blinn_phong(*uniforms, read3(f, slot::position), mapped, kd));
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
