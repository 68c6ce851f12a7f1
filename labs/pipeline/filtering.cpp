/* filtering.cpp: texture filtering. This is one of the two files you edit.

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

#include <gfx/todo.h>

#include "pipeline.h"

namespace pipeline {

glm::vec3 Texture::sample_bilinear(int level, const glm::vec2& uv) const {
    // TODO pipeline.bilinear: the bilinear lookup of `level` at (u, v).
    //   Inputs: uv in any range (repeat: only the fractional part counts; may
    //   be huge, or NaN: then return texel(level, 0, 0)). Sizes
    //   w = level_width(level), h = level_height(level).
    //   Texel (i, j), j from the bottom, has its centre at ((i + 0.5) / w,
    //   (j + 0.5) / h). With s = frac(u) w - 0.5, t = frac(v) h - 0.5,
    //       i = floor(s), j = floor(t), a = s - i, b = t - j,
    //       result = (1-a)(1-b) T(i,j) + a(1-b) T(i+1,j)
    //              + (1-a) b T(i,j+1) + a b T(i+1,j+1),
    //   where T = texel(level, ., .), which wraps i = -1 and i = w itself.
    //   (OpenGL 2.1 section 3.8.8, equation 3.23.)
    // Stub: the nearest texel of level 0.
    GFX_TODO("pipeline.bilinear");
    (void)level;
    return sample_nearest(uv);
}

glm::vec3 Texture::sample_trilinear(const glm::vec2& uv, float lod) const {
    // TODO pipeline.mipmap (extra): trilinear filtering at level of detail
    //   lod = lambda (Texture::lod: log2 of the texels per pixel).
    //   - lambda <= 0 or NaN: magnification, sample_bilinear(0, uv).
    //   - else clamp lambda to levels() - 1, d1 = floor(lambda),
    //     d2 = min(d1 + 1, levels() - 1), f = lambda - d1, and return
    //     (1 - f) sample_bilinear(d1, uv) + f sample_bilinear(d2, uv).
    //   (OpenGL 2.1 section 3.8.8, GL_LINEAR_MIPMAP_LINEAR.)
    // Stub: no mipmaps, the bilinear lookup of level 0.
    GFX_TODO("pipeline.mipmap");
    (void)lod;
    return sample_bilinear(0, uv);
}

}  // namespace pipeline
