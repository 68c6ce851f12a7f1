// Transparency lab: the student file, completed (the reference solution).
//
// Translucent surfaces are drawn by compositing each fragment over what the
// pixel already holds. The result depends on the order, so the lab has you
// write the operator and two ways of getting the order right.
//
// 1. transparency.over: the "over" operator of Porter & Duff (1984), for a
//    fragment F (straight, not premultiplied, colour and opacity Fa) over the
//    pixel B it lands on:
//        R = Fa Fr + (1 - Fa) Br      G = Fa Fg + (1 - Fa) Bg
//        B = Fa Fb + (1 - Fa) Bb      A = Fa + (1 - Fa) Ba
//    (the course's project series on transparency; Foley et al., Computer
//    Graphics: Principles and Practice, section 17.6; Shirley & Marschner,
//    Fundamentals of Computer Graphics, "Alpha compositing"). The colour rows
//    are exact when B is opaque, as every scene's background is.
//    You write it for a span of pixels at once: the given code hands over()
//    the fragments that one triangle leaves side by side on a row (`front`)
//    and the pixels they land on (`back`), each as four arrays r, g, b, a
//    (ColourSpan, raster.h). One call per span instead of one per pixel, and
//    a plain loop over i that the compiler turns into vector instructions.
//
// 2. transparency.sort: composite whole triangles back to front, ordered by the
//    depth of their centroid, zc = (z0 + z1 + z2) / 3 (the painter's algorithm;
//    Foley et al. 15.5). Depth runs from -1 (back) to 0 (front), so back to
//    front is increasing depth. One depth per triangle cannot order triangles
//    that interpenetrate; the "intersecting" scene shows where it goes wrong.
//
// 3. transparency.peel: depth peeling (Everitt 2001, "Interactive
//    Order-Independent Transparency", NVIDIA): pass 1 keeps, per pixel, the
//    nearest fragment and its depth (layer 1); each next pass keeps the
//    nearest fragment strictly behind the layer peeled before, ignoring every
//    fragment at or in front of it. Then the layers are composited over the
//    background from the farthest to the nearest. Per pixel, so it is right
//    even where triangles intersect.
//
// 4. transparency.wboit (optional, 0 points): weighted blended
//    order-independent transparency (McGuire & Bavoil 2013, JCGT 2(2)), an
//    approximation in one pass without sorting. Compare it with depth peeling.
//
// Depth convention: a LARGER depth is NEARER (front = 0, back = -1).
#include "composite.h"

#include <algorithm>
#include <cmath>
#include <glm/vec3.hpp>
#include <limits>
#include <utility>
#include <vector>

