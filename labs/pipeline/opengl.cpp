// Given code of the pipeline lab: OpenGL's picture of a SceneSetup (see
// opengl.h). Every GL call goes through the context's own function table
// (gfx/headless.h explains why).
#include "opengl.h"

#include <cstring>
#include <stdexcept>
#include <vector>

#include <glm/gtc/type_ptr.hpp>

#include <gfx/error.h>
#include <gfx/headless.h>

namespace pipeline {

namespace {

const char* const phong_vertex_source = R"glsl(#version 130
in vec3 a_position;
in vec3 a_color;
in vec3 a_normal;
uniform mat4 u_modelview;
uniform mat4 u_projection;
out vec3 v_color;
out vec3 v_normal;
out vec3 v_position;
void main() {
    vec4 p = u_modelview * vec4(a_position, 1.0);
    v_position = p.xyz;
    v_normal = mat3(u_modelview) * a_normal;  // rotations only: its own inverse transpose
    v_color = a_color;
    gl_Position = u_projection * p;
}
)glsl";

// PhongShadedFP and blinn_phong, line for line.
const char* const phong_fragment_source = R"glsl(#version 130
uniform int u_light_count;
uniform vec3 u_light_position[8];
uniform vec3 u_light_color[8];
uniform vec3 u_ambient;
uniform vec3 u_specular;
uniform float u_exponent;
in vec3 v_color;
in vec3 v_normal;
in vec3 v_position;
vec3 unit_or_zero(vec3 v) {
    float len2 = dot(v, v);
    return len2 > 0.0 ? v / sqrt(len2) : vec3(0.0);
}
void main() {
    vec3 kd = v_color;
    vec3 color = kd * u_ambient;
    vec3 n = unit_or_zero(v_normal);
    if (n != vec3(0.0)) {
        vec3 v = unit_or_zero(-v_position);
        for (int i = 0; i < u_light_count; ++i) {
            vec3 l = unit_or_zero(u_light_position[i] - v_position);
            float n_dot_l = dot(n, l);
            if (n_dot_l > 0.0) {
                color += kd * u_light_color[i] * n_dot_l;
                vec3 h = unit_or_zero(l + v);
                color += u_specular * pow(max(dot(n, h), 0.0), u_exponent);
            }
        }
    }
    gl_FragColor = vec4(color, 1.0);
}
)glsl";

constexpr int max_gl_lights = 8;

}  // namespace

const char* phong_glsl_fragment_shader() { return phong_fragment_source; }

bool opengl_supports(const std::string& shading, std::string* why) {
    if (shading == "trivial" || shading == "zbuffer" || shading == "smooth" ||
        shading == "textured" || shading == "phong")
        return true;
    if (why)
        *why = "shading=" + shading +
               ": OpenGL is drawn here only for trivial, zbuffer, smooth, textured (fixed function) "
               "and phong (GLSL)";
    return false;
}

struct OpenGlRenderer::Impl {
    SceneSetup setup;
    int width;
    int height;
    gfx::HeadlessGl gl;
    const gfx::GlFunctions& f;
    void (*color_material)(GLenum, GLenum) = nullptr;
    void (*light_model_f)(GLenum, GLfloat) = nullptr;
    std::vector<GLuint> textures;
    // GLSL path (phong): one vertex array and buffer per item.
    GLuint program = 0;
    std::vector<GLuint> vaos;
    std::vector<GLuint> buffers;
    std::vector<GLsizei> counts;

    Impl(const SceneSetup& s, int w, int h)
        : setup(s), width(w), height(h), gl(w, h), f(gl.gl()) {
        std::string why;
        if (!opengl_supports(s.shading.name, &why)) throw gfx::InputError(why);
        if (s.lights.size() > max_gl_lights) throw gfx::InputError("OpenGL: at most 8 lights");
        color_material = reinterpret_cast<void (*)(GLenum, GLenum)>(gl.proc_address("glColorMaterial"));
        light_model_f = reinterpret_cast<void (*)(GLenum, GLfloat)>(gl.proc_address("glLightModelf"));
        upload_textures();
        if (s.shading.name == "phong") build_phong();
        gl.check_error("pipeline OpenGL setup");
    }

