/* filtering.cpp: a second correct implementation (see programs.cpp here):
   bilinear as the vertical lerps first, each as a + t (b - a).

   pipeline.bilinear: magnification by bilinear interpolation of the four
   texels around (u, v) (OpenGL 2.1 specification, section 3.8.8, GL_LINEAR,
   equation 3.23; Shirley & Marschner, "Fundamentals of Computer Graphics",
   section 11.4.2). pipeline.mipmap (an extra): minification by trilinear
   filtering, bilinear on the two mipmap levels around the level of detail and
   linear between them (section 3.8.8, GL_LINEAR_MIPMAP_LINEAR; Williams,
   "Pyramidal Parametrics", SIGGRAPH 1983). See README.md, "Textures".
*/
#include <algorithm>
#include <cmath>

#include "pipeline.h"

namespace pipeline {

glm::vec3 Texture::sample_bilinear(int level, const glm::vec2& uv) const {
    const int w = level_width(level);
    const int h = level_height(level);
    // Texel centres sit at (i + 0.5) / w: in texel units the lower-left of the
    // four centres around u w is floor(u w - 0.5). The fractional part first,
    // so that huge coordinates keep their precision and cannot overflow.
    const float su = (uv.x - std::floor(uv.x)) * static_cast<float>(w) - 0.5f;
    const float sv = (uv.y - std::floor(uv.y)) * static_cast<float>(h) - 0.5f;
    if (!std::isfinite(su) || !std::isfinite(sv)) return texel(level, 0, 0);
    const float fi = std::floor(su);
    const float fj = std::floor(sv);
    const float a = su - fi;  // weight of the right column
    const float b = sv - fj;  // weight of the upper row
    const int i = static_cast<int>(fi);
    const int j = static_cast<int>(fj);
    // texel() wraps i = -1 and i + 1 = w around (GL_REPEAT).
    const glm::vec3 left = texel(level, i, j) + b * (texel(level, i, j + 1) - texel(level, i, j));
    const glm::vec3 right = texel(level, i + 1, j) + b * (texel(level, i + 1, j + 1) - texel(level, i + 1, j));
    return left + a * (right - left);
}

glm::vec3 Texture::sample_trilinear(const glm::vec2& uv, float lod) const {
    // lambda <= 0 (or NaN): magnification, the bilinear lookup of level 0.
    if (!(lod > 0.0f)) return sample_bilinear(0, uv);
    const float top = static_cast<float>(levels() - 1);
    const float l = std::min(lod, top);
    const int d1 = static_cast<int>(std::floor(l));
    const int d2 = std::min(d1 + 1, levels() - 1);
    const float f = l - static_cast<float>(d1);
    const glm::vec3 c1 = sample_bilinear(d1, uv);
    return c1 + f * (sample_bilinear(d2, uv) - c1);
}

}  // namespace pipeline
