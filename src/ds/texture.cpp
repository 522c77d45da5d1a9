// The background texture: schedule, closed-form positions, quads.
#include "ds/texture.h"

#include <algorithm>
#include <cmath>

#include "ds/spans.h"
#include "render/fill.h"
#include "shell/random.h"

namespace ds {

namespace {

constexpr double pi = 3.141592653589793;

double smoothstep(double x)
{
    x = std::clamp(x, 0.0, 1.0);
    return x * x * (3 - 2 * x);
}

// A smooth value noise on the sphere's (u, v), from a lattice of random values.
struct noise {
    int n;
    std::vector<double> lattice;
    noise(shell::rng& r, int size) : n(size), lattice(static_cast<std::size_t>(size * size))
    {
        for (double& x : lattice) x = r.uniform01();
    }
    double operator()(double u, double v) const
    {
        double x = u * n, y = v * (n - 1);
        int i = static_cast<int>(std::floor(x)), j = std::min(static_cast<int>(y), n - 2);
        double fx = smoothstep(x - i), fy = smoothstep(y - j);
        auto at = [&](int a, int b) { return lattice[static_cast<std::size_t>(b * n + ((a % n) + n) % n)]; };
        double top = at(i, j) + (at(i + 1, j) - at(i, j)) * fx;
        double bottom = at(i, j + 1) + (at(i + 1, j + 1) - at(i, j + 1)) * fx;
        return top + (bottom - top) * fy;
    }
};

// A quad (screen pixels, fixed-point vertices) and the rows y0..y1 whose centre lines it crosses.
struct quad_edges {
    double xs[5], ys[5];  // the first vertex again at the end: edge i runs from i to i + 1
    int y0, y1;
};
[[gnu::always_inline]] inline quad_edges edges_of(const render::point (&q)[4], int height)
{
    quad_edges e;
    double top = 1e30, bottom = -1e30;
    for (int i = 0; i < 4; ++i) {
        e.xs[i] = q[i].x.to_double(), e.ys[i] = q[i].y.to_double();
        top = std::min(top, e.ys[i]), bottom = std::max(bottom, e.ys[i]);
    }
    e.xs[4] = e.xs[0], e.ys[4] = e.ys[0];
    e.y0 = std::max(0, static_cast<int>(std::ceil(top - 0.5)));
    e.y1 = std::min(height - 1, static_cast<int>(std::ceil(bottom - 0.5)) - 1);
    return e;
}

// Each row's ends are where the edges crossing its centre line yc (lo <= yc < hi for the edge's
// lower and upper y) meet it. Each edge walks its own rows, y from ceil(lo - 0.5) to
// ceil(hi - 0.5) - 1, instead of every row testing every edge; the vertices are fixed-point
// values, so lo - 0.5 and hi - 0.5 are exact. For quads of up to `tall` rows.
constexpr int tall = 64;
[[gnu::always_inline]] inline void walk_edges(const quad_edges& e, double (&left)[tall], double (&right)[tall])
{
    for (int k = 0; k <= e.y1 - e.y0; ++k) left[k] = 1e30, right[k] = -1e30;
    for (int i = 0; i < 4; ++i) {
        double ax = e.xs[i], ay = e.ys[i], bx = e.xs[i + 1], by = e.ys[i + 1];
        int from = std::max(e.y0, static_cast<int>(std::ceil(std::min(ay, by) - 0.5)));
        int to = std::min(e.y1, static_cast<int>(std::ceil(std::max(ay, by) - 0.5)) - 1);
        for (int y = from; y <= to; ++y) {
            double x = ax + (y + 0.5 - ay) * (bx - ax) / (by - ay);
            left[y - e.y0] = std::min(left[y - e.y0], x), right[y - e.y0] = std::max(right[y - e.y0], x);
        }
    }
}

// The same for one row of a taller quad, testing every edge.
[[gnu::always_inline]] inline void row_ends(const quad_edges& e, int y, double& left, double& right)
{
    double yc = y + 0.5;
    left = 1e30, right = -1e30;
    for (int i = 0; i < 4; ++i) {
        double ax = e.xs[i], ay = e.ys[i], bx = e.xs[i + 1], by = e.ys[i + 1];
        if ((ay <= yc) == (by <= yc)) continue;
        double x = ax + (yc - ay) * (bx - ax) / (by - ay);
        left = std::min(left, x), right = std::max(right, x);
    }
}

// A quad filled at the pixel centres, blended at `alpha`: shared edges of neighbouring quads
// cover each pixel once. Over a known plain colour the blend is the same for every pixel: the
// rows are then stored, never read.
DS_VECTOR_CLONES void fill_quad(render::painter& p, const render::point (&q)[4], std::uint32_t rgb, std::uint32_t alpha,
                                std::optional<std::uint32_t> over)
{
    const render::image_view& t = p.target();
    quad_edges e = edges_of(q, t.height);
    std::uint32_t w = alpha + (alpha >> 7), v = 256 - w, srb = (rgb & 0xFF00FFu) * w, sg = (rgb & 0xFF00u) * w;
    auto blended = [&](std::uint32_t d) {
        return ((srb + (d & 0xFF00FFu) * v) >> 8 & 0xFF00FFu) | ((sg + (d & 0xFF00u) * v) >> 8 & 0xFF00u);
    };
    std::uint32_t on_plain = blended(over.value_or(0));
    double lefts[tall], rights[tall];
    bool walked = e.y1 - e.y0 < tall;
    if (walked) walk_edges(e, lefts, rights);
    for (int y = e.y0; y <= e.y1; ++y) {
        double left = 0, right = 0;
        if (walked) left = lefts[y - e.y0], right = rights[y - e.y0];
        else row_ends(e, y, left, right);
        int a = std::max(0, static_cast<int>(std::ceil(left - 0.5))), b = std::min(t.width, static_cast<int>(std::ceil(right - 0.5)));
        std::uint32_t* row = t.row(y);
        if (over) {
            if (b > a) render::fill_pixels(row + a, b - a, on_plain);
            continue;
        }
        for (int x = a; x < b; ++x) row[x] = blended(row[x]);
    }
}

}  // namespace

std::uint32_t texture_image::at(double u, double v) const
{
    int x = static_cast<int>(std::floor(u * width)) % width;
    if (x < 0) x += width;
    int y = std::clamp(static_cast<int>(v * height), 0, height - 1);
    return pixels[static_cast<std::size_t>(y * width + x)];
}

texture_image image_from(const render::image_view& v)
{
    texture_image t{v.width, v.height, {}};
    t.pixels.reserve(static_cast<std::size_t>(v.width) * static_cast<std::size_t>(v.height));
    for (int y = 0; y < v.height; ++y)
        for (int x = 0; x < v.width; ++x) t.pixels.push_back(v.row(y)[x] & 0xFFFFFFu);
    return t;
}

texture_image generated_image(std::uint64_t seed, int width, int height)
{
    shell::rng r(seed, shell::cosmetic_stream);
    noise coarse(r, 8), fine(r, 32);
    texture_image t{width, height, {}};
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            double u = (x + 0.5) / width, v = (y + 0.5) / height;
            double h = 0.7 * coarse(u, v) + 0.3 * fine(u, v), polar = std::fabs(v - 0.5) * 2;
            std::uint32_t c = h < 0.5 ? 0x1040A0 : h < 0.53 ? 0xC8B070 : h < 0.68 ? 0x2E8B3A : 0x7A6A50;
            if (polar > 0.85 - 0.1 * h) c = 0xF0F4FF;  // ice near both poles
            t.pixels.push_back(c);
        }
    return t;
}

