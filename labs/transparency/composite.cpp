// Transparency lab: the student file. Everything you write is in this file.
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

#include <gfx/todo.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace transparency {

// transparency.over. Inputs: `front`, the colours of back.count fragments
// (straight colour front.r[i], front.g[i], front.b[i] and opacity front.a[i]),
// and `back`, the pixels they land on (fragment i on pixel i). Output: every
// pixel i < back.count of `back` replaced by fragment i over it (the formulas
// above), e.g. with Fa = front.a[i]:
//     back.r[i] = Fa front.r[i] + (1 - Fa) back.r[i]   (g and b alike)
//     back.a[i] = Fa + (1 - Fa) back.a[i]
// unclamped and unrounded (the image is rounded once, at the end); alpha 0
// leaves the pixel exactly, alpha 1 replaces it.
void over(ConstColourSpan front, ColourSpan back) {
    GFX_TODO("transparency.over");
    (void)front;
    (void)back;  // stub: the fragments leave the pixels unchanged
}

// transparency.sort. Output: the depth of the triangle's centroid in window
// space (-1 back .. 0 front), the key of sort_back_to_front.
float centroid_depth(const Triangle& triangle) {
    GFX_TODO("transparency.sort");
    (void)triangle;
    return 0.0f;
}

// transparency.sort. Output: the triangles reordered farthest centroid first;
// triangles of equal centroid depth keep their order of submission (so the
// result is deterministic and the later one ends up on top).
void sort_back_to_front(std::vector<Triangle>& triangles) {
    GFX_TODO("transparency.sort");
    (void)triangles;  // stub: keeps the submission order
}

// transparency.peel. Inputs: the triangles in submission order, the
// framebuffer holding the opaque background, and at most max_passes layers.
// Output: fb composited with each pixel's layers, farthest first, where layer
// k is the nearest fragment strictly behind layer k - 1 (of equal depths the
// first drawn; a fragment at the depth just peeled is dropped), and fb's depth
// the nearest layer's. Returns the number of layers peeled. Fragments come from
// for_each_fragment (raster.h); fb.at(x, y) reads a pixel and fb.set(x, y, p)
// writes it; over(front, back) on two glm::vec4 (composite.h) composites one
// colour over another with your over().
int depth_peel(const std::vector<Triangle>& triangles, Framebuffer& fb, int max_passes) {
    GFX_TODO("transparency.peel");
    (void)triangles;
    (void)fb;
    (void)max_passes;
    return 0;  // stub: no layer peeled, the image stays the background
}

// transparency.wboit (optional). Output: McGuire & Bavoil's weight for a
// fragment at `depth`, with d = -depth in [0 front, 1 back]:
//     w = clamp(3000 (1 - d)^3, 0.01, 3000).
float wboit_weight(float depth) {
    GFX_TODO("transparency.wboit");
    (void)depth;
    return 1.0f;
}

// transparency.wboit (optional). Output: fb composited in one pass, in any
// order, by weighted blended OIT: coverage 1 - prod(1 - a_i) exact, colour the
// weighted mean of the fragments' colours (McGuire & Bavoil 2013, eq. 6).
void weighted_blended(const std::vector<Triangle>& triangles, Framebuffer& fb) {
    GFX_TODO("transparency.wboit");
    (void)triangles;
    (void)fb;  // stub: the image stays the background
}

}  // namespace transparency
