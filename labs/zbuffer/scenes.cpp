#include "scenes.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat4x4.hpp>

#include <gfx/error.h>
#include <gfx/random.h>

namespace zbuffer {
namespace {

// Window x of a fraction f of the image width: f = 0 is the left edge of the
// leftmost pixel (-0.5), f = 1 the right edge of the rightmost.
double fx(double f, int width) { return f * width - 0.5; }
double fy(double f, int height) { return f * height - 0.5; }

Vertex vertex(double x, double y, double depth, const glm::vec4& color) {
    Vertex v;
    v.x = x;
    v.y = y;
    v.attr.depth = static_cast<float>(depth);  // the lab's depth type: rounded once, here
    v.attr.color = color;
    return v;
}

Triangle triangle(const Vertex& a, const Vertex& b, const Vertex& c) { return {{a, b, c}}; }

Triangle flat(double x0, double y0, double x1, double y1, double x2, double y2, double depth,
              const glm::vec4& color) {
    return triangle(vertex(x0, y0, depth, color), vertex(x1, y1, depth, color),
                    vertex(x2, y2, depth, color));
}

// An axis-aligned rectangle of window space as two triangles sharing a
// diagonal (the tie rule covers each pixel once).
void add_rectangle(std::vector<Triangle>& out, double x0, double y0, double x1, double y1,
                   double depth, const glm::vec4& color) {
    out.push_back(flat(x0, y0, x1, y0, x1, y1, depth, color));
    out.push_back(flat(x0, y0, x1, y1, x0, y1, depth, color));
}

const glm::vec4 ramp_background{0.0f, 0.0f, 0.25f, 1.0f};

glm::vec4 grey(float g) { return {g, g, g, 1.0f}; }

bool reverse_param(const gfx::Params& params) {
    std::string order = params.get_string("order", "forward");
    if (order == "forward") return false;
    if (order == "reverse") return true;
    throw gfx::InputError("--param order=" + order + ": expected forward or reverse");
}

template <class T>
std::vector<T> reversed(std::vector<T> v, bool reverse) {
    if (reverse) std::reverse(v.begin(), v.end());
    return v;
}

}  // namespace

// ---- 3D ----------------------------------------------------------------------

std::vector<Triangle> project(const std::vector<Face>& faces, const gfx::Camera& camera,
                              int width, int height) {
    const double aspect = static_cast<double>(width) / static_cast<double>(height);
    // In double: the float matrices are exact inputs, the products are not.
    const glm::dmat4 to_clip = glm::dmat4(camera.projection(static_cast<float>(aspect))) *
                               glm::dmat4(camera.view());
    const glm::dmat4 to_window = glm::dmat4(gfx::viewport(width, height));
    std::vector<Triangle> out;
    out.reserve(faces.size());
    for (const Face& face : faces) {
        Triangle tri;
        bool keep = true;
        for (int i = 0; i < 3; ++i) {
            const glm::dvec4 clip = to_clip * glm::dvec4(glm::dvec3(face.p[i]), 1.0);
            // Behind the eye (w <= 0) or nearer than the near plane (z < -w):
            // the triangle would need clipping, which this lab leaves out.
            if (!(clip.w > 0.0) || clip.z < -clip.w) {
                keep = false;
                break;
            }
            const glm::dvec3 ndc = glm::dvec3(clip) / clip.w;
            const glm::dvec4 win = to_window * glm::dvec4(ndc, 1.0);
            tri.v[i] = vertex(win.x, win.y, ndc_to_depth(ndc.z), face.color[i]);
        }
        if (keep) out.push_back(tri);
    }
    return out;
}

std::vector<Face> mesh_faces(const gfx::Mesh& mesh, const glm::vec4& color) {
    if (std::string problem = gfx::mesh_problem(mesh); !problem.empty())
        throw gfx::InputError("mesh: " + problem);
    std::vector<Face> faces;
    faces.reserve(mesh.triangle_count());
    for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
        Face f;
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t i = mesh.indices[3 * t + static_cast<std::size_t>(k)];
            f.p[k] = mesh.positions[i];
            f.color[k] = mesh.has_colors() ? mesh.colors[i] : color;
        }
        faces.push_back(f);
    }
    return faces;
}