    ~Impl() {
        if (!textures.empty()) f.DeleteTextures(static_cast<GLsizei>(textures.size()), textures.data());
        if (program) f.DeleteProgram(program);
        if (!vaos.empty()) f.DeleteVertexArrays(static_cast<GLsizei>(vaos.size()), vaos.data());
        if (!buffers.empty()) f.DeleteBuffers(static_cast<GLsizei>(buffers.size()), buffers.data());
    }

    void upload_textures() {
        if (!setup.shading.textured) return;
        for (const gfx::ImageRgba8& img : setup.textures) {
            GLuint id = 0;
            f.GenTextures(1, &id);
            f.BindTexture(GL_TEXTURE_2D, id);
            // GL's first row is t = 0, the bottom: upload the image flipped.
            std::vector<gfx::Rgba8> rows(img.pixels().size());
            for (int row = 0; row < img.height(); ++row)
                std::memcpy(&rows[static_cast<std::size_t>(row) * img.width()],
                            &img.pixels()[static_cast<std::size_t>(img.height() - 1 - row) * img.width()],
                            sizeof(gfx::Rgba8) * static_cast<std::size_t>(img.width()));
            f.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
            f.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, img.width(), img.height(), 0, GL_RGBA,
                         GL_UNSIGNED_BYTE, rows.data());
            const GLint filter = setup.filter == Texture::Filter::nearest ? GL_NEAREST : GL_LINEAR;
            if (setup.filter == Texture::Filter::trilinear)
                throw gfx::InputError("OpenGL: the comparison draws nearest and bilinear only");
            f.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
            f.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
            f.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
            f.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
            textures.push_back(id);
        }
    }

    // Throws with the info log when a shader's or program's status is false.
    template <class GetIv, class GetLog>
    void check_status(GLuint id, GLenum status, GetIv get_iv, GetLog get_log, const char* what) {
        GLint ok = 0;
        get_iv(id, status, &ok);
        if (ok) return;
        char log[2048] = {};
        get_log(id, sizeof log, nullptr, log);
        throw std::runtime_error(std::string("pipeline OpenGL: ") + what + ": " + log);
    }

    GLuint compile(GLenum type, const char* source) {
        const GLuint sh = f.CreateShader(type);
        f.ShaderSource(sh, 1, &source, nullptr);
        f.CompileShader(sh);
        check_status(sh, GL_COMPILE_STATUS, f.GetShaderiv, f.GetShaderInfoLog, "shader does not compile");
        return sh;
    }

    void build_phong() {
        const GLuint vs = compile(GL_VERTEX_SHADER, phong_vertex_source);
        const GLuint fs = compile(GL_FRAGMENT_SHADER, phong_fragment_source);
        program = f.CreateProgram();
        f.AttachShader(program, vs);
        f.AttachShader(program, fs);
        f.BindAttribLocation(program, 0, "a_position");
        f.BindAttribLocation(program, 1, "a_color");
        f.BindAttribLocation(program, 2, "a_normal");
        f.LinkProgram(program);
        f.DeleteShader(vs);
        f.DeleteShader(fs);
        check_status(program, GL_LINK_STATUS, f.GetProgramiv, f.GetProgramInfoLog, "program does not link");
        // Static buffers: position, colour, normal per index (unindexed, as
        // the software pipeline runs the vertex program per index too).
        for (const DrawItem& item : setup.items) {
            const gfx::Mesh& m = item.mesh;
            std::vector<float> data;
            data.reserve(m.indices.size() * 9);
            for (std::uint32_t i : m.indices) {
                const glm::vec3 c = m.has_colors() ? glm::vec3(m.colors[i]) : glm::vec3(1.0f);
                const glm::vec3 n = m.has_normals() ? m.normals[i] : glm::vec3(0, 0, 1);
                const glm::vec3& p = m.positions[i];
                data.insert(data.end(), {p.x, p.y, p.z, c.x, c.y, c.z, n.x, n.y, n.z});
            }
            GLuint vao = 0, vbo = 0;
            f.GenVertexArrays(1, &vao);
            f.BindVertexArray(vao);
            f.GenBuffers(1, &vbo);
            f.BindBuffer(GL_ARRAY_BUFFER, vbo);
            f.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(float)),
                         data.data(), GL_STATIC_DRAW);
            for (GLuint a = 0; a < 3; ++a) {
                f.EnableVertexAttribArray(a);
                f.VertexAttribPointer(a, 3, GL_FLOAT, GL_FALSE, 9 * sizeof(float),
                                      reinterpret_cast<const void*>(static_cast<std::uintptr_t>(3 * a * sizeof(float))));
            }
            f.BindVertexArray(0);
            vaos.push_back(vao);
            buffers.push_back(vbo);
            counts.push_back(static_cast<GLsizei>(m.indices.size()));
        }
    }

    void common_state() {
        f.Viewport(0, 0, width, height);
        f.ClearColor(setup.background.x, setup.background.y, setup.background.z, 1.0f);
        f.ClearDepth(1.0);
        f.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        f.Enable(GL_DEPTH_TEST);
        f.DepthFunc(GL_LESS);
        if (setup.cull_back_faces) {
            f.Enable(GL_CULL_FACE);
            f.CullFace(GL_BACK);
            f.FrontFace(GL_CCW);
        } else {
            f.Disable(GL_CULL_FACE);
        }
    }

    void draw_fixed() {
        const float aspect = static_cast<float>(width) / static_cast<float>(height);
        const glm::mat4 projection = setup.camera.projection(aspect);
        const glm::mat4 view = setup.camera.view();
        f.MatrixMode(GL_PROJECTION);
        f.LoadMatrixf(glm::value_ptr(projection));
        f.MatrixMode(GL_MODELVIEW);
        f.LoadIdentity();
        const bool lit = setup.shading.name == "smooth" || setup.shading.name == "textured";
        f.ShadeModel(GL_SMOOTH);
        if (lit) {
            f.Enable(GL_LIGHTING);
            f.Enable(GL_NORMALIZE);
            const float zero[4] = {0, 0, 0, 1};
            const float white[4] = {1, 1, 1, 1};
            const float ambient[4] = {setup.ambient.x, setup.ambient.y, setup.ambient.z, 1};
            f.LightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
            if (light_model_f) light_model_f(GL_LIGHT_MODEL_LOCAL_VIEWER, 1.0f);
            // Light positions with the identity modelview: they are in eye space.
            for (int i = 0; i < max_gl_lights; ++i) {
                const GLenum id = static_cast<GLenum>(GL_LIGHT0 + i);
                if (i >= static_cast<int>(setup.lights.size())) {
                    f.Disable(id);
                    continue;
                }
                const Light& l = setup.lights[static_cast<std::size_t>(i)];
                const float pos[4] = {l.position.x, l.position.y, l.position.z, 1};
                const float diffuse[4] = {l.color.x, l.color.y, l.color.z, 1};
                f.Lightfv(id, GL_POSITION, pos);
                f.Lightfv(id, GL_DIFFUSE, diffuse);
                f.Lightfv(id, GL_SPECULAR, white);
                f.Lightfv(id, GL_AMBIENT, zero);
                f.Enable(id);
            }
            const float ks[4] = {setup.specular_color.x, setup.specular_color.y, setup.specular_color.z, 1};
            f.Materialfv(GL_FRONT_AND_BACK, GL_SPECULAR, ks);
            f.Materialfv(GL_FRONT_AND_BACK, GL_EMISSION, zero);
            f.Materialf(GL_FRONT_AND_BACK, GL_SHININESS, setup.specular_exponent);
            if (color_material) color_material(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
            f.Enable(GL_COLOR_MATERIAL);
        } else {
            f.Disable(GL_LIGHTING);
        }
        if (setup.shading.name == "zbuffer" || lit) f.Enable(GL_DEPTH_TEST);
        else f.Disable(GL_DEPTH_TEST);
        for (const DrawItem& item : setup.items) {
            f.LoadMatrixf(glm::value_ptr(view * item.model));
            const bool textured = setup.shading.textured && item.texture >= 0;
            if (textured) {
                f.Enable(GL_TEXTURE_2D);
                f.BindTexture(GL_TEXTURE_2D, textures[static_cast<std::size_t>(item.texture)]);
                f.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
            } else {
                f.Disable(GL_TEXTURE_2D);
            }
            const gfx::Mesh& m = item.mesh;
            f.Begin(GL_TRIANGLES);
            for (std::uint32_t i : m.indices) {
                const glm::vec3 c = m.has_colors() ? glm::vec3(m.colors[i]) : glm::vec3(1.0f);
                const glm::vec3 n = m.has_normals() ? m.normals[i] : glm::vec3(0, 0, 1);
                const glm::vec2 uv = m.has_uvs() ? m.uvs[i] : glm::vec2(0.0f);
                f.Color4f(c.x, c.y, c.z, 1.0f);
                f.Normal3f(n.x, n.y, n.z);
                f.TexCoord2f(uv.x, uv.y);
                f.Vertex3f(m.positions[i].x, m.positions[i].y, m.positions[i].z);
            }
            f.End();
        }
    }

    void draw_phong() {
        const float aspect = static_cast<float>(width) / static_cast<float>(height);
        const glm::mat4 projection = setup.camera.projection(aspect);
        const glm::mat4 view = setup.camera.view();
        f.UseProgram(program);
        auto loc = [&](const char* name) { return f.GetUniformLocation(program, name); };
        f.UniformMatrix4fv(loc("u_projection"), 1, GL_FALSE, glm::value_ptr(projection));
        const int n = static_cast<int>(setup.lights.size());
        f.Uniform1i(loc("u_light_count"), n);
        std::vector<float> pos, col;
        for (const Light& l : setup.lights) {
            pos.insert(pos.end(), {l.position.x, l.position.y, l.position.z});
            col.insert(col.end(), {l.color.x, l.color.y, l.color.z});
        }
        if (n > 0) {
            f.Uniform3fv(loc("u_light_position"), n, pos.data());
            f.Uniform3fv(loc("u_light_color"), n, col.data());
        }
        f.Uniform3fv(loc("u_ambient"), 1, glm::value_ptr(setup.ambient));
        f.Uniform3fv(loc("u_specular"), 1, glm::value_ptr(setup.specular_color));
        f.Uniform1f(loc("u_exponent"), setup.specular_exponent);
        const GLint modelview = loc("u_modelview");
        for (std::size_t k = 0; k < setup.items.size(); ++k) {
            f.UniformMatrix4fv(modelview, 1, GL_FALSE, glm::value_ptr(view * setup.items[k].model));
            f.BindVertexArray(vaos[k]);
            f.DrawArrays(GL_TRIANGLES, 0, counts[k]);
        }
        f.BindVertexArray(0);
        f.UseProgram(0);
    }

    void draw() {
        gl.make_current();
        common_state();
        if (setup.shading.name == "phong") draw_phong();
        else draw_fixed();
        gl.check_error("pipeline OpenGL draw");
    }
};

OpenGlRenderer::OpenGlRenderer(const SceneSetup& setup, int width, int height)
    : impl_(std::make_unique<Impl>(setup, width, height)) {}
OpenGlRenderer::~OpenGlRenderer() = default;
void OpenGlRenderer::draw() { impl_->draw(); }
void OpenGlRenderer::finish() { impl_->f.Finish(); }
gfx::ImageRgba8 OpenGlRenderer::read_back() { return impl_->gl.read_back(); }
std::string OpenGlRenderer::renderer() const { return impl_->gl.renderer(); }

gfx::ImageRgba8 render_opengl(const SceneSetup& setup, int width, int height) {
    try {
        OpenGlRenderer r(setup, width, height);
        r.draw();
        return r.read_back();
    } catch (const gfx::InputError&) {
        throw;
    } catch (const std::runtime_error& e) {
        // No context here (no OSMesa, no EGL device): one message, exit 2.
        throw gfx::InputError(std::string("OpenGL: ") + e.what());
    }
}

}  // namespace pipeline
