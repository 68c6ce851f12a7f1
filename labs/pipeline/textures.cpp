// Given code of the pipeline lab: procedural textures and environment maps.
#include "textures.h"

#include <algorithm>
#include <cmath>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <gfx/error.h>

namespace pipeline {

namespace {

constexpr float pi = 3.14159265358979f;

gfx::Rgba8 rgb8(const glm::vec3& c) { return gfx::to_rgba8(glm::vec4(c, 1.0f)); }

// A hue in [0, 1) to a saturated RGB colour.
glm::vec3 hue(float h) {
    const glm::vec3 k(0.0f, 2.0f / 3.0f, 1.0f / 3.0f);
    glm::vec3 c;
    for (int i = 0; i < 3; ++i) {
        float x = h + k[i];
        x -= std::floor(x);
        c[i] = std::clamp(std::abs(6.0f * x - 3.0f) - 1.0f, 0.0f, 1.0f);
    }
    return c;
}

// Fills an image from f(u, v), u and v at texel centres in [0, 1], v up.
template <class F>
gfx::ImageRgba8 generate(int width, int height, F&& f) {
    if (width < 1 || height < 1 || width > 4096 || height > 4096)
        throw gfx::InputError("texture size must be 1 to 4096 a side");
    gfx::ImageRgba8 img(width, height);
    for (int j = 0; j < height; ++j)
        for (int i = 0; i < width; ++i) {
            const float u = (static_cast<float>(i) + 0.5f) / static_cast<float>(width);
            const float v = (static_cast<float>(j) + 0.5f) / static_cast<float>(height);
            img.at(i, height - 1 - j) = rgb8(f(u, v));
        }
    return img;
}

}  // namespace

gfx::ImageRgba8 make_checker_image(int width, int height, int cells) {
    cells = std::max(cells, 1);
    return generate(width, height, [cells](float u, float v) {
        const float cu = u * static_cast<float>(cells), cv = v * static_cast<float>(cells);
        const int iu = static_cast<int>(cu), iv = static_cast<int>(cv);
        const float fu = cu - static_cast<float>(iu), fv = cv - static_cast<float>(iv);
        glm::vec3 c = (iu + iv) % 2 == 0 ? glm::vec3(0.95f, 0.85f, 0.35f) : glm::vec3(0.2f, 0.35f, 0.75f);
        if (fu < 0.06f || fv < 0.06f) c *= 0.35f;
        return c;
    });
}

gfx::ImageRgba8 make_grid_image(int width, int height) {
    return generate(width, height, [](float u, float v) {
        glm::vec3 c = hue(u) * (0.35f + 0.65f * v) + glm::vec3(0.1f);
        const float gu = u * 8.0f - std::floor(u * 8.0f), gv = v * 8.0f - std::floor(v * 8.0f);
        if (gu < 0.08f || gv < 0.08f) c = glm::vec3(0.05f);
        return glm::clamp(c, 0.0f, 1.0f);
    });
}

gfx::ImageRgba8 make_brick_image(int width, int height) {
    return generate(width, height, [](float u, float v) {
        // Four rows of two bricks, every other row shifted by half a brick.
        const float row = v * 4.0f;
        const int r = static_cast<int>(row);
        float col = u * 2.0f + (r % 2 ? 0.5f : 0.0f);
        const float fr = row - static_cast<float>(r), fc = col - std::floor(col);
        const int id = r * 3 + static_cast<int>(std::floor(col));
        if (fr < 0.08f || fc < 0.04f) return glm::vec3(0.75f, 0.72f, 0.65f);  // mortar
        const float shade = 0.8f + 0.2f * std::sin(static_cast<float>(id) * 2.3f);
        return glm::vec3(0.7f, 0.28f, 0.18f) * shade;
    });
}

gfx::ImageRgba8 make_stud_normal_map(int width, int height) {
    return generate(width, height, [](float u, float v) {
        // A 4 x 4 grid of hemispherical studs of radius 0.35 cells.
        const float cu = u * 4.0f - std::floor(u * 4.0f) - 0.5f;
        const float cv = v * 4.0f - std::floor(v * 4.0f) - 0.5f;
        const float r2 = (cu * cu + cv * cv) / (0.35f * 0.35f);
        glm::vec3 n(0.0f, 0.0f, 1.0f);
        if (r2 < 1.0f) n = glm::normalize(glm::vec3(cu / 0.35f, cv / 0.35f, std::sqrt(1.0f - r2) + 0.2f));
        return 0.5f + 0.5f * n;
    });
}

glm::vec3 environment_radiance(const std::string& name, const glm::vec3& d) {
    if (name == "sky") {
        // A blue sky brightening to the horizon, a sun up and to the right,
        // a brown checkered ground.
        if (d.y >= 0.0f) {
            glm::vec3 c = glm::mix(glm::vec3(0.85f, 0.9f, 1.0f), glm::vec3(0.2f, 0.4f, 0.85f),
                                   std::sqrt(d.y));
            const glm::vec3 sun = glm::normalize(glm::vec3(0.5f, 0.6f, 0.62f));
            if (glm::dot(d, sun) > 0.985f) c = glm::vec3(1.0f, 0.95f, 0.7f);
            return c;
        }
        const float s = 1.0f / std::max(-d.y, 1e-3f);
        const float gx = d.x * s, gz = d.z * s;
        const bool odd = (static_cast<int>(std::floor(gx)) + static_cast<int>(std::floor(gz))) & 1;
        return odd ? glm::vec3(0.45f, 0.3f, 0.15f) : glm::vec3(0.25f, 0.18f, 0.1f);
    }
    if (name == "room") {
        // The inside of a cube with a colour per wall and a white grid.
        const glm::vec3 a = glm::abs(d);
        glm::vec3 c;
        float p, q;
        if (a.x >= a.y && a.x >= a.z) {
            c = d.x > 0 ? glm::vec3(0.8f, 0.2f, 0.2f) : glm::vec3(0.2f, 0.7f, 0.25f);
            p = d.y / a.x, q = d.z / a.x;
        } else if (a.y >= a.z) {
            c = d.y > 0 ? glm::vec3(0.95f, 0.95f, 0.9f) : glm::vec3(0.35f, 0.3f, 0.3f);
            p = d.x / a.y, q = d.z / a.y;
        } else {
            c = d.z > 0 ? glm::vec3(0.25f, 0.35f, 0.85f) : glm::vec3(0.9f, 0.75f, 0.2f);
            p = d.x / a.z, q = d.y / a.z;
        }
        const float gp = 2.0f * (p + 1.0f), gq = 2.0f * (q + 1.0f);
        if (gp - std::floor(gp) < 0.06f || gq - std::floor(gq) < 0.06f) c = glm::vec3(1.0f);
        return c;
    }
    if (name == "stripes") {
        // Hue by azimuth, bands by elevation.
        const float az = std::atan2(d.x, d.z) / (2.0f * pi) + 0.5f;
        const float el = std::asin(std::clamp(d.y, -1.0f, 1.0f)) / pi + 0.5f;
        const float band = 0.55f + 0.45f * (static_cast<int>(el * 10.0f) % 2);
        return hue(az) * band;
    }
    throw gfx::InputError("--param env=" + name + ": expected sky, room or stripes");
}

gfx::ImageRgba8 make_sphere_map(const std::string& name, int size) {
    environment_radiance(name, glm::vec3(0.0f, 0.0f, 1.0f));  // check the name first
    return generate(size, size, [&name](float u, float v) {
        float s = 2.0f * u - 1.0f, t = 2.0f * v - 1.0f;
        const float r2 = s * s + t * t;
        if (r2 > 1.0f) {  // outside the ball: the rim
            const float k = 1.0f / std::sqrt(r2);
            s *= k;
            t *= k;
        }
        const glm::vec3 n(s, t, std::sqrt(std::max(0.0f, 1.0f - s * s - t * t)));
        const glm::vec3 r(2.0f * n.z * n.x, 2.0f * n.z * n.y, 2.0f * n.z * n.z - 1.0f);
        return environment_radiance(name, glm::normalize(r));
    });
}

}  // namespace pipeline
