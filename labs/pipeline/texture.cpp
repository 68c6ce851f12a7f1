// Given code of the pipeline lab: Texture's storage, wrapping, nearest lookup
// and the mipmap pyramid. The bilinear and trilinear lookups are yours
// (filtering.cpp).
#include <algorithm>
#include <cmath>
#include <string>

#include <glm/geometric.hpp>

#include <gfx/error.h>

#include "pipeline.h"

namespace pipeline {

namespace {

// i modulo n in 0..n-1, also for negative i (GL_REPEAT).
int wrap(int i, int n) {
    const int r = i % n;
    return r < 0 ? r + n : r;
}

}  // namespace

Texture::Texture(const gfx::ImageRgba8& image, Filter filter)
    : width_(image.width()), height_(image.height()), filter_(filter) {
    if (image.empty() || width_ > gfx::max_image_side || height_ > gfx::max_image_side)
        throw gfx::InputError("texture: expected an image of 1 to 16384 pixels a side, got " +
                              std::to_string(width_) + " x " + std::to_string(height_));
    Level base;
    base.width = width_;
    base.height = height_;
    base.texels.resize(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_));
    // Bottom row first: texel row j is image row height - 1 - j (v up).
    for (int j = 0; j < height_; ++j)
        for (int i = 0; i < width_; ++i) {
            const gfx::Rgba8 p = image.at(i, height_ - 1 - j);
            base.texels[static_cast<std::size_t>(j) * width_ + i] =
                glm::vec3(gfx::from_unorm8(p.r), gfx::from_unorm8(p.g), gfx::from_unorm8(p.b));
        }
    levels_.push_back(std::move(base));
}

const glm::vec3& Texture::texel_at(int level, int i, int j) const {
    if (level > 0 && !mipmaps_built_) build_mipmaps();
    const Level& l = levels_[static_cast<std::size_t>(std::clamp(level, 0, static_cast<int>(levels_.size()) - 1))];
    return l.texels[static_cast<std::size_t>(wrap(j, l.height)) * l.width + wrap(i, l.width)];
}

void Texture::build_mipmaps() const {
    if (mipmaps_built_) return;
    while (levels_.back().width > 1 || levels_.back().height > 1) {
        const Level& src = levels_.back();
        Level dst;
        dst.width = std::max(1, src.width / 2);
        dst.height = std::max(1, src.height / 2);
        dst.texels.resize(static_cast<std::size_t>(dst.width) * dst.height);
        auto at = [&src](int i, int j) -> const glm::vec3& {
            return src.texels[static_cast<std::size_t>(std::min(j, src.height - 1)) * src.width +
                              std::min(i, src.width - 1)];
        };
        for (int j = 0; j < dst.height; ++j)
            for (int i = 0; i < dst.width; ++i)
                dst.texels[static_cast<std::size_t>(j) * dst.width + i] =
                    0.25f * (at(2 * i, 2 * j) + at(2 * i + 1, 2 * j) + at(2 * i, 2 * j + 1) +
                             at(2 * i + 1, 2 * j + 1));
        levels_.push_back(std::move(dst));
    }
    mipmaps_built_ = true;
}

int Texture::levels() const {
    build_mipmaps();
    return static_cast<int>(levels_.size());
}
int Texture::level_width(int level) const {
    if (level <= 0) return width_;  // no pyramid for a texture that never minifies
    build_mipmaps();
    return levels_[static_cast<std::size_t>(std::clamp(level, 0, levels() - 1))].width;
}
int Texture::level_height(int level) const {
    if (level <= 0) return height_;
    build_mipmaps();
    return levels_[static_cast<std::size_t>(std::clamp(level, 0, levels() - 1))].height;
}

glm::vec3 Texture::sample_nearest(const glm::vec2& uv) const {
    // The texel whose square holds (u, v): i = floor(u w), wrapped. The
    // fractional part is taken first, so that huge coordinates cannot
    // overflow the int; NaN lands on texel 0.
    auto index = [](float u, int n) {
        const float f = u - std::floor(u);  // [0, 1], or NaN
        const float s = f * static_cast<float>(n);
        if (!(s >= 0.0f)) return 0;
        return std::min(static_cast<int>(s), n - 1);
    };
    return texel(index(uv.x, width_), index(uv.y, height_));
}

float Texture::lod(const glm::vec2& duv_dx, const glm::vec2& duv_dy) const {
    const glm::vec2 size(static_cast<float>(width_), static_cast<float>(height_));
    const float rho = std::max(glm::length(duv_dx * size), glm::length(duv_dy * size));
    // rho = 0 (no derivatives) gives -inf: magnification, level 0.
    return std::log2(rho);
}

glm::vec3 Texture::sample(const glm::vec2& uv, const glm::vec2& duv_dx,
                          const glm::vec2& duv_dy) const {
    switch (filter_) {
        case Filter::nearest: return sample_nearest(uv);
        case Filter::bilinear: return sample_bilinear(uv);
        case Filter::trilinear: return sample_trilinear(uv, lod(duv_dx, duv_dy));
    }
    return sample_nearest(uv);
}

}  // namespace pipeline
