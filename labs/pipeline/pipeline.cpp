// Given code of the pipeline lab: the frame buffer and the pipeline's
// assembly, clipping and rasterizing stages (the last two through the
// framework's rasterizer, gfx/raster.h).
#include "pipeline.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include <gfx/camera.h>
#include <gfx/error.h>

#include "pipeline_raster.h"

namespace pipeline {

FrameBuffer::FrameBuffer(int width, int height)
    : width_(width), height_(height), image_(width, height, gfx::Rgba8{0, 0, 0, 255}),
      depth_(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), 1.0f) {}

void FrameBuffer::clear(const glm::vec3& color, float depth) {
    image_.fill(gfx::to_rgba8(glm::vec4(color, 1.0f)));
    std::fill(depth_.begin(), depth_.end(), depth);
}

Pipeline::Pipeline(FrameBuffer& framebuffer) : framebuffer_(framebuffer) {
    uniforms_.viewport = gfx::viewport(framebuffer.width(), framebuffer.height());
}

void Pipeline::set_programs(VertexProcessor& vp, FragmentProcessor& fp, const char* vp_name,
                            const char* fp_name) {
    const int nv = vp.attribute_count();
    const int nf = fp.attribute_count();
    if (nv < 0 || nv > max_attributes || nf < 0 || nf > max_attributes)
        throw gfx::InputError(std::string("pipeline: ") + vp_name + " passes " + std::to_string(nv) +
                              " attributes and " + fp_name + " reads " + std::to_string(nf) +
                              ": each must be 0 to " + std::to_string(max_attributes));
    // The rasterizer interpolates what the vertex program writes and the
    // fragment program reads the same slots: the two must agree on the count
    // (and, by their documentation, on the layout).
    if (nv != nf)
        throw gfx::InputError(std::string("pipeline: ") + vp_name + " passes " + std::to_string(nv) +
                              " attributes but " + fp_name + " reads " + std::to_string(nf) +
                              ": the two programs do not fit together");
    if (in_primitive_) throw std::logic_error("pipeline: set_programs between begin and end");
    vp_ = &vp;
    fp_ = &fp;
    attribute_count_ = nv;
    notify_all();
}

void Pipeline::notify_all() {
    if (vp_) {
        vp_->update_transforms(uniforms_);
        vp_->update_light_model(uniforms_);
    }
    if (fp_) fp_->update_uniforms(uniforms_);
}

void Pipeline::set_modelview(const glm::mat4& modelview) {
    uniforms_.modelview = modelview;
    uniforms_.normal_matrix = glm::mat3(modelview);
    if (vp_) vp_->update_transforms(uniforms_);
    if (fp_) fp_->update_uniforms(uniforms_);
}

void Pipeline::set_projection(const glm::mat4& projection) {
    uniforms_.projection = projection;
    if (vp_) vp_->update_transforms(uniforms_);
    if (fp_) fp_->update_uniforms(uniforms_);
}

void Pipeline::set_lights(const std::vector<Light>& lights) {
    uniforms_.lights = lights;
    if (vp_) vp_->update_light_model(uniforms_);
    if (fp_) fp_->update_uniforms(uniforms_);
}

void Pipeline::set_material(const glm::vec3& ambient, const glm::vec3& specular_color,
                            float exponent) {
    uniforms_.ambient = ambient;
    uniforms_.specular_color = specular_color;
    uniforms_.specular_exponent = exponent;
    if (vp_) vp_->update_light_model(uniforms_);
    if (fp_) fp_->update_uniforms(uniforms_);
}

void Pipeline::set_textures(const Texture* texture, const Texture* environment,
                            const Texture* normal_map) {
    uniforms_.texture = texture;
    uniforms_.environment = environment;
    uniforms_.normal_map = normal_map;
    if (fp_) fp_->update_uniforms(uniforms_);
}

void Pipeline::begin(Primitive primitive) {
    if (!vp_ || !fp_) throw std::logic_error("pipeline: begin before set_programs");
    if (in_primitive_) throw std::logic_error("pipeline: begin inside begin/end");
    in_primitive_ = true;
    primitive_ = primitive;
    held_count_ = 0;
    index_in_primitive_ = 0;
}

void Pipeline::vertex(const glm::vec3& position, const glm::vec3& color, const glm::vec3& normal,
                      const glm::vec2& uv, const glm::vec4& tangent) {
    VertexInput in;
    in.position = position;
    in.color = color;
    in.normal = normal;
    in.uv = uv;
    in.tangent = tangent;
    vertex(in);
}

void Pipeline::vertex(const VertexInput& in) {
    if (!in_primitive_) throw std::logic_error("pipeline: vertex outside begin/end");
    Vertex v;
    vp_->vertex(in, v);
    ++stats_.vertices;
    const std::uint64_t k = index_in_primitive_++;
    // Assembly: which held vertices a new one completes a triangle with.
    // held_ keeps only what later triangles of the primitive still need.
    switch (primitive_) {
        case Primitive::triangles:
            held_[held_count_++] = v;
            if (held_count_ == 3) {
                draw_triangle(held_[0], held_[1], held_[2]);
                held_count_ = 0;
            }
            break;
        case Primitive::triangle_strip:
            if (k >= 2) {
                // Every other triangle swaps its first two corners, so that
                // all keep the strip's winding (OpenGL 2.1 section 2.6.1).
                if (k % 2 == 0) draw_triangle(held_[0], held_[1], v);
                else draw_triangle(held_[1], held_[0], v);
                held_[0] = held_[1];
                held_[1] = v;
            } else {
                held_[k] = v;
            }
            break;
        case Primitive::triangle_fan:
            if (k >= 2) {
                draw_triangle(held_[0], held_[1], v);
                held_[1] = v;
            } else {
                held_[k] = v;
            }
            break;
        case Primitive::quads:
            // Corners 0 1 2 3 as the triangles 0 1 2 and 0 2 3.
            if (k % 4 == 3) {
                draw_triangle(held_[0], held_[1], held_[2]);
                draw_triangle(held_[0], held_[2], v);
            } else {
                held_[k % 4] = v;
            }
            break;
    }
}

