// Small filled ellipses drawn straight as pixel runs through the painter (no outline is
// flattened or rasterised): the images of bullets, thousands per frame.
#pragma once

#include "render/painter.h"

namespace ds {

// The ellipse {c + a cos t + b sin t} (screen pixels; a, b conjugate semi-diameters), filled
// row by row at the row centres, with the coverage of the first and last pixel of each row
// as their opacity (anti-aliased sideways). Clipped to the target.
void fill_ellipse(render::painter& p, double cx, double cy, double ax, double ay, double bx, double by,
                  render::colour c);

// The same, every ellipse by the general row loop. fill_ellipse draws an ellipse whose rows are
// all narrower than a pixel (a hairline) and which lies inside the target's columns another
// way, with the same pixels; this is what it is tested against.
void fill_ellipse_by_rows(render::painter& p, double cx, double cy, double ax, double ay, double bx, double by,
                          render::colour c);

// The annulus between radii inner < outer around (cx, cy), the same way (a thin circle).
void fill_ring(render::painter& p, double cx, double cy, double inner, double outer, render::colour c);

}  // namespace ds
