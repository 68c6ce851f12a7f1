// The CUDA-OpenGL display path (window_interop.h). Given code.
//   InteropPipeline  the PBO registered with CUDA, the texture, one frame's
//                    map / render / unmap / draw, and the read-back; it draws
//                    into whatever context is current
//   GlfwContext      the --window viewer's context (GLX)
//   EglContext       an offscreen context (gfx::HeadlessGl's EGL pbuffer)
#define GLFW_INCLUDE_GLEXT
#include <GLFW/glfw3.h>
#include <cuda_gl_interop.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <string>
#include <type_traits>

#include <gfx/camera.h>
#if JULIA_HEADLESS_INTEROP
#include <gfx/headless.h>
#endif

#include "cuda_check.h"
#include "gpu.h"
#include "scenes.h"
#include "window_interop.h"

namespace julia {
namespace {

using GlLookup = std::function<void*(const char*)>;

// The GL entry points the pipeline calls, resolved through the context's own
// GetProcAddress (GLX or EGL): never a gl* symbol of whichever library the
// linker found first.
struct InteropGl {
    PFNGLGENBUFFERSPROC GenBuffers = nullptr;
    PFNGLDELETEBUFFERSPROC DeleteBuffers = nullptr;
    PFNGLBINDBUFFERPROC BindBuffer = nullptr;
    PFNGLBUFFERDATAPROC BufferData = nullptr;
    decltype(&::glGetString) GetString = nullptr;
    decltype(&::glGenTextures) GenTextures = nullptr;
    decltype(&::glDeleteTextures) DeleteTextures = nullptr;
    decltype(&::glBindTexture) BindTexture = nullptr;
    decltype(&::glTexParameteri) TexParameteri = nullptr;
    decltype(&::glTexImage2D) TexImage2D = nullptr;
    decltype(&::glTexSubImage2D) TexSubImage2D = nullptr;
    decltype(&::glPixelStorei) PixelStorei = nullptr;
    decltype(&::glViewport) Viewport = nullptr;
    decltype(&::glEnable) Enable = nullptr;
    decltype(&::glDisable) Disable = nullptr;
    decltype(&::glBegin) Begin = nullptr;
    decltype(&::glEnd) End = nullptr;
    decltype(&::glTexCoord2f) TexCoord2f = nullptr;
    decltype(&::glVertex2f) Vertex2f = nullptr;
    decltype(&::glFinish) Finish = nullptr;
    decltype(&::glReadPixels) ReadPixels = nullptr;

    // The name of the first entry point the context lacks, or "".
    std::string load(const GlLookup& lookup) {
        std::string missing;
        auto get = [&](auto& member, const char* name) {
            member = reinterpret_cast<std::remove_reference_t<decltype(member)>>(lookup(name));
            if (!member && missing.empty()) missing = name;
        };
        get(GenBuffers, "glGenBuffers");
        get(DeleteBuffers, "glDeleteBuffers");
        get(BindBuffer, "glBindBuffer");
        get(BufferData, "glBufferData");
        get(GetString, "glGetString");
        get(GenTextures, "glGenTextures");
        get(DeleteTextures, "glDeleteTextures");
        get(BindTexture, "glBindTexture");
        get(TexParameteri, "glTexParameteri");
        get(TexImage2D, "glTexImage2D");
        get(TexSubImage2D, "glTexSubImage2D");
        get(PixelStorei, "glPixelStorei");
        get(Viewport, "glViewport");
        get(Enable, "glEnable");
        get(Disable, "glDisable");
        get(Begin, "glBegin");
        get(End, "glEnd");
        get(TexCoord2f, "glTexCoord2f");
        get(Vertex2f, "glVertex2f");
        get(Finish, "glFinish");
        get(ReadPixels, "glReadPixels");
        return missing;
    }
};

// One PBO registered with CUDA and one texture the PBO is copied into, in the
// context current when it is made (which must stay current while it is used).
class InteropPipeline {
  public:
    InteropPipeline(int width, int height, const GlLookup& lookup) : width_(width), height_(height) {
        const std::string missing = gl_.load(lookup);
        if (!missing.empty()) throw InteropUnavailable("the OpenGL context has no " + missing);
        const GLubyte* name = gl_.GetString(GL_RENDERER);
        renderer_ = name ? reinterpret_cast<const char*>(name) : "?";
        gl_.GenBuffers(1, &pbo_);
        gl_.BindBuffer(GL_PIXEL_UNPACK_BUFFER, pbo_);
        gl_.BufferData(GL_PIXEL_UNPACK_BUFFER, static_cast<GLsizeiptr>(width) * height * 4, nullptr, GL_STREAM_DRAW);
        gl_.BindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
        // Registered once; CUDA only writes it (OpenGL reads it when drawing).
        // It fails where the context is not on the CUDA device (Mesa's, say).
        const cudaError_t e = cudaGraphicsGLRegisterBuffer(&resource_, pbo_, cudaGraphicsRegisterFlagsWriteDiscard);
        if (e != cudaSuccess) {
            cudaGetLastError();  // clear it
            release();
            throw InteropUnavailable("CUDA cannot register a buffer of the OpenGL context on " + renderer_ + " (" +
                                     cudaGetErrorString(e) + ")");
        }
        gl_.GenTextures(1, &texture_);
        gl_.BindTexture(GL_TEXTURE_2D, texture_);
        gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        gl_.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    }
    ~InteropPipeline() { release(); }
    InteropPipeline(const InteropPipeline&) = delete;
    InteropPipeline& operator=(const InteropPipeline&) = delete;

