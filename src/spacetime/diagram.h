// What the spacetime pictures of both games share: the view options, the two cameras on the
// viewer's tangent space, the light cone, the unit circle of timelike directions, and the
// grid of velocities that shows a boost as an isometry of the Beltrami-Klein disk.
//
// Points are tangent vectors at the viewer (math/logmap.h), drawn as (x, y, t) of R^3.
// From the viewer's eye, looking along its own time axis, an event (x, y, t) in the future is
// seen at (x/t, y/t): timelike directions fill the unit disk, and since the future unit
// vectors (the hyperboloid t^2 - x^2 - y^2 = 1) project to the disk by exactly this central
// projection, the disk is the Beltrami-Klein model of the hyperbolic plane of velocities. A
// boost is a Lorentz map of the tangent space, so it moves the picture by an isometry of that
// disk: a projective map fixing the unit circle.
#pragma once

#include <cstdint>

#include "math/logmap.h"
#include "render/painter.h"
#include "shell/settings.h"
#include "spacetime/scene.h"

namespace spacetime {

enum class eye { ship, outside };

struct options {
    eye camera = eye::ship;
    int copies = 30;     // view.spacetime_copies: outlines on each side of the present one
    double step = 0.1;   // view.spacetime_step: proper time between them
    static options from(const shell::settings& s);
};

inline vec3 point_of(const math::tangent& v) { return {v.x, v.y, v.t}; }

// The camera for `which` on a w x h picture: the ship's eye at the origin looking along +t
// (the unit circle at 0.45 of the smaller side), or from outside, time pointing up.
camera make_camera(eye which, int w, int h);

// Copies of an outline whose centre is farther than this from the ship (Euclidean norm of the log
// vector) are not drawn: the picture spans the light cone drawn to |t| = 3.
inline constexpr double picture_reach = 3.2;
inline bool within_reach(const math::tangent& v) { return v.x * v.x + v.y * v.y + v.t * v.t <= picture_reach * picture_reach; }

// Stroke width for a point at time t: thinner away from the present, as in the reference.
inline double width_at(double base, double t) { return base / (1 + (t < 0 ? -t : t)); }

// The light cone of the viewer: the reference's two rings (rapidity 3, proper time 0.1, future
// and past) and eight null generators out to |t| = 3.
void draw_light_cone(scene& s);

// A Lorentz boost of the tangent space taking the viewer's time axis (0,0,1) to u (unit,
// future timelike): t' = g t + p.s, s' = s + p t + (g - 1)/|p|^2 (p.s) p, with u = (p, g).
math::tangent boost_to(const math::tangent& u, const math::tangent& v);

// The velocities at rapidities 0.5 .. 2.5 and 12 directions around u, on the hyperboloid of
// proper time `at`: from the ship's eye a polar grid of the Klein disk centred at u.
void draw_velocity_grid(scene& s, const math::tangent& u, double at, render::colour c);

// Flat overlay of the ship's eye: the unit circle (the light cone seen head-on) and the centre.
void draw_eye_overlay(render::painter& p, const camera& c);

// A one-line caption at the bottom of the picture.
void draw_caption(render::painter& p, const char* text);

}  // namespace spacetime