std::vector<Face> cube_faces(bool reverse) {
    // Faces in gfx::CubeFace order, two triangles each, counter-clockwise from outside.
    return reversed(mesh_faces(gfx::make_cube(2.0f, cube_face_colors)), reverse);
}

std::vector<std::string> cube_views() {
    return {"front", "right", "top", "back", "left", "bottom", "corner", "opposite", "low"};
}

gfx::Camera cube_camera(const std::string& view) {
    gfx::Camera cam;
    cam.target = {0.0f, 0.0f, 0.0f};
    cam.up = {0.0f, 1.0f, 0.0f};
    cam.fov_y_degrees = 45.0f;
    cam.near_plane = 0.5f;
    cam.far_plane = 20.0f;
    const float d = 4.5f;
    if (view == "front") cam.eye = {0.0f, 0.0f, d};
    else if (view == "back") cam.eye = {0.0f, 0.0f, -d};
    else if (view == "right") cam.eye = {d, 0.0f, 0.0f};
    else if (view == "left") cam.eye = {-d, 0.0f, 0.0f};
    else if (view == "top") cam.eye = {0.0f, d, 0.0f}, cam.up = {0.0f, 0.0f, -1.0f};
    else if (view == "bottom") cam.eye = {0.0f, -d, 0.0f}, cam.up = {0.0f, 0.0f, 1.0f};
    else if (view == "corner") cam.eye = {3.0f, 2.4f, 3.6f};
    else if (view == "opposite") cam.eye = {-3.0f, -2.4f, -3.6f};
    else if (view == "low") cam.eye = {-2.2f, -1.5f, 4.2f};
    else {
        std::string names;
        for (const std::string& v : cube_views()) names += (names.empty() ? "" : ", ") + v;
        throw gfx::InputError("--param view=" + view + ": expected one of " + names);
    }
    return cam;
}

// ---- window-space geometry -----------------------------------------------------

namespace {
struct Frame2 {
    double cx, cy, m;
};
Frame2 centre_frame(int width, int height) {
    // The image centre is (w - 1) / 2: between pixel centres for even sizes.
    return {0.5 * (width - 1), 0.5 * (height - 1), 0.42 * std::min(width, height)};
}
}  // namespace

double interpenetrating_depth_a(double x, double, int width, int height) {
    const Frame2 f = centre_frame(width, height);
    return -0.5 - 0.35 * (x - f.cx) / f.m;
}

double interpenetrating_depth_b(double x, double y, int width, int height, bool slant) {
    const Frame2 f = centre_frame(width, height);
    // Slanted: the planes meet on x + y = cx + cy - 0.5, which no pixel
    // centre of an even-sized image lies on, so there are no ties.
    if (slant) return -0.5 + 0.35 * (y - f.cy + 0.5) / f.m;
    return -0.5 + 0.35 * (x - f.cx) / f.m;
}

std::vector<Triangle> interpenetrating_triangles(int width, int height, bool slant) {
    const Frame2 f = centre_frame(width, height);
    const glm::vec4 red{0.9f, 0.15f, 0.1f, 1.0f};
    const glm::vec4 blue{0.1f, 0.35f, 0.9f, 1.0f};
    // Shaded by depth (darker farther), so that one sees which part is in front.
    auto shade = [](const glm::vec4& c, double depth) {
        const float k = static_cast<float>(std::min(1.0, 1.2 + depth));
        return glm::vec4(k * glm::vec3(c), 1.0f);
    };
    auto a = [&](double x, double y) {
        const double d = interpenetrating_depth_a(x, y, width, height);
        return vertex(x, y, d, shade(red, d));
    };
    auto b = [&](double x, double y) {
        const double d = interpenetrating_depth_b(x, y, width, height, slant);
        return vertex(x, y, d, shade(blue, d));
    };
    // A points right, B points left; they overlap in the middle.
    return {triangle(a(f.cx - f.m, f.cy - f.m), a(f.cx + f.m, f.cy), a(f.cx - f.m, f.cy + f.m)),
            triangle(b(f.cx + f.m, f.cy - f.m), b(f.cx + f.m, f.cy + f.m), b(f.cx - f.m, f.cy))};
}

