// The background texture flying out from the main star: an equirectangular image laid on the
// star's slice at the centre of a window of star time, each of its points a worldline at rest
// relative to the star, so the expansion carries the picture out to the star's horizon while
// it fades in and out. Cosmetic: drawn only, never simulated.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "ds/view.h"
#include "render/canvas.h"
#include "render/painter.h"

namespace ds {

// The picture (working format 0x00RRGGBB): longitude along x, the polar angle from the star
// (0 at the star, pi at its antipode) along y.
struct texture_image {
    int width = 0, height = 0;
    std::vector<std::uint32_t> pixels;
    std::uint32_t at(double u, double v) const;  // u, v in [0, 1], nearest pixel, u wraps
};

texture_image image_from(const render::image_view& v);
// The built-in picture: a planet of seas, lands and ice, from the seed's cosmetic stream.
texture_image generated_image(std::uint64_t seed, int width = 256, int height = 128);

// The reference's schedule: a window [centre - length, centre + length] of star time with
// length = pi * aspect + 6 (aspect = width / height); the first is centred at 0, each next one
// at the end of the last + U[1, 3] + length (cosmetic stream).
struct texture_window {
    double centre, length;
};
std::vector<texture_window> texture_schedule(double aspect, std::uint64_t seed, double until);

struct texture {
    std::shared_ptr<const texture_image> image;
    std::vector<texture_window> windows;
    int columns = 48, rows = 48;  // view.ds_texture_x / _y: the grid of quads
    int alpha = 32;               // view.ds_texture_alpha, before the fade
};

// Where the texture point at polar angle theta and longitude phi is, as a worldline in the
// coordinates of the star at star time s after the texture's centre: the event on the star's
// slice and the 4-velocity there, in closed form (no boost by s is ever formed, so it stays
// exact however far s is):
//   with n = (sin theta cos phi, sin theta sin phi, cos theta) and tanh t = n2 tanh s,
//   event    = (n0, n1, n2 / cosh s, 0) cosh t,  cosh t = 1 / sqrt(1 - n2^2 tanh^2 s),
//   velocity = cosh t (n0 n2 tanh s, n1 n2 tanh s, (n2^2 - 1) sinh s, (cosh^2 s - n2^2 sinh^2 s) / cosh s).
worldline texture_point(double theta, double phi, double s);

// The opacity (0..1) at star time `now`: a smoothstep in and out over 2 units at the window's
// edges; 0 outside every window. `window` receives the window's index.
double texture_fade(const std::vector<texture_window>& w, double now, std::size_t* window);

// Draws the texture as flat-coloured quads (pixel runs, alpha blended) seen from an observer
// with frame `eye_T` at star time `eye_tb` (relative to the star), on slice `which`, into a
// screen of centre (cx, cy) and unit radius r. With `over` the target is known to hold that one
// colour (the plain background): the same pixels are then stored without reading the target.
void draw_texture(render::painter& p, const texture& t, const math::mat4& eye_T, double eye_tb, slice which,
                  double cx, double cy, double r, std::optional<std::uint32_t> over = std::nullopt);

}  // namespace ds