std::vector<texture_window> texture_schedule(double aspect, std::uint64_t seed, double until)
{
    shell::rng r(seed ^ 0x7E47u, shell::cosmetic_stream);
    double length = pi * aspect + 6;
    std::vector<texture_window> w{{0, length}};
    while (w.back().centre + w.back().length < until) {
        double end = w.back().centre + w.back().length;
        w.push_back({end + r.uniform(1, 3) + length, length});
    }
    return w;
}

namespace {

// texture_point for the direction n = (n0, n1, n2) and tanh, cosh, sinh of s, which a frame's
// grid shares.
struct offset {
    double th, cs, ss;
    explicit offset(double s) : th(std::tanh(s)), cs(std::cosh(s)), ss(std::sinh(s)) {}
};
worldline point_at(double n0, double n1, double n2, const offset& o)
{
    double th = o.th, cs = o.cs, ss = o.ss;
    double ct = 1 / std::sqrt(1 - n2 * n2 * th * th);
    worldline w;
    w.p = {{n0 * ct, n1 * ct, n2 / cs * ct, 0}};
    w.q = {{ct * n0 * n2 * th, ct * n1 * n2 * th, ct * (n2 * n2 - 1) * ss, ct * (cs - n2 * n2 * ss * th)}};
    return w;
}

}  // namespace