namespace {
constexpr std::uint32_t soup_palette_size = 8;
const glm::vec4 soup_palette[soup_palette_size] = {
    {0.9f, 0.2f, 0.2f, 1.0f}, {0.2f, 0.7f, 0.3f, 1.0f}, {0.2f, 0.4f, 0.9f, 1.0f},
    {0.95f, 0.8f, 0.2f, 1.0f}, {0.6f, 0.3f, 0.8f, 1.0f}, {0.2f, 0.8f, 0.8f, 1.0f},
    {0.95f, 0.5f, 0.1f, 1.0f}, {0.9f, 0.9f, 0.9f, 1.0f},
};
}  // namespace

std::vector<Triangle> soup_triangles(int width, int height, int count, std::uint64_t seed,
                                     double max_size) {
    gfx::Pcg32 rng(seed);
    std::vector<Triangle> out;
    out.reserve(static_cast<std::size_t>(std::max(count, 0)));
    const float s_max = static_cast<float>(std::max(max_size, 1.0));
    for (int i = 0; i < count; ++i) {
        const double cx = rng.uniform(-s_max, static_cast<float>(width) + s_max);
        const double cy = rng.uniform(-s_max, static_cast<float>(height) + s_max);
        const float s = rng.uniform(1.0f, s_max);
        const float depth = rng.uniform(-0.95f, -0.05f);
        Triangle tri;
        for (Vertex& v : tri.v) {
            v.x = cx + rng.uniform(-s, s);
            v.y = cy + rng.uniform(-s, s);
            // Tilted: neighbours interpenetrate, so the test works per pixel.
            v.attr.depth = depth + rng.uniform(-0.04f, 0.04f);
        }
        // Flat colours from a small palette: the image stays readable (and its
        // PNG small) while neighbouring triangles still differ.
        const glm::vec4 color = soup_palette[rng.below(soup_palette_size)];
        for (Vertex& v : tri.v) v.attr.color = color;
        out.push_back(tri);
    }
    return out;
}

std::vector<double> precision_bases() {
    // Exact floats, from the back to the front.
    return {-0.875, -0.625, -0.375, -0.3125, -0.1875, -0.09375, -0.01171875, -0.0009765625};
}

// ---- renders -------------------------------------------------------------------

gfx::ImageRgba8 render_depth_ramp(int width, int height, const std::string& shape) {
    std::vector<Triangle> tris;
    const glm::vec4 white{1.0f, 1.0f, 1.0f, 1.0f};
    if (shape == "triangle") {
        tris.push_back(triangle(vertex(fx(0.08, width), fy(0.1, height), -1.0, white),
                                vertex(fx(0.92, width), fy(0.3, height), -0.5, white),
                                vertex(fx(0.35, width), fy(0.92, height), 0.0, white)));
    } else if (shape == "quad") {
        // The whole image, depth the plane -1 + (x + 0.5) / 2w + (y + 0.5) / 2h.
        auto plane = [&](double x, double y) {
            return -1.0 + 0.5 * (x + 0.5) / width + 0.5 * (y + 0.5) / height;
        };
        const double x0 = -0.5, y0 = -0.5, x1 = width - 0.5, y1 = height - 0.5;
        auto v = [&](double x, double y) { return vertex(x, y, plane(x, y), white); };
        tris.push_back(triangle(v(x0, y0), v(x1, y0), v(x1, y1)));
        tris.push_back(triangle(v(x0, y0), v(x1, y1), v(x0, y1)));
    } else if (shape == "huge") {
        // Corners 1e7 away; on screen the depth is -1 + (y + 1e7) / 4e7, about -0.75.
        tris.push_back(triangle(vertex(-1e7, -1e7, -1.0, white), vertex(3e7, -1e7, -1.0, white),
                                vertex(-1e7, 3e7, 0.0, white)));
    } else {
        throw gfx::InputError("--param shape=" + shape + ": expected triangle, quad or huge");
    }
    gfx::ImageRgba8 img(width, height, gfx::to_rgba8(ramp_background));
    for (const Triangle& tri : tris) {
        rasterize(tri, width, height, [&](int x, int y, const Attributes& f) {
            img.at(x, gfx::window_y_to_row(y, height)) = gfx::to_rgba8(grey(f.depth + 1.0f));
        });
    }
    return img;
}

