// Small filled ellipses drawn straight as pixel runs through the painter (no outline is
// flattened or rasterised): the images of bullets, thousands per frame.
#pragma once

#include "render/painter.h"

// On x86-64 the pixel loops are also compiled for AVX2 (four doubles to a vector instead of two,
// rounding in one instruction), the one run chosen when the program starts; the arithmetic is
// the same (no FMA), so are the pixels.
#if defined(__x86_64__) && defined(__GNUC__)
#define DS_VECTOR_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define DS_VECTOR_CLONES
#endif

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
