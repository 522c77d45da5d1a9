// Drawing the AdS world as an observer sees it: its present slice, or what reaches it on its
// past light cone, or its future light cone, in the Poincare or the Klein disk; and the HUD.
//
// Every tile point and every object vertex is a worldline (tile points stay put: they move by
// M^t; object vertices move rigidly with their body); what is drawn is where each worldline
// crosses the observer's slice or cone (view_cross.h), so simultaneity is the observer's own.
// The observer is explicit: the ship, a paused camera, another object in a replay all use the
// same code (draw_view). Drawing never changes the simulation.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "ads/collide.h"
#include "ads/view_cross.h"
#include "ads/world.h"
#include "render/painter.h"
#include "shell/settings.h"

namespace ads {

enum class projection : std::uint8_t { poincare, klein };

// Memory a view's drawing reuses from frame to frame (draw_scene.h), so that a warm frame
// allocates nothing. It holds no state of the picture: a copy starts empty.
struct frame_scratch;
class scratch_holder {
public:
    scratch_holder();
    ~scratch_holder();
    scratch_holder(const scratch_holder&);
    scratch_holder& operator=(const scratch_holder&) { return *this; }
    frame_scratch& get() const { return *p_; }

private:
    std::unique_ptr<frame_scratch> p_;
};

struct view_options {
    projection model = projection::poincare;
    view_mode mode = view_mode::present;
    bool proper_times = false;            // view.proper_times: labels on tiles, objects, the ship
    bool auto_rotate = false;             // ads.auto_rotate: the observer's time flow is M^t
    bool auto_angle = true;               // view.auto_angle: the ship's view turns with its heading
    double time_unit = 2 * 3.141592653589793;  // view.ads_time_unit: a label shows t / unit
    double label_scale = 0.5;             // view.label_scale: label size, 1 = the HUD's text
    std::int64_t draw_per_frame = 200, draw_per_frame_equal = 200;
    // ads.tank_*: how much one pickup gives (hull, ammo, fuel, oxygen), for the HUD's ticks.
    double tank[4] = {1, 20, 4 * 2 * 3.141592653589793, 5 * 2 * 3.141592653589793};
    // The colour of space, and whether the canvas already holds it: the game draws on the
    // shell's frame background, which the application clears behind each present, so the view
    // need not clear the frame a second time.
    std::uint32_t space = 0x000000;
    bool cleared = false;
    scratch_holder scratch;
};

// The view.* and ads.tank_* settings a view reads (the budgets, labels, time unit).
void read_view_settings(view_options& v, const shell::settings& s);
// present -> past cone -> future cone -> present (the `view` key).
view_mode next_mode(view_mode m);

// Who looks: a frame at its present event, relative to the frame of a tile (one of the tiles
// simulated around the ship, world::near), and its clock there (for its label).
struct observer {
    tiling::tile_id tile = tiling::origin_tile;
    math::shift_matrix frame;
    double proper_time = 0;
};

// The ship's own frame at its present event.
observer ship_observer(const world& w);
// The ship's view: its frame, turned about its time axis under view.auto_angle so that its
// heading points up the screen (+y2) whatever it is; the map turns instead.
observer ship_observer(const world& w, const view_options& v);

// What a view shows besides the world.
struct view_marks {
    bool ship_at_centre = true;   // the observer is the ship: drawn at the centre, as it is
    bool light_cone = false;      // the light cone of the ship's present event, on this slice
    bool ghosts = false;          // the ship's recorded past (world::history) where it meets the view
    bool hud = true;
    std::string status;  // a line the HUD shows (e.g. what the camera is doing)
    std::string seer;    // who looks, for the view's name ("turret 3"); empty: the ship
    bool beyond = false; // a camera: it also sees the tiles beyond the ship's neighbourhood (view_beyond.h)
};

// What a frame drew (after culling).
struct view_stats {
    std::size_t tiles = 0, objects = 0;
};

// The whole frame from the ship (the game's draw).
void draw_world(render::painter& p, const world& w, const view_options& v);
// The whole frame from any observer.
view_stats draw_view(render::painter& p, const world& w, const view_options& v, const observer& eye,
               const view_marks& marks);

// Where the static point y (in S, relative to the tile frame `tile`) is on the present slice
// of the observer whose inverse frame is `eye_inverse` (both relative to one tile).
math::vec4 tile_point_on_slice(const math::shift_matrix& eye_inverse, const math::shift_matrix& tile,
                               const math::vec4& y);

// The disk coordinates (unit disk) of a point y of S.
std::pair<double, double> disk_point(const math::vec4& y, projection model);
inline std::pair<double, double> disk_point(const slice_ray& r, projection model)
{
    return model == projection::klein ? klein_of(r) : poincare_of(r);
}

// The tiles a frame from `eye` draws, as indices into world::near, nearest first: the
// draw_per_frame nearest, then ties at the last distance (within 1e-4) up to
// draw_per_frame_equal more.
std::vector<std::size_t> tiles_in_view(const world& w, const view_options& v, const observer& eye);
// The same into `out`, with `by_distance` as scratch; `lines` gets the worldlines of every
// tile of world::near as the observer sees them (lines_of of its frame), by near index.
void tiles_in_view(const world& w, const view_options& v, const observer& eye, std::vector<std::size_t>& out,
                   std::vector<std::pair<double, std::size_t>>& by_distance, std::vector<body_lines>& lines);
// How many tiles the ship's present view draws.
std::size_t tiles_to_draw(const world& w, const view_options& v);

}  // namespace ads