worldline texture_point(double theta, double phi, double s)
{
    return point_at(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta), offset(s));
}

double texture_fade(const std::vector<texture_window>& w, double now, std::size_t* window)
{
    auto it = std::lower_bound(w.begin(), w.end(), now,
                               [](const texture_window& a, double t) { return a.centre + a.length < t; });
    if (it == w.end() || now < it->centre - it->length) return 0;
    if (window) *window = static_cast<std::size_t>(it - w.begin());
    return smoothstep((now - (it->centre - it->length)) / 2) * smoothstep((it->centre + it->length - now) / 2);
}

void draw_texture(render::painter& p, const texture& t, const math::mat4& eye_T, double eye_tb, slice which,
                  double cx, double cy, double r, std::optional<std::uint32_t> over)
{
    std::size_t index = 0;
    double fade = texture_fade(t.windows, eye_tb, &index);
    auto alpha = static_cast<std::uint32_t>(std::lround(t.alpha * fade));
    if (!t.image || alpha == 0) return;
    double s = eye_tb - t.windows[index].centre;
    math::mat4 to_eye = math::isometry_inverse(math::ds_signature, eye_T);
    int cols = t.columns, rows = t.rows;
    // Grid corner (i, j): longitude 2 pi i / cols, polar angle pi j / rows; each seen from the
    // observer (its worldline carried by the observer's inverse frame) and met with the slice.
    // The sines and cosines of the grid's angles and the offset's terms are computed once.
    std::vector<std::optional<flat>> at(static_cast<std::size_t>((cols + 1) * (rows + 1)));
    std::vector<double> cos_phi(static_cast<std::size_t>(cols + 1)), sin_phi(cos_phi.size());
    for (int i = 0; i <= cols; ++i)
        cos_phi[static_cast<std::size_t>(i)] = std::cos(2 * pi * i / cols), sin_phi[static_cast<std::size_t>(i)] = std::sin(2 * pi * i / cols);
    const offset terms(s);
    for (int j = 0; j <= rows; ++j) {
        double sin_theta = std::sin(pi * j / rows), cos_theta = std::cos(pi * j / rows);
        for (int i = 0; i <= cols; ++i) {
            worldline w = point_at(sin_theta * cos_phi[static_cast<std::size_t>(i)],
                                   sin_theta * sin_phi[static_cast<std::size_t>(i)], cos_theta, terms);
            auto m = meet({to_eye * w.p, to_eye * w.q}, which);
            std::optional<flat> f = m ? stereographic(m->event) : std::nullopt;
            if (f && !(std::fabs(f->x) < 30 && std::fabs(f->y) < 30)) f.reset();
            at[static_cast<std::size_t>(j * (cols + 1) + i)] = f;
        }
    }
    const render::image_view& target = p.target();
    for (int j = 0; j < rows; ++j)
        for (int i = 0; i < cols; ++i) {
            const std::optional<flat>* c[4] = {&at[static_cast<std::size_t>(j * (cols + 1) + i)],
                                               &at[static_cast<std::size_t>(j * (cols + 1) + i + 1)],
                                               &at[static_cast<std::size_t>((j + 1) * (cols + 1) + i + 1)],
                                               &at[static_cast<std::size_t>((j + 1) * (cols + 1) + i)]};
            render::point q[4];
            double area = 0, minx = 1e30, maxx = -1e30, miny = 1e30, maxy = -1e30;
            bool ok = true;
            for (int k = 0; k < 4 && ok; ++k) {
                if (!*c[k]) ok = false;
                else {
                    double x = cx + r * (*c[k])->x, y = cy - r * (*c[k])->y;
                    q[k] = render::pt(x, y);
                    minx = std::min(minx, x), maxx = std::max(maxx, x), miny = std::min(miny, y), maxy = std::max(maxy, y);
                }
            }
            if (!ok || maxx < 0 || maxy < 0 || minx > target.width || miny > target.height) continue;
            for (int k = 0; k < 4; ++k) {
                const render::point &a = q[k], &b = q[(k + 1) % 4];
                area += a.x.to_double() * b.y.to_double() - b.x.to_double() * a.y.to_double();
            }
            // The grid runs clockwise on the screen where the sphere is seen from the front:
            // a quad turned over (folded by a light-cone view) is culled.
            if (!(area > 0)) continue;
            fill_quad(p, q, t.image->at((i + 0.5) / cols, (j + 0.5) / rows), alpha, over);
        }
}

}  // namespace ds