gfx::ImageRgba8 render_cleared(int width, int height) {
    DepthBuffer depth(width, height);
    clear_depth(depth);
    gfx::ImageRgba8 img(width, height);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const float d = depth.at(x, y);
            const glm::vec4 c = d == far_depth ? glm::vec4(0.0f, 1.0f, 0.0f, 1.0f)
                                : std::isnan(d) ? glm::vec4(1.0f, 0.0f, 0.0f, 1.0f)
                                                : grey(d + 1.0f);
            img.at(x, gfx::window_y_to_row(y, height)) = gfx::to_rgba8(c);
        }
    return img;
}

gfx::ImageRgba8 render_rectangles(int width, int height, bool reverse, bool with_nan) {
    struct Rect {
        double x0, y0, x1, y1;  // fractions of the image
        float depth;
        glm::vec4 color;
    };
    std::vector<Rect> rects = {
        {0.10, 0.10, 0.60, 0.60, -0.50f, {1.0f, 0.0f, 0.0f, 1.0f}},   // red
        {0.40, 0.30, 0.90, 0.80, -0.25f, {0.0f, 0.8f, 0.0f, 1.0f}},   // green, nearer
        {0.20, 0.45, 0.80, 0.95, -0.75f, {0.0f, 0.3f, 1.0f, 1.0f}},   // blue, farther
        {0.05, 0.05, 0.35, 0.35, -0.50f, {1.0f, 0.9f, 0.0f, 1.0f}},   // yellow, red's depth
        {0.00, 0.00, 1.00, 1.00, -1.00f, {1.0f, 1.0f, 1.0f, 1.0f}},   // white, on the far plane
    };
    if (with_nan)
        rects.push_back({0.0, 0.0, 1.0, 1.0, std::numeric_limits<float>::quiet_NaN(),
                         {1.0f, 0.0f, 1.0f, 1.0f}});  // magenta, NaN depth
    rects = reversed(rects, reverse);
    Framebuffer fb(width, height);
    // Given here, so that these cases need only your depth test.
    std::fill(fb.depth.values().begin(), fb.depth.values().end(), far_depth);
    for (const Rect& r : rects) {
        const int x0 = static_cast<int>(std::lround(r.x0 * width));
        const int x1 = static_cast<int>(std::lround(r.x1 * width));
        const int y0 = static_cast<int>(std::lround(r.y0 * height));
        const int y1 = static_cast<int>(std::lround(r.y1 * height));
        Attributes f;
        f.depth = r.depth;
        f.color = r.color;
        for (int y = y0; y < y1; ++y)
            for (int x = x0; x < x1; ++x) write_fragment(fb, x, y, f);
    }
    return fb.color;
}

gfx::ImageRgba8 render_triangles(int width, int height, const std::vector<Triangle>& tris) {
    Framebuffer fb(width, height);
    clear_depth(fb.depth);
    draw(fb, tris);
    return fb.color;
}

