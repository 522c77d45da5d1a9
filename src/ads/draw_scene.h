// What the drawing passes of one AdS frame share: the observer, the screen, the slice.
#pragma once

#include <array>
#include <memory>
#include <span>
#include <utility>
#include <vector>

#include "ads/view.h"
#include "ads/view_beyond.h"
#include "render/painter.h"

namespace ads {

// The unit disk on the screen, and the slice rays of the view projected into it.
struct screen_map {
    double cx = 0, cy = 0, radius = 1;
    projection model = projection::poincare;
    int width = 0, height = 0;

    // Inline: every projected point of a frame comes through here.
    render::point at(const slice_ray& r) const
    {
        auto [x, y] = xy(r);
        return render::pt(x, y);
    }
    std::pair<double, double> xy(const slice_ray& r) const
    {
        auto [u, v] = disk_point(r, model);
        return {cx + radius * u, cy - radius * v};
    }
    // Whether a disc of `reach` pixels about (x, y) can touch the screen.
    bool visible(double x, double y, double reach) const;
};

screen_map screen_of(const render::image_view& t, projection model);

// Scratch memory of fill_centres.
struct fill_scratch {
    std::vector<int> crossings;  // the first column right of each edge crossing, by row
    std::vector<int> start, next;
};

// Fills the pixels whose centres lie inside the polygon (even-odd), opaque, clipped to the
// target: the tiles, whose edges the anti-aliased outlines cover (draw_fill.cpp).
void fill_centres(const render::image_view& t, std::span<const render::point> poly, std::uint32_t rgb, fill_scratch& s);

// The segments of the tile outlines, by their two end points: an edge two tiles of one
// outline colour share is drawn once, twice as opaque (draw_lines.cpp).
struct segment_table {
    struct slot {
        std::uint64_t a = 0, b = 0;  // the end points (x, y raw 26.6), the lesser first
        std::int32_t first = -1;     // the first segment with these ends; -1: empty slot
        std::uint32_t rgb_count = 0; // the first one's colour, the count in the top byte
        bool mixed = false;          // segments of different colours share these ends
    };
    std::vector<slot> slots;
    std::vector<std::uint32_t> slot_of;  // the slot of each segment
};

// wrapped() of each tile frame of world::near, kept from frame to frame: the frames only change
// when the ship changes tile, and wrapping one costs a time rotation (a sine and a cosine).
struct wrapped_frames {
    std::vector<math::shift_matrix> frames;
    std::vector<math::mat4> wrapped;
    std::size_t valid = 0;  // frames[0, valid) hold the frames their wrapped ones are of
    // The wrapped frames of w.near, recomputed for those that differ from the kept ones.
    const std::vector<math::mat4>& of(const std::vector<tiling::placed_tile>& near);
};

// tiles_in_view (view.h) over the tiles `placed` (world::near, then those beyond it), with the
// wrapped tile frames kept in `cache`.
void tiles_in_view(const std::vector<tiling::placed_tile>& placed, const world& w, const view_options& v,
                   const observer& eye, std::vector<std::size_t>& out,
                   std::vector<std::pair<double, std::size_t>>& by_distance, std::vector<body_lines>& lines,
                   wrapped_frames* cache);

// A point of a wall or gate outline on the screen with its tile time there, and the polygons
// of draw_bands (draw_tiles.cpp), kept from frame to frame.
struct timed_point {
    double x, y, t;
};
struct band_scratch {
    std::vector<timed_point> poly, above, band;
};

// The frames tile * at (in the cover) of the missiles drawn, by their place in world::missiles,
// kept with the two frames each was composed from: a missile keeps its frame relative to the
// ship's tile until the ship changes tile, and composing in the cover costs about 1900
// instructions against 35 compares. The same bits in give the same bits out.
struct composed_frames {
    struct entry {
        math::shift_matrix tile, at, product;
        bool valid = false;
    };
    std::vector<entry> kept;
    const math::shift_matrix& of(std::size_t slot, const math::shift_matrix& tile, const math::shift_matrix& at);
};

struct body_shapes;  // the outlines of the bodies in their own frames (draw_objects.cpp)

struct frame_scratch {
    wrapped_frames near_wrapped;
    std::shared_ptr<const body_shapes> shapes;  // for the sizes shapes_for
    std::array<double, 4> shapes_for{};
    std::vector<render::point> rim_points;  // the disk's rim, at rim_at (centre, radius)
    std::array<double, 3> rim_at{};
    std::vector<render::point> points;
    std::vector<std::size_t> tiles;
    std::vector<std::pair<double, std::size_t>> by_distance;
    std::vector<body_lines> near_lines;  // of each tile of world::near, as the observer sees it
    std::vector<render::point> outline_points;
    std::vector<std::pair<std::size_t, std::uint32_t>> outline_ends;
    fill_scratch fill;
    segment_table segments;
    beyond_tiles beyond;                      // what an observer away from the ship sees beyond world::near
    std::vector<tiling::placed_tile> placed;  // world::near and then beyond.tiles, when there are any
    band_scratch bands;
    composed_frames missile_frames;
};

struct scene {
    render::painter& p;
    const world& w;
    const view_options& v;
    screen_map screen;
    // The observer's inverse frame relative to the ship's tile (world::near's reference): in
    // the cover, and wrapped as a matrix of R^4.
    math::shift_matrix eye_inverse;
    math::mat4 eye_wrapped;
    std::vector<render::point>& points;  // scratch
    // The tiles the view may draw (world::near, then the tiles beyond it), and the indices into
    // them drawn this frame.
    const std::vector<tiling::placed_tile>& placed;
    const beyond_tiles& beyond;
    std::vector<std::size_t>& tiles;
    const std::vector<body_lines>& near_lines;  // of each of `placed`
    view_stats drawn;
    // Tile outlines, drawn over all the fills: the points of each and its colour.
    std::vector<render::point>& outline_points;
    std::vector<std::pair<std::size_t, std::uint32_t>>& outline_ends;
    fill_scratch& fill;
    segment_table& segments;
    std::shared_ptr<const body_shapes>& shapes;
    std::array<double, 4>& shapes_for;
    band_scratch& bands;
    composed_frames& missile_frames;
};

// Where the body point y meets the view of `v` (its mode, and the observer's time flow).
inline slice_ray cross(const body_lines& b, const math::vec4& y, const view_options& v)
{
    return v.mode == view_mode::present ? cross_present(b, y) : cross(b, y, v.mode, v.auto_rotate);
}

// The worldlines of a body with frame `f` (relative to the ship's tile), seen by the observer.
body_lines lines_seen(const scene& s, const math::shift_matrix& f);
// The proper time of the body with frame f (relative to the ship's tile) where its centre
// meets the observer's slice or cone.
double body_time(const scene& s, const math::shift_matrix& f);

// Whether a body whose present crossing is at wrapped time `wrapped` (in (-pi, pi], the crossing
// once per turn of its worldline) may be at a proper time in [start, end) there: false only
// when no whole number of turns takes it inside (draw_objects.cpp).
bool may_read(double wrapped, double start, double end);

// About how many pixels the radius of a disc of slice radius r centred at c is on the screen.
double screen_size(const screen_map& m, const slice_ray& c, double r);
// Pixels of the on-screen radius of a disc of slice radius r centred at the slice ray c
// (an upper bound for the Poincare and Klein disks, generous for the cone views).
double screen_reach(const screen_map& m, const slice_ray& c, double r);

void draw_tiles(scene& s);
void draw_objects(scene& s);
void draw_marks(scene& s, const view_marks& marks);

// Moves every point half a pixel towards (cx, cy): filling the polygon in an outline colour,
// then the moved one in the fill colour, outlines it for far less than a stroke (whose thin
// ring costs as much to sweep as the fill, with four times the edges). Two neighbouring
// tiles so leave one 1-pixel line on their shared edge.
void inset(std::vector<render::point>& poly, double cx, double cy);

// A closed anti-aliased line one pixel wide through the points (draw_lines.cpp).
void hairline_loop(render::painter& p, std::span<const render::point> poly, std::uint32_t rgb);
// The closed outlines points[ends[i-1].first, ends[i].first) in colours ends[i].second, in
// that order; a segment two outlines of one colour share is drawn once with the opacity of
// two (the same pixels, at half the cost).
void hairline_outlines(render::painter& p, const std::vector<render::point>& points,
                       const std::vector<std::pair<std::size_t, std::uint32_t>>& ends, segment_table& table);

// A path of several contours (nonzero) swept by sorted cells, for thin shapes over large boxes
// (outlines, rings), whose dense accumulation would cost their whole box.
void fill_sparse(render::painter& p, const std::vector<render::point>& points, const std::vector<std::size_t>& ends,
                 render::colour c);
// The rasterizer's own dense limit (raster.h), restored after a sparse fill.
inline constexpr std::size_t rasterizer_dense_default = std::size_t{1} << 19;
// A ring of width `width` pixels about a circle, as a sparse path.
void stroke_ring(render::painter& p, double cx, double cy, double radius, double width, render::colour c);

// The pixel height of a label.
int label_height(const scene& s);
// Text centred at (x, y), scaled for labels.
void draw_label(scene& s, double x, double y, double value, std::uint32_t rgb);

}  // namespace ads
