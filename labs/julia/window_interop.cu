// The CUDA-OpenGL viewer (window_interop.h). Given code.
#define GLFW_INCLUDE_GLEXT
#include <GLFW/glfw3.h>
#include <cuda_gl_interop.h>

#include <cmath>
#include <cstdio>
#include <string>

#include <gfx/camera.h>
#include <gfx/error.h>

#include "cuda_check.h"
#include "gpu.h"
#include "scenes.h"
#include "window_interop.h"

namespace julia {
namespace {

// The few buffer-object entry points past OpenGL 1.1, looked up at run time.
struct BufferGl {
    PFNGLGENBUFFERSPROC GenBuffers = nullptr;
    PFNGLDELETEBUFFERSPROC DeleteBuffers = nullptr;
    PFNGLBINDBUFFERPROC BindBuffer = nullptr;
    PFNGLBUFFERDATAPROC BufferData = nullptr;
    bool load() {
        GenBuffers = reinterpret_cast<PFNGLGENBUFFERSPROC>(glfwGetProcAddress("glGenBuffers"));
        DeleteBuffers = reinterpret_cast<PFNGLDELETEBUFFERSPROC>(glfwGetProcAddress("glDeleteBuffers"));
        BindBuffer = reinterpret_cast<PFNGLBINDBUFFERPROC>(glfwGetProcAddress("glBindBuffer"));
        BufferData = reinterpret_cast<PFNGLBUFFERDATAPROC>(glfwGetProcAddress("glBufferData"));
        return GenBuffers && DeleteBuffers && BindBuffer && BufferData;
    }
};

// GLFW's last complaint, for the message when no window opens (no GLX, no visual).
std::string glfw_error;
void on_glfw_error(int code, const char* description) {
    glfw_error = std::string(description ? description : "?") + " (GLFW error " + std::to_string(code) + ")";
}

// One window, one PBO registered with CUDA, one texture the PBO is copied into.
class InteropWindow {
  public:
    InteropWindow(int width, int height, const std::string& title) : width_(width), height_(height) {
        glfwSetErrorCallback(on_glfw_error);
        if (!glfwInit()) throw gfx::InputError("--window: no display (GLFW could not initialise): " + glfw_error);
        glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 2);
        glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 1);
        glfwWindowHint(GLFW_RESIZABLE, GLFW_FALSE);
        window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
        if (!window_) {
            glfwTerminate();
            throw gfx::InputError("--window: could not open an OpenGL 2.1 window: " + glfw_error);
        }
        glfwMakeContextCurrent(window_);
        glfwSwapInterval(0);
        if (!gl_.load()) throw gfx::InputError("--window: OpenGL has no pixel buffer objects");
        glfwGetFramebufferSize(window_, &fb_width_, &fb_height_);
        gl_.GenBuffers(1, &pbo_);
        gl_.BindBuffer(GL_PIXEL_UNPACK_BUFFER, pbo_);
        gl_.BufferData(GL_PIXEL_UNPACK_BUFFER, static_cast<GLsizeiptr>(width) * height * 4, nullptr, GL_STREAM_DRAW);
        gl_.BindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
        // Registered once; CUDA only writes it (OpenGL reads it when drawing).
        JULIA_CUDA_CHECK(cudaGraphicsGLRegisterBuffer(&resource_, pbo_, cudaGraphicsRegisterFlagsWriteDiscard));
        glGenTextures(1, &texture_);
        glBindTexture(GL_TEXTURE_2D, texture_);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    }
    ~InteropWindow() {
        if (resource_) cudaGraphicsUnregisterResource(resource_);
        if (pbo_) gl_.DeleteBuffers(1, &pbo_);
        if (texture_) glDeleteTextures(1, &texture_);
        glfwDestroyWindow(window_);
        glfwTerminate();
    }
    InteropWindow(const InteropWindow&) = delete;
    InteropWindow& operator=(const InteropWindow&) = delete;

    // Map, render into the PBO, unmap, copy into the texture, draw.
    void draw(GpuRenderer& renderer, const FrameSettings& s) {
        JULIA_CUDA_CHECK(cudaGraphicsMapResources(1, &resource_));
        void* pointer = nullptr;
        std::size_t bytes = 0;
        JULIA_CUDA_CHECK(cudaGraphicsResourceGetMappedPointer(&pointer, &bytes, resource_));
        renderer.render(s, static_cast<std::uint32_t*>(pointer));
        JULIA_CUDA_CHECK(cudaGraphicsUnmapResources(1, &resource_));

        glViewport(0, 0, fb_width_, fb_height_);
        gl_.BindBuffer(GL_PIXEL_UNPACK_BUFFER, pbo_);
        glBindTexture(GL_TEXTURE_2D, texture_);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
        glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
        gl_.BindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
        glEnable(GL_TEXTURE_2D);
        glDisable(GL_DEPTH_TEST);
        // Row 0 of the image (the top row) at the top of the window: texture
        // t = 0 is the first row in memory, drawn at window y = +1.
        glBegin(GL_QUADS);
        glTexCoord2f(0, 1); glVertex2f(-1, -1);
        glTexCoord2f(1, 1); glVertex2f(1, -1);
        glTexCoord2f(1, 0); glVertex2f(1, 1);
        glTexCoord2f(0, 0); glVertex2f(-1, 1);
        glEnd();
        glFinish();
    }
    gfx::ImageRgba8 read_back() const {
        gfx::ImageRgba8 image(fb_width_, fb_height_);
        std::vector<gfx::Rgba8> rows(static_cast<std::size_t>(fb_width_) * fb_height_);
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        glReadBuffer(GL_BACK);
        glReadPixels(0, 0, fb_width_, fb_height_, GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
        for (int y = 0; y < fb_height_; ++y)  // GL's rows start at the bottom
            for (int x = 0; x < fb_width_; ++x)
                image.at(x, fb_height_ - 1 - y) = rows[static_cast<std::size_t>(y) * fb_width_ + x];
        return image;
    }
    void present() { glfwSwapBuffers(window_); }
    bool should_close() const { return glfwWindowShouldClose(window_) != 0; }
    GLFWwindow* handle() const { return window_; }

  private:
    int width_, height_, fb_width_ = 0, fb_height_ = 0;
    GLFWwindow* window_ = nullptr;
    BufferGl gl_;
    GLuint pbo_ = 0, texture_ = 0;
    cudaGraphicsResource_t resource_ = nullptr;
};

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
    InteropWindow window(r.width, r.height, "julia (CUDA-OpenGL interop)");
    GpuRenderer renderer;
    gfx::OrbitController orbit(orbit_camera(scene, r));
    double last_x = 0, last_y = 0;
    bool dragging = false;
    while (!window.should_close()) {
        r.camera = orbit.camera();
        window.draw(renderer, frame_settings(r));
        window.present();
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

InteropRun run_interop_window(const gfx::RenderRequest& request, int frames, float yaw_step) {
    gfx::RenderRequest r = request;
    InteropWindow window(r.width, r.height, "julia interop test");
    GpuRenderer renderer;
    gfx::Scene none;
    gfx::OrbitController orbit(orbit_camera(none, r));
    InteropRun run;
    for (int i = 0; i < frames; ++i) {
        r.camera = orbit.camera();
        run.settings.push_back(frame_settings(r));
        window.draw(renderer, run.settings.back());
        run.frames.push_back(window.read_back());
        window.present();
        glfwPollEvents();
        orbit.drag(yaw_step / gfx::OrbitController::degrees_per_pixel, 0, false);
    }
    run.volume_builds = renderer.volume_builds();
    return run;
}

}  // namespace julia