gfx::ImageRgba8 render_cube(int width, int height, const gfx::Camera& camera, bool reverse) {
    return render_triangles(width, height, project(cube_faces(reverse), camera, width, height));
}

gfx::ImageRgba8 render_interpenetrating(int width, int height, bool slant, bool reverse) {
    return render_triangles(width, height,
                            reversed(interpenetrating_triangles(width, height, slant), reverse));
}

gfx::ImageRgba8 render_coplanar(int width, int height, const std::string& mode, bool reverse) {
    const glm::vec4 orange{1.0f, 0.55f, 0.0f, 1.0f};
    const glm::vec4 teal{0.0f, 0.5f, 0.55f, 1.0f};
    std::vector<Triangle> tris;
    if (mode == "same") {
        // One tilted triangle drawn twice: bit-identical depths everywhere.
        for (const glm::vec4& c : {orange, teal})
            tris.push_back(triangle(vertex(fx(0.1, width), fy(0.1, height), -0.2, c),
                                    vertex(fx(0.9, width), fy(0.3, height), -0.7, c),
                                    vertex(fx(0.4, width), fy(0.9, height), -0.9, c)));
    } else if (mode == "flat") {
        // Two different triangles in one constant-depth plane.
        tris.push_back(flat(fx(0.1, width), fy(0.1, height), fx(0.8, width), fy(0.2, height),
                            fx(0.3, width), fy(0.8, height), -0.5, orange));
        tris.push_back(flat(fx(0.9, width), fy(0.9, height), fx(0.2, width), fy(0.7, height),
                            fx(0.7, width), fy(0.15, height), -0.5, teal));
    } else if (mode == "nearly") {
        // Two different triangles on one tilted plane, the second 1e-4 nearer:
        // far more than the float rounding of the depth (about 6e-8 here).
        auto plane = [&](double x, double y) {
            return -0.5 + 0.3 * (x - 0.5 * width) / width - 0.2 * (y - 0.5 * height) / height;
        };
        auto v = [&](double x, double y, double offset, const glm::vec4& c) {
            return vertex(x, y, plane(x, y) + offset, c);
        };
        tris.push_back(triangle(v(fx(0.1, width), fy(0.1, height), 0.0, orange),
                                v(fx(0.8, width), fy(0.2, height), 0.0, orange),
                                v(fx(0.3, width), fy(0.8, height), 0.0, orange)));
        tris.push_back(triangle(v(fx(0.9, width), fy(0.9, height), 1e-4, teal),
                                v(fx(0.2, width), fy(0.7, height), 1e-4, teal),
                                v(fx(0.7, width), fy(0.15, height), 1e-4, teal)));
    } else {
        throw gfx::InputError("--param mode=" + mode + ": expected same, flat or nearly");
    }
    return render_triangles(width, height, reversed(tris, reverse));
}

gfx::ImageRgba8 render_precision(int width, int height, double delta) {
    if (!std::isfinite(delta))
        throw gfx::InputError("--param delta: must be a finite number");
    const glm::vec4 red{1.0f, 0.0f, 0.0f, 1.0f};
    const glm::vec4 green{0.0f, 1.0f, 0.0f, 1.0f};
    const std::vector<double> bases = precision_bases();
    const int n = static_cast<int>(bases.size());
    std::vector<Triangle> tris;
    for (int k = 0; k < n; ++k) {
        // One background pixel between bands, so that they read apart.
        const double x0 = fx(static_cast<double>(k) / n, width) + 1.0;
        const double x1 = fx(static_cast<double>(k + 1) / n, width) - 1.0;
        const double ymid = fy(0.5, height);
        // Lower half: the farther (red) first, then the nearer by delta (green).
        add_rectangle(tris, x0, fy(0.0, height), x1, ymid, bases[k], red);
        add_rectangle(tris, x0, fy(0.0, height), x1, ymid, bases[k] + delta, green);
        // Upper half: the nearer first.
        add_rectangle(tris, x0, ymid, x1, fy(1.0, height), bases[k] + delta, green);
        add_rectangle(tris, x0, ymid, x1, fy(1.0, height), bases[k], red);
    }
    return render_triangles(width, height, tris);
}