    const std::string& renderer() const { return renderer_; }

    // Map, render into the PBO, unmap, copy into the texture, draw it over
    // the fb_width x fb_height framebuffer.
    void draw(GpuRenderer& renderer, const FrameSettings& s, int fb_width, int fb_height) {
        JULIA_CUDA_CHECK(cudaGraphicsMapResources(1, &resource_));
        void* pointer = nullptr;
        std::size_t bytes = 0;
        JULIA_CUDA_CHECK(cudaGraphicsResourceGetMappedPointer(&pointer, &bytes, resource_));
        renderer.render(s, static_cast<std::uint32_t*>(pointer));
        JULIA_CUDA_CHECK(cudaGraphicsUnmapResources(1, &resource_));

        gl_.Viewport(0, 0, fb_width, fb_height);
        gl_.BindBuffer(GL_PIXEL_UNPACK_BUFFER, pbo_);
        gl_.BindTexture(GL_TEXTURE_2D, texture_);
        gl_.PixelStorei(GL_UNPACK_ALIGNMENT, 4);
        gl_.TexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
        gl_.BindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
        gl_.Enable(GL_TEXTURE_2D);
        gl_.Disable(GL_DEPTH_TEST);
        // Row 0 of the image (the top row) at the top: texture t = 0 is the
        // first row in memory, drawn at y = +1.
        gl_.Begin(GL_QUADS);
        gl_.TexCoord2f(0, 1), gl_.Vertex2f(-1, -1);
        gl_.TexCoord2f(1, 1), gl_.Vertex2f(1, -1);
        gl_.TexCoord2f(1, 0), gl_.Vertex2f(1, 1);
        gl_.TexCoord2f(0, 0), gl_.Vertex2f(-1, 1);
        gl_.End();
        gl_.Finish();
    }
    // The buffer just drawn into, top row first.
    gfx::ImageRgba8 read_back(int fb_width, int fb_height) const {
        gfx::ImageRgba8 image(fb_width, fb_height);
        std::vector<gfx::Rgba8> rows(static_cast<std::size_t>(fb_width) * fb_height);
        gl_.PixelStorei(GL_PACK_ALIGNMENT, 1);
        gl_.ReadPixels(0, 0, fb_width, fb_height, GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
        for (int y = 0; y < fb_height; ++y)  // GL's rows start at the bottom
            for (int x = 0; x < fb_width; ++x)
                image.at(x, fb_height - 1 - y) = rows[static_cast<std::size_t>(y) * fb_width + x];
        return image;
    }

  private:
    void release() {
        if (resource_) cudaGraphicsUnregisterResource(resource_);
        if (pbo_) gl_.DeleteBuffers(1, &pbo_);
        if (texture_) gl_.DeleteTextures(1, &texture_);
        resource_ = nullptr;
        pbo_ = texture_ = 0;
    }
    int width_, height_;
    InteropGl gl_;
    std::string renderer_;
    GLuint pbo_ = 0, texture_ = 0;
    cudaGraphicsResource_t resource_ = nullptr;
};

// A context with a framebuffer to draw frames into and show them.
class InteropContext {
  public:
    virtual ~InteropContext() = default;
    virtual GlLookup lookup() const = 0;
    virtual int fb_width() const = 0;
    virtual int fb_height() const = 0;
    virtual void present() {}
};

// GLFW's last complaint, for the message when no window opens (no GLX, no visual).
std::string glfw_error;
void on_glfw_error(int code, const char* description) {
    glfw_error = std::string(description ? description : "?") + " (GLFW error " + std::to_string(code) + ")";
}

class GlfwContext final : public InteropContext {
  public:
    GlfwContext(int width, int height, const std::string& title) {
        glfwSetErrorCallback(on_glfw_error);
        if (!glfwInit()) throw InteropUnavailable("no display (GLFW could not initialise): " + glfw_error);
        glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 2);
        glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 1);
        glfwWindowHint(GLFW_RESIZABLE, GLFW_FALSE);
        window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
        if (!window_) {
            glfwTerminate();
            throw InteropUnavailable("could not open an OpenGL 2.1 window: " + glfw_error);
        }
        glfwMakeContextCurrent(window_);
        glfwSwapInterval(0);
        glfwGetFramebufferSize(window_, &fb_width_, &fb_height_);
    }
    ~GlfwContext() override {
        glfwDestroyWindow(window_);
        glfwTerminate();
    }
    GlfwContext(const GlfwContext&) = delete;
    GlfwContext& operator=(const GlfwContext&) = delete;
    GlLookup lookup() const override {
        return [](const char* name) { return reinterpret_cast<void*>(glfwGetProcAddress(name)); };
    }
    int fb_width() const override { return fb_width_; }
    int fb_height() const override { return fb_height_; }
    void present() override {
        glfwSwapBuffers(window_);
        glfwPollEvents();
    }
    GLFWwindow* handle() const { return window_; }

