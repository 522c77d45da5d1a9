// Drawing a dS frame from an explicit observer: the ship's eyes, the paused camera, a free
// camera or a replay watched from elsewhere all go through draw_view.
#pragma once

#include "ds/view.h"
#include "ds/world.h"
#include "render/painter.h"

namespace ds {

struct texture;

// The view options: cosmetic, never part of the simulation or its hash.
struct view_options {
    slice which = slice::present;
    bool labels = false;        // view.proper_times: proper-time labels
    double time_unit = 1;       // view.ds_time_unit: labels show proper time / time_unit
    double label_scale = 0.5;   // view.label_scale
    const texture* background = nullptr;  // nothing: no background
    // The colour of space, and whether the target already holds it: the game draws over the
    // shell's frame background, which every frame starts from, and does not clear it again.
    std::uint32_t space = 0x000000;
    bool cleared = false;
};

// Who looks: a frame relative to the main star (like the ship's), and whether it is the ship
// itself (its dart is then drawn at the centre) or a camera (the ship is drawn as its ghost,
// where its recorded worldline meets the camera's slice).
struct observer {
    math::ds_frame frame;
    bool is_ship = true;
};

// The whole frame: background, horizon, objects, the star, the ship or its ghost, labels, HUD.
void draw_view(render::painter& p, const world& w, const params& prm, const view_options& v, const observer& eye);

// Where the recorded ship meets the observer's slice: the history index and the ship's
// proper time there, if some recorded stretch of worldline meets it.
struct ghost {
    std::size_t index;
    double ship_time;
    math::mat4 seen;  // the ship's frame at that moment, seen from the observer
};
std::optional<ghost> find_ghost(const world& w, const observer& eye, slice which);

// The reference's light-cone circle of the paused view: where light sent from the event A O
// (the ship's real event, A its frame seen from the observer) in n directions meets the
// observer's present slice. Light is the straight line A (e2 + t (cos f, sin f, 0, 1)) of the
// embedding; its x3 = 0 at t = -A32 / (cos f A30 + sin f A31 + A33). `future` is whether the
// slice lies after the event (t > 0: the disc is where the ship's light has already been).
struct light_front {
    std::vector<math::vec4> points;
    bool future = true;
};
std::optional<light_front> light_circle(const math::mat4& a, int n);

}  // namespace ds
