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
// proper time there, if some recorded tick's stretch of worldline meets it.
struct ghost {
    std::size_t index;
    double ship_time;
    math::mat4 seen;  // the ship's frame at that moment, seen from the observer
};
std::optional<ghost> find_ghost(const world& w, const params& prm, const observer& eye, slice which);

}  // namespace ds