void Pipeline::end() {
    if (!in_primitive_) throw std::logic_error("pipeline: end without begin");
    // An incomplete last primitive draws nothing, as in OpenGL.
    in_primitive_ = false;
    held_count_ = 0;
}

namespace {

// The window-space derivatives of perspective-correct attributes at a
// fragment (for texture level of detail). The plane equations of a/w and 1/w
// come from the three clip-space corners (they are the same for any piece of
// the triangle that clipping keeps): with T the 3x3 matrix of the corners'
// (x, y, w) as columns, e = T^-1 (x_ndc, y_ndc, 1) gives the corners'
// unnormalised perspective-correct weights, and
//     a = sum e_i a_i / s,   s = sum e_i,
//     da/dx_ndc = (sum de_i a_i - a ds) / s.
struct DerivativePlanes {
    bool valid = false;
    glm::mat3 inverse{1.0f};  // T^-1
    glm::vec3 sum_row{0.0f};  // s = dot(sum_row, (x_ndc, y_ndc, 1))
};

DerivativePlanes derivative_planes(const Vertex& a, const Vertex& b, const Vertex& c) {
    DerivativePlanes d;
    const glm::mat3 t(glm::vec3(a.position.x, a.position.y, a.position.w),
                      glm::vec3(b.position.x, b.position.y, b.position.w),
                      glm::vec3(c.position.x, c.position.y, c.position.w));
    const float det = glm::determinant(t);
    if (!(std::abs(det) > 1e-30f) || !std::isfinite(det)) return d;
    d.inverse = glm::inverse(t);
    // Row i of T^-1 gives e_i; s is their sum.
    d.sum_row = glm::vec3(d.inverse[0][0] + d.inverse[0][1] + d.inverse[0][2],
                          d.inverse[1][0] + d.inverse[1][1] + d.inverse[1][2],
                          d.inverse[2][0] + d.inverse[2][1] + d.inverse[2][2]);
    d.valid = true;
    return d;
}

}  // namespace

void Pipeline::draw_triangle(const Vertex& a, const Vertex& b, const Vertex& c) {
    ++stats_.triangles;
    FrameBuffer& fb = framebuffer_;
    const FragmentProcessor& fp = *fp_;
    const int n = attribute_count_;
    const bool derivatives = fp.needs_derivatives(uniforms_);
    DerivativePlanes planes;
    if (derivatives) planes = derivative_planes(a, b, c);
    const float half_w = 0.5f * static_cast<float>(fb.width());
    const float half_h = 0.5f * static_cast<float>(fb.height());
    std::uint64_t& counter = stats_.fragments;
    float ddx[max_attributes] = {};
    float ddy[max_attributes] = {};

    detail::rasterize(a, b, c, n, fb.width(), fb.height(), cull_back_faces_,
                      [&](int x, int y, float z, const float* attributes) {
                          Fragment f;
                          f.x = x;
                          f.y = y;
                          f.z = z;
                          f.attributes = attributes;
                          if (derivatives && planes.valid) {
                              const glm::vec3 p((static_cast<float>(x) + 0.5f - half_w) / half_w,
                                                (static_cast<float>(y) + 0.5f - half_h) / half_h,
                                                1.0f);
                              const float s = glm::dot(planes.sum_row, p);
                              const glm::vec3 de_dx = glm::vec3(planes.inverse[0][0],
                                                                planes.inverse[0][1],
                                                                planes.inverse[0][2]);
                              const glm::vec3 de_dy = glm::vec3(planes.inverse[1][0],
                                                                planes.inverse[1][1],
                                                                planes.inverse[1][2]);
                              const float ds_dx = de_dx.x + de_dx.y + de_dx.z;
                              const float ds_dy = de_dy.x + de_dy.y + de_dy.z;
                              const float* av = a.attributes.data();
                              const float* bv = b.attributes.data();
                              const float* cv = c.attributes.data();
                              for (int i = 0; i < n; ++i) {
                                  const float sx = de_dx.x * av[i] + de_dx.y * bv[i] + de_dx.z * cv[i];
                                  const float sy = de_dy.x * av[i] + de_dy.y * bv[i] + de_dy.z * cv[i];
                                  // d/dx_window = d/dx_ndc / half_w.
                                  ddx[i] = (sx - attributes[i] * ds_dx) / (s * half_w);
                                  ddy[i] = (sy - attributes[i] * ds_dy) / (s * half_h);
                              }
                              f.ddx = ddx;
                              f.ddy = ddy;
                          }
                          ++counter;
                          fp.fragment(f, fb);
                      });
}

}  // namespace pipeline