  private:
    GLFWwindow* window_ = nullptr;
    int fb_width_ = 0, fb_height_ = 0;
};

#if JULIA_HEADLESS_INTEROP
// EGL with the driver's own renderer (not Mesa's llvmpipe, which the
// framework's tests ask for), into a pbuffer of the frame's size.
class EglContext final : public InteropContext {
  public:
    EglContext(int width, int height) : gl_(make(width, height)) {}
    GlLookup lookup() const override {
        return [this](const char* name) { return gl_->proc_address(name); };
    }
    int fb_width() const override { return gl_->width(); }
    int fb_height() const override { return gl_->height(); }

  private:
    static std::unique_ptr<gfx::HeadlessGl> make(int width, int height) {
        gfx::HeadlessOptions options;
        options.backend = gfx::HeadlessBackend::egl;
        options.software = false;
        try {
            return std::make_unique<gfx::HeadlessGl>(width, height, options);
        } catch (const gfx::InputError&) {
            throw;
        } catch (const std::exception& e) {
            throw InteropUnavailable(std::string("no EGL context: ") + e.what());
        }
    }
    std::unique_ptr<gfx::HeadlessGl> gl_;
};
#endif

std::unique_ptr<InteropContext> open_context(InteropSurface surface, int width, int height) {
    if (surface == InteropSurface::window) return std::make_unique<GlfwContext>(width, height, "julia interop test");
#if JULIA_HEADLESS_INTEROP
    return std::make_unique<EglContext>(width, height);
#else
    throw InteropUnavailable("this build has no headless OpenGL (EGL) for the interop path");
#endif
}

gfx::Camera orbit_camera(const gfx::Scene& scene, const gfx::RenderRequest& request) {
    if (request.camera) return *request.camera;
    // The parameters' camera, as frame_settings computes it.
    FrameSettings s = frame_settings(request);
    gfx::Camera cam = scene.camera.value_or(gfx::Camera{});
    cam.eye = {s.view.eye.x, s.view.eye.y, s.view.eye.z};
    cam.target = {0, 0, 0};
    cam.fov_y_degrees = static_cast<float>(2.0 * std::atan(s.view.tan_half_fov) * 180.0 / 3.14159265358979);
    return cam;
}

}  // namespace

bool interop_available() { return true; }

int show_in_interop_window(const gfx::Scene& scene, const gfx::RenderRequest& request) {
    gfx::RenderRequest r = request;
    GlfwContext window(r.width, r.height, "julia (CUDA-OpenGL interop)");
    InteropPipeline pipeline(r.width, r.height, window.lookup());
    GpuRenderer renderer;
    gfx::OrbitController orbit(orbit_camera(scene, r));
    double last_x = 0, last_y = 0;
    bool dragging = false;
    while (!glfwWindowShouldClose(window.handle())) {
        r.camera = orbit.camera();
        pipeline.draw(renderer, frame_settings(r), window.fb_width(), window.fb_height());
        glfwSwapBuffers(window.handle());
        char title[160];
        std::snprintf(title, sizeof title, "julia on the GPU: %dx%d, frame %.2f ms, volume builds %d", r.width, r.height,
                      renderer.render_ms(), renderer.volume_builds());
        glfwSetWindowTitle(window.handle(), title);
        glfwWaitEvents();
        if (glfwGetKey(window.handle(), GLFW_KEY_ESCAPE) == GLFW_PRESS) break;
        double x = 0, y = 0;
        glfwGetCursorPos(window.handle(), &x, &y);
        const bool down = glfwGetMouseButton(window.handle(), GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
        const bool shift = glfwGetKey(window.handle(), GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS;
        if (down && dragging) orbit.drag(static_cast<float>(x - last_x), static_cast<float>(y - last_y), shift);
        dragging = down;
        last_x = x;
        last_y = y;
    }
    return 0;
}

InteropRun run_interop(const gfx::RenderRequest& request, InteropSurface surface, int frames, float yaw_step) {
    gfx::RenderRequest r = request;
    const std::unique_ptr<InteropContext> context = open_context(surface, r.width, r.height);
    InteropPipeline pipeline(r.width, r.height, context->lookup());
    GpuRenderer renderer;
    gfx::Scene none;
    gfx::OrbitController orbit(orbit_camera(none, r));
    InteropRun run;
    run.gl_renderer = pipeline.renderer();
    for (int i = 0; i < frames; ++i) {
        r.camera = orbit.camera();
        run.settings.push_back(frame_settings(r));
        pipeline.draw(renderer, run.settings.back(), context->fb_width(), context->fb_height());
        run.frames.push_back(pipeline.read_back(context->fb_width(), context->fb_height()));
        context->present();
        orbit.drag(yaw_step / gfx::OrbitController::degrees_per_pixel, 0, false);
    }
    run.volume_builds = renderer.volume_builds();
    return run;
}

}  // namespace julia