gfx::ImageRgba8 render_huge(int width, int height, bool reverse) {
    const double w = width, h = height;
    std::vector<Triangle> tris;
    // Full-screen, constant depth -0.6.
    tris.push_back(flat(-1e7, -1e7, 3e7, -1e7, -1e7, 3e7, -0.6, {0.2f, 0.3f, 0.8f, 1.0f}));
    // Full-screen, tilted over 4e7 pixels: about -0.5 on screen, in front of the first.
    tris.push_back(triangle(vertex(-1e7, -1e7, -0.75, {0.8f, 0.2f, 0.8f, 1.0f}),
                            vertex(3e7, -1e7, -0.75, {0.8f, 0.2f, 0.8f, 1.0f}),
                            vertex(-1e7, 3e7, 0.25, {0.8f, 0.2f, 0.8f, 1.0f})));
    // Half the screen, cut by a diagonal edge between corners 1e7 away, at -0.4.
    tris.push_back(flat(-1e7, -1e7 + 0.3 * h, 1e7 + w, 1e7 + 0.3 * h, 1e7 + w, -1e7, -0.4,
                        {1.0f, 0.6f, 0.1f, 1.0f}));
    // Small ones: in front of everything, and behind everything.
    tris.push_back(flat(fx(0.3, width), fy(0.55, height), fx(0.7, width), fy(0.6, height),
                        fx(0.45, width), fy(0.9, height), -0.2, {1.0f, 1.0f, 1.0f, 1.0f}));
    tris.push_back(flat(fx(0.2, width), fy(0.1, height), fx(0.8, width), fy(0.1, height),
                        fx(0.5, width), fy(0.5, height), -0.9, {0.0f, 1.0f, 0.0f, 1.0f}));
    return render_triangles(width, height, reversed(tris, reverse));
}

std::vector<Face> mesh_scene_faces() {
    // A torus tilted 30 degrees about x, and a sphere through its tube on the right.
    gfx::Mesh torus = gfx::make_torus(1.0f, 0.35f, 48, 24);
    gfx::transform(torus, glm::rotate(glm::mat4(1.0f), glm::radians(30.0f), glm::vec3(1, 0, 0)));
    gfx::Mesh sphere = gfx::make_icosphere(0.55f, 3);
    gfx::transform(sphere, glm::translate(glm::mat4(1.0f), glm::vec3(0.9f, 0.0f, 0.2f)));
    // Colours from the normals: 0.5 + 0.5 n for the torus; the sphere orange, lit from the
    // upper left (0.3 ambient + 0.7 n . l).
    torus.colors.clear();
    for (const glm::vec3& n : torus.normals) torus.colors.emplace_back(0.5f + 0.5f * n, 1.0f);
    sphere.colors.clear();
    const glm::vec3 light = glm::normalize(glm::vec3(-0.5f, 0.8f, 0.6f));
    for (const glm::vec3& n : sphere.normals) {
        const float k = 0.3f + 0.7f * std::max(0.0f, glm::dot(n, light));
        sphere.colors.emplace_back(k * 1.0f, k * 0.55f, k * 0.1f, 1.0f);
    }
    std::vector<Face> faces = mesh_faces(torus);
    std::vector<Face> more = mesh_faces(sphere);
    faces.insert(faces.end(), more.begin(), more.end());
    return faces;
}

gfx::Camera mesh_camera(const std::string& view) {
    gfx::Camera cam;
    cam.fov_y_degrees = 45.0f;
    cam.near_plane = 0.5f;
    cam.far_plane = 20.0f;
    if (view == "front") cam.eye = {0.0f, 0.6f, 4.2f};
    else if (view == "above") cam.eye = {1.2f, 3.6f, 2.0f};
    else throw gfx::InputError("--param view=" + view + ": expected front or above");
    return cam;
}

