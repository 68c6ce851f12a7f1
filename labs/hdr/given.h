#pragma once
// Given code of the hdr lab: image resampling for the glow, input hygiene,
// the one 8-bit encoding, and equirectangular environment maps.
#include <string>

#include <glm/vec3.hpp>

#include <gfx/image.h>

namespace hdr {

using gfx::ImageRgbF;
using gfx::RgbF;

// ---- images ------------------------------------------------------------------

// Non-finite (NaN, +-Inf) and negative channels set to 0. Returns how many
// pixels it changed, so that the scene can warn once (radiance is never
// negative; an Inf or NaN pixel must never reach a sum such as the
// log-average, which it would turn into NaN for the whole image).
long long sanitize(ImageRgbF& radiance);
// sanitize, and one line on stderr naming `what` when it changed anything.
void sanitize_with_warning(ImageRgbF& radiance, const std::string& what);

// Box downsampling by an integer factor: each output pixel the mean of a
// factor x factor block; partial blocks at the right and bottom edges average
// the pixels they have. Output size ceil(w / factor) x ceil(h / factor).
ImageRgbF downsample_box(const ImageRgbF& image, int factor);
// Bilinear upsampling of `small` (made by downsample_box(big, factor)) back
// to width x height: output pixel centre (x + 0.5) / factor - 0.5 in the
// small image's pixel coordinates, edges clamped.
ImageRgbF upsample_bilinear(const ImageRgbF& small, int width, int height, int factor);

// Display values (linear, [0, 1] shown) to an 8-bit image: clamp, sRGB-encode
// (IEC 61966-2-1) and round with gfx::to_unorm8. For tone-mapped images.
gfx::ImageRgba8 to_display_8bit(const ImageRgbF& display);
// Already-encoded values (an exposure through a response curve): clamp and
// round with gfx::to_unorm8, no further encoding.
gfx::ImageRgba8 to_8bit(const ImageRgbF& encoded);

// ---- equirectangular environment maps ------------------------------------------
// Row 0 looks up (+y), the last row down; column x is at azimuth
// phi = 2 pi (x + 0.5) / w and row r at polar angle theta = pi (r + 0.5) / h;
// the direction is (sin theta sin phi, cos theta, sin theta cos phi): the
// middle column looks down -z (where the scenes' camera looks), the left and
// right edges down +z (behind it), a quarter of the way across +x.

// The unit direction through the centre of texel (x, row).
glm::vec3 texel_direction(int x, int row, int width, int height);
// The exact solid angle of a texel of `row`: (2 pi / w) (cos theta0 - cos theta1)
// for the row's polar-angle bounds theta0 = pi row / h, theta1 = pi (row + 1) / h.
// A row's solid angles sum to 2 pi (cos theta0 - cos theta1); all to 4 pi.
double texel_solid_angle(int row, int width, int height);
// Bilinear lookup in direction `dir` (any length but 0), wrapping in azimuth
// and clamping at the poles.
RgbF sample_env(const ImageRgbF& env, const glm::vec3& dir);
// Solid-angle-weighted box downsampling of an environment to width x height
// (each a divisor of the map's): keeps the total radiant power, so a small
// bright sun keeps its irradiance in every smaller map.
ImageRgbF downsample_env(const ImageRgbF& env, int width, int height);

}  // namespace hdr
