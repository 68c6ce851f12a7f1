#include "gl_peer.h"

#include <cstdlib>
#include <ctime>
#include <stdexcept>

namespace gfx::bench {
namespace {

const char* vertex_shader =
    "#version 130\n"
    "in vec3 position;\n"
    "in vec4 colour;\n"
    "uniform vec4 size;\n"
    "smooth out vec4 v_colour;\n"
    "void main() {\n"
    // The inverse of gfx::viewport: window -0.5 is NDC -1.
    "    gl_Position = vec4((position.xy + 0.5) * 2.0 / size.xy - 1.0, position.z, 1.0);\n"
    "    v_colour = colour;\n"
    "}\n";
const char* fragment_shader =
    "#version 130\n"
    "smooth in vec4 v_colour;\n"
    "out vec4 frag;\n"
    "void main() { frag = v_colour; }\n";

GLuint compile(const GlFunctions& gl, GLenum type, const char* source) {
    const GLuint shader = gl.CreateShader(type);
    gl.ShaderSource(shader, 1, &source, nullptr);
    gl.CompileShader(shader);
    GLint ok = 0;
    gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[1024] = {};
        gl.GetShaderInfoLog(shader, sizeof log, nullptr, log);
        throw std::runtime_error(std::string("gl peer: shader does not compile: ") + log);
    }
    return shader;
}

HeadlessGl& one_thread_context(std::unique_ptr<HeadlessGl>& slot, int width, int height) {
    // llvmpipe reads it when its screen is made: before the first context.
    setenv("LP_NUM_THREADS", "1", 1);
    slot = std::make_unique<HeadlessGl>(width, height);
    return *slot;
}

double clock_seconds(clockid_t clock) {
    timespec t{};
    clock_gettime(clock, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

}  // namespace

Stopwatch::Stopwatch()
    : wall0_(clock_seconds(CLOCK_MONOTONIC)), cpu0_(clock_seconds(CLOCK_PROCESS_CPUTIME_ID)) {}

Seconds Stopwatch::elapsed() const {
    return {clock_seconds(CLOCK_MONOTONIC) - wall0_,
            clock_seconds(CLOCK_PROCESS_CPUTIME_ID) - cpu0_};
}

struct GlPeer::Impl {
    std::unique_ptr<HeadlessGl> ctx;
    GLuint program = 0, vs = 0, fs = 0, vao = 0, vbo = 0;
    GLsizei count = 0;
};

GlPeer::GlPeer(int width, int height) : impl_(std::make_unique<Impl>()) {
    HeadlessGl& ctx = one_thread_context(impl_->ctx, width, height);
    const GlFunctions& gl = ctx.gl();
    impl_->vs = compile(gl, GL_VERTEX_SHADER, vertex_shader);
    impl_->fs = compile(gl, GL_FRAGMENT_SHADER, fragment_shader);
    impl_->program = gl.CreateProgram();
    gl.AttachShader(impl_->program, impl_->vs);
    gl.AttachShader(impl_->program, impl_->fs);
    gl.BindAttribLocation(impl_->program, 0, "position");
    gl.BindAttribLocation(impl_->program, 1, "colour");
    gl.LinkProgram(impl_->program);
    GLint linked = 0;
    gl.GetProgramiv(impl_->program, GL_LINK_STATUS, &linked);
    if (!linked) throw std::runtime_error("gl peer: program does not link");
    gl.UseProgram(impl_->program);
    const float size[4] = {static_cast<float>(width), static_cast<float>(height), 0.0f, 0.0f};
    gl.Uniform4fv(gl.GetUniformLocation(impl_->program, "size"), 1, size);
    gl.GenVertexArrays(1, &impl_->vao);
    gl.BindVertexArray(impl_->vao);
    gl.GenBuffers(1, &impl_->vbo);
    gl.Viewport(0, 0, width, height);
    ctx.check_error("gl peer setup");
}

GlPeer::~GlPeer() {
    const GlFunctions& gl = impl_->ctx->gl();
    gl.DeleteBuffers(1, &impl_->vbo);
    gl.DeleteVertexArrays(1, &impl_->vao);
    gl.DeleteProgram(impl_->program);
    gl.DeleteShader(impl_->vs);
    gl.DeleteShader(impl_->fs);
}

std::string GlPeer::describe() const {
    return impl_->ctx->renderer() + " via " + to_string(impl_->ctx->backend()) +
           ", LP_NUM_THREADS=1";
}

void GlPeer::upload(const std::vector<GlVertex>& corners) {
    const GlFunctions& gl = impl_->ctx->gl();
    gl.BindBuffer(GL_ARRAY_BUFFER, impl_->vbo);
    gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(corners.size() * sizeof(GlVertex)),
                  corners.data(), GL_STATIC_DRAW);
    gl.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(GlVertex), nullptr);
    gl.VertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, sizeof(GlVertex),
                           reinterpret_cast<const void*>(3 * sizeof(float)));
    gl.EnableVertexAttribArray(0);
    gl.EnableVertexAttribArray(1);
    impl_->count = static_cast<GLsizei>(corners.size());
    impl_->ctx->check_error("gl peer upload");
}

Seconds GlPeer::draw(const GlState& state) {
    const GlFunctions& gl = impl_->ctx->gl();
    gl.Finish();
    const Stopwatch watch;
    gl.ClearColor(state.clear[0], state.clear[1], state.clear[2], state.clear[3]);
    gl.ClearDepth(1.0);
    gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (state.depth_test) {
        gl.Enable(GL_DEPTH_TEST);
        gl.DepthFunc(GL_LESS);
    } else {
        gl.Disable(GL_DEPTH_TEST);
    }
    if (state.blend) {
        gl.Enable(GL_BLEND);
        gl.BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    } else {
        gl.Disable(GL_BLEND);
    }
    gl.DrawArrays(GL_TRIANGLES, 0, impl_->count);
    gl.Finish();
    const Seconds s = watch.elapsed();
    impl_->ctx->check_error("gl peer draw");
    return s;
}

ImageRgba8 GlPeer::read_back() { return impl_->ctx->read_back(); }

}  // namespace gfx::bench