gfx::ImageRgba8 render_meshes(int width, int height, const gfx::Camera& camera, bool reverse) {
    return render_triangles(width, height,
                            project(reversed(mesh_scene_faces(), reverse), camera, width, height));
}

gfx::ImageRgba8 render_two_frames(int width, int height) {
    Framebuffer fb(width, height);
    clear_depth(fb.depth);
    draw(fb, project(cube_faces(), cube_camera("corner"), width, height));
    // The next frame into the same buffers: colour cleared by the given code,
    // depth by yours. Without the second clear, frame 2 shows only where it is
    // nearer than frame 1 was.
    fb.color.fill({0, 0, 0, 255});
    clear_depth(fb.depth);
    draw(fb, project(cube_faces(), cube_camera("opposite"), width, height));
    return fb.color;
}

// ---- the scene registry ------------------------------------------------------------

std::vector<gfx::Scene> all_scenes() {
    std::vector<gfx::Scene> s;
    s.push_back({.name = "depth_ramp",
                 .description = "interpolated depth as grey (white front, black back), no depth "
                                "test; --param shape=triangle|quad|huge",
                 .width = 64,
                 .height = 64,
                 .params = {"shape"},
                 .uses = {},
                 .camera = std::nullopt,
                 .controller = gfx::Scene::Controller::none,
                 .render = [](const gfx::RenderRequest& r) -> gfx::Frame {
                     return render_depth_ramp(r.width, r.height,
                                              r.params.get_string("shape", "triangle"));
                 }});
    s.push_back({.name = "cleared",
                 .description = "the depth buffer after clear_depth: green where it holds -1",
                 .width = 32,
                 .height = 32,
                 .params = {},
                 .uses = {},
                 .camera = std::nullopt,
                 .controller = gfx::Scene::Controller::none,
                 .render = [](const gfx::RenderRequest& r) -> gfx::Frame {
                     return render_cleared(r.width, r.height);
                 }});
    s.push_back({.name = "rectangles",
                 .description = "constant-depth rectangles straight into the depth test; "
                                "--param order=forward|reverse, nan=true",
                 .width = 64,
                 .height = 64,
                 .params = {"order", "nan"},
                 .uses = {},
                 .camera = std::nullopt,
                 .controller = gfx::Scene::Controller::none,
                 .render = [](const gfx::RenderRequest& r) -> gfx::Frame {
                     return render_rectangles(r.width, r.height, reverse_param(r.params),
                                              r.params.get_bool("nan", false));
                 }});
    s.push_back({.name = "cube",
                 .description = "the cube with six coloured faces; --param view=front|right|top|"
                                "back|left|bottom|corner|opposite|low, order=forward|reverse",
                 .width = 128,
                 .height = 128,
                 .params = {"view", "order"},
                 .uses = {},
                 .camera = cube_camera("corner"),
                 .controller = gfx::Scene::Controller::orbit,
                 .render = [](const gfx::RenderRequest& r) -> gfx::Frame {
                     const bool reverse = reverse_param(r.params);
                     const gfx::Camera cam = r.camera ? *r.camera
                                                      : cube_camera(r.params.get_string("view", "corner"));
                     return render_cube(r.width, r.height, cam, reverse);
                 }});
    s.push_back({.name = "meshes",
                 .description = "a torus with a sphere through it, coloured by normals; "
                                "--param view=front|above, order=forward|reverse",
                 .width = 160,
                 .height = 120,
                 .params = {"view", "order"},
                 .uses = {"procedural torus and icosphere (gfx/mesh.h)", "normals"},
                 .camera = mesh_camera("front"),
                 .controller = gfx::Scene::Controller::orbit,
                 .render = [](const gfx::RenderRequest& r) -> gfx::Frame {
                     const bool reverse = reverse_param(r.params);
                     const gfx::Camera cam = r.camera ? *r.camera
                                                      : mesh_camera(r.params.get_string("view", "front"));
                     return render_meshes(r.width, r.height, cam, reverse);
                 }});
    s.push_back({.name = "interpenetrating",
                 .description = "two triangles passing through each other; --param slant=true, "
                                "order=forward|reverse",
                 .width = 64,
                 .height = 64,
                 .params = {"slant", "order"},
                 .uses = {},
                 .camera = std::nullopt,
                 .controller = gfx::Scene::Controller::none,
                 .render = [](const gfx::RenderRequest& r) -> gfx::Frame {
                     return render_interpenetrating(r.width, r.height,
                                                    r.params.get_bool("slant", false),
                                                    reverse_param(r.params));
                 }});
    s.push_back({.name = "coplanar",
                 .description = "coplanar and nearly coplanar triangles; --param mode=same|flat|"
                                "nearly, order=forward|reverse",
                 .width = 64,
                 .height = 64,
                 .params = {"mode", "order"},
                 .uses = {},
                 .camera = std::nullopt,
                 .controller = gfx::Scene::Controller::none,
                 .render = [](const gfx::RenderRequest& r) -> gfx::Frame {
                     return render_coplanar(r.width, r.height, r.params.get_string("mode", "same"),
                                            reverse_param(r.params));
                 }});
    s.push_back({.name = "precision",
                 .description = "depths `delta` apart at eight depths, near float precision; "
                                "--param delta=1e-8",
                 .width = 128,
                 .height = 64,
                 .params = {"delta"},
                 .uses = {},
                 .camera = std::nullopt,
                 .controller = gfx::Scene::Controller::none,
                 .render = [](const gfx::RenderRequest& r) -> gfx::Frame {
                     return render_precision(r.width, r.height, r.params.get_double("delta", 1e-8));
                 }});
    s.push_back({.name = "huge",
                 .description = "triangles with corners 1e7 pixels away; --param order=forward|reverse",
                 .width = 64,
                 .height = 64,
                 .params = {"order"},
                 .uses = {},
                 .camera = std::nullopt,
                 .controller = gfx::Scene::Controller::none,
                 .render = [](const gfx::RenderRequest& r) -> gfx::Frame {
                     return render_huge(r.width, r.height, reverse_param(r.params));
                 }});
    s.push_back({.name = "two_frames",
                 .description = "two frames into one framebuffer: the depth buffer must be "
                                "cleared between them",
                 .width = 128,
                 .height = 128,
                 .params = {},
                 .uses = {},
                 .camera = std::nullopt,
                 .controller = gfx::Scene::Controller::none,
                 .render = [](const gfx::RenderRequest& r) -> gfx::Frame {
                     return render_two_frames(r.width, r.height);
                 }});
    s.push_back({.name = "soup",
                 .description = "a random triangle soup with depth (gfx::Pcg32); --param "
                                "count=100000, seed=1, max_size=25",
                 .width = 1000,
                 .height = 1000,
                 .params = {"count", "seed", "max_size"},
                 .uses = {},
                 .camera = std::nullopt,
                 .controller = gfx::Scene::Controller::none,
                 .render = [](const gfx::RenderRequest& r) -> gfx::Frame {
                     const int count = r.params.get_int("count", 100000);
                     const int seed = r.params.get_int("seed", 1);
                     const double max_size = r.params.get_double("max_size", 25.0);
                     if (count < 0 || count > 10000000)
                         throw gfx::InputError("--param count: expected 0 to 10000000");
                     if (!(max_size >= 1.0 && max_size <= 1e7))
                         throw gfx::InputError("--param max_size: expected 1 to 1e7");
                     return render_triangles(
                         r.width, r.height,
                         soup_triangles(r.width, r.height, count,
                                        static_cast<std::uint64_t>(seed), max_size));
                 }});
    return s;
}

}  // namespace zbuffer