namespace transparency {

void over(ConstColourSpan front, ColourSpan back) {
    for (int i = 0; i < back.count; ++i) {
        const float fa = front.a[i];
        const float keep = 1.0f - fa;
        back.r[i] = fa * front.r[i] + keep * back.r[i];
        back.g[i] = fa * front.g[i] + keep * back.g[i];
        back.b[i] = fa * front.b[i] + keep * back.b[i];
        back.a[i] = fa + keep * back.a[i];
    }
}

float centroid_depth(const Triangle& triangle) {
    return (triangle.v[0].position.z + triangle.v[1].position.z + triangle.v[2].position.z) / 3.0f;
}

void sort_back_to_front(std::vector<Triangle>& triangles) {
    // Computed once per triangle: the comparator must see the same key each
    // time (strict weak order) and the sort should not redo the sums.
    std::vector<std::pair<float, std::size_t>> keys(triangles.size());
    for (std::size_t i = 0; i < triangles.size(); ++i) {
        float z = centroid_depth(triangles[i]);
        // A NaN key would break the strict weak order; such triangles draw
        // nothing anyway, so put them first.
        keys[i] = {std::isnan(z) ? -std::numeric_limits<float>::infinity() : z, i};
    }
    // Farthest (smallest depth) first; stable, so equal depths keep submission order.
    std::stable_sort(keys.begin(), keys.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<Triangle> sorted;
    sorted.reserve(triangles.size());
    for (const auto& k : keys) sorted.push_back(triangles[k.second]);
    triangles = std::move(sorted);
}

int depth_peel(const std::vector<Triangle>& triangles, Framebuffer& fb, int max_passes) {
    const int width = fb.width(), height = fb.height();
    const std::size_t n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    std::vector<float> previous(n, std::numeric_limits<float>::infinity());
    std::vector<float> nearest(n);
    std::vector<glm::vec4> colour(n);
    // Layer k's colour per pixel; a pixel without a fragment in layer k keeps
    // depth_none in depths[k].
    std::vector<std::vector<glm::vec4>> layer_colour;
    std::vector<std::vector<float>> layer_depth;
    for (int pass = 0; pass < max_passes; ++pass) {
        std::fill(nearest.begin(), nearest.end(), depth_none);
        bool kept_any = false;
        for (const Triangle& tri : triangles) {
            for_each_fragment(tri, width, height, [&](const Fragment& f) {
                const std::size_t i =
                    static_cast<std::size_t>(f.y) * static_cast<std::size_t>(width) +
                    static_cast<std::size_t>(f.x);
                // Strictly behind the previous layer, strictly nearer than this
                // pass's best: coplanar repeats are dropped, first drawn wins.
                if (f.depth < previous[i] && f.depth > nearest[i]) {
                    nearest[i] = f.depth;
                    colour[i] = f.rgba;
                    kept_any = true;
                }
            });
        }
        if (!kept_any) break;
        layer_colour.push_back(colour);
        layer_depth.push_back(nearest);
        // A pixel with no fragment this pass keeps depth_none, behind which
        // nothing lies: it stays empty in every later pass, as it should.
        previous = nearest;
    }
    const int layers = static_cast<int>(layer_colour.size());
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                                  static_cast<std::size_t>(x);
            Pixel px = fb.at(x, y);
            for (int k = layers - 1; k >= 0; --k)
                if (layer_depth[static_cast<std::size_t>(k)][i] != depth_none)
                    px.rgba = over(layer_colour[static_cast<std::size_t>(k)][i], px.rgba);
            if (layers > 0) px.depth = std::max(px.depth, layer_depth[0][i]);
            fb.set(x, y, px);
        }
    return layers;
}

float wboit_weight(float depth) {
    const float d = std::clamp(-depth, 0.0f, 1.0f);
    const float near = 1.0f - d;
    return std::clamp(3000.0f * near * near * near, 0.01f, 3000.0f);
}

void weighted_blended(const std::vector<Triangle>& triangles, Framebuffer& fb) {
    const int width = fb.width(), height = fb.height();
    const std::size_t n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    std::vector<glm::vec4> accum(n, glm::vec4(0.0f));
    std::vector<float> revealage(n, 1.0f);
    for (const Triangle& tri : triangles) {
        for_each_fragment(tri, width, height, [&](const Fragment& f) {
            const std::size_t i = static_cast<std::size_t>(f.y) * static_cast<std::size_t>(width) +
                                  static_cast<std::size_t>(f.x);
            const float w = wboit_weight(f.depth);
            const float a = f.rgba.a;
            accum[i] += glm::vec4(a * f.rgba.r * w, a * f.rgba.g * w, a * f.rgba.b * w, a * w);
            revealage[i] *= 1.0f - a;
        });
    }
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                                  static_cast<std::size_t>(x);
            if (!(accum[i].a > 0.0f)) continue;  // no fragment (or only alpha 0): background
            Pixel px = fb.at(x, y);
            const float r = revealage[i];
            const glm::vec3 average = glm::vec3(accum[i]) / std::max(accum[i].a, 1e-5f);
            const glm::vec3 rgb = average * (1.0f - r) + glm::vec3(px.rgba) * r;
            px.rgba = glm::vec4(rgb, (1.0f - r) + px.rgba.a * r);
            fb.set(x, y, px);
        }
}

}  // namespace transparency
