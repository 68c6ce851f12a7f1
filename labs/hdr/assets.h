#pragma once
// The hdr lab's HDR images, made by code, deterministically, at any size: the
// same name and size give the same floats on every machine (no random
// numbers, no files). Each is an equirectangular panorama (given.h's
// convention) that is also shown as an image in its own right.
//
//   sky      a clear sky, zenith blue to a pale horizon, dark ground, and a
//            sun disc of radiance 1e5 (0.75 degrees in radius, 30 degrees up,
//            behind the scenes' camera and to its right) with a soft aureole
//   studio   a dim grey room lit by three rectangular area lights: a warm
//            key light (radiance 40), a cool fill (8) and a white strip (300)
//   chart    a test chart: 17 grey stripes from `lo` to `hi` (1e-4 to 1e4 by
//            default) in half-decade steps over the top three quarters, and
//            below them a continuous logarithmic ramp from lo to hi in three
//            tints (red, green, blue, one band each)
//   black    all zero
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include <gfx/image.h>

namespace hdr {

// Unit direction toward the sun of `sky`.
glm::vec3 sun_direction();
inline constexpr float sun_radiance = 1e5f;
inline constexpr double sun_radius_degrees = 0.75;

gfx::ImageRgbF make_sky(int width, int height);
gfx::ImageRgbF make_studio(int width, int height);
gfx::ImageRgbF make_chart(int width, int height, float lo = 1e-4f, float hi = 1e4f);
// One of the names above (chart with its default range); InputError otherwise.
gfx::ImageRgbF make_asset(const std::string& name, int width, int height);
std::vector<std::string> asset_names();

// A copy of `image` with NaN, +Inf, -Inf and negative values written into
// every 17th pixel (in turn): the stress input that sanitize() must clean.
gfx::ImageRgbF with_bad_pixels(const gfx::ImageRgbF& image);

}  // namespace hdr
