// The reference's nine bullet waves and the scheduler that keeps them ahead of star time.
#include "ds/waves.h"

#include <cmath>

namespace ds {

namespace {

using math::mat4;

constexpr double quarter = tau / 4;

mat4 spin(double a) { return math::rotation(0, 1, a); }
// Moves O by angle a along x0 on the sphere (R_13 in the paper's indices).
mat4 along(double a) { return math::rotation(0, 2, a); }
// Velocity of rapidity a along x0 (L_14 in the paper's indices); fixes O.
mat4 launch(double a) { return math::boost(0, 3, a); }

double pick(shell::rng& r, range x) { return r.uniform(x.lo, x.hi); }
int pick_count(shell::rng& r, const pattern& p) { return static_cast<int>(r.between(p.count_lo, p.count_hi)); }

// A uniformly random rotation of the sphere: O goes to a uniform point, turned uniformly.
mat4 random_rotation(shell::rng& r)
{
    double z = r.uniform(-1, 1);
    double theta = std::acos(z);
    double before = r.uniform(0, tau), after = r.uniform(0, tau);  // drawn in a fixed order
    return spin(after) * along(theta) * spin(before);
}

void add(std::vector<object>& out, const mat4& T, double tb, std::uint8_t index, double before = 5 * tau,
         double after = 5 * tau)
{
    object o;
    o.T = T;
    o.tb = tb;
    o.before = before;
    o.after = after;
    o.pattern = index;
    out.push_back(o);
}

void emit_cross(const pattern& p, std::uint8_t index, double cursor, shell::rng& r, std::vector<object>& out)
{
    double rapidity = pick(r, p.rapidity), alpha = r.uniform(0, tau);
    int n = pick_count(r, p);
    for (int k = 0; k < n; ++k) add(out, spin(k * tau / n + alpha) * launch(rapidity), cursor, index);
}

void emit_field(const pattern& p, std::uint8_t index, double cursor, shell::rng& r, std::vector<object>& out)
{
    bool moving = p.how == construction::chaotic_field;
    for (int k = pick_count(r, p); k > 0; --k) {
        mat4 place = random_rotation(r);
        if (moving) {
            double direction = r.uniform(0, tau);  // drawn in a fixed order
            place = place * spin(direction) * launch(pick(r, p.rapidity));
        }
        add(out, place, cursor, index);
    }
}

double emit_spiral(const pattern& p, std::uint8_t index, double cursor, shell::rng& r, std::vector<object>& out)
{
    bool diverging = p.how == construction::divergent;
    mat4 N = diverging ? divergent_rotation() : convergent_rotation();
    double step = pick(r, p.step), alpha = r.uniform(0, tau);
    int n = pick_count(r, p);
    for (int i = 0; i < n; ++i) {
        cursor += step;
        // 12 degrees per bullet; the window reaches far into the past (divergent) or the
        // future (convergent), where the bullet stays with the star.
        add(out, spin(alpha + i * tau / 30) * N, cursor, index, diverging ? 2 * tau : 5 * tau,
            diverging ? 5 * tau : 2 * tau);
    }
    return cursor;
}

double emit_rack(const pattern& p, std::uint8_t index, double cursor, double scale, shell::rng& r,
                 std::vector<object>& out)
{
    int rows = pick_count(r, p);
    double rapidity = pick(r, p.rapidity), spacing = pick(r, p.step) * scale;
    double alpha = r.uniform(0, tau), turn = r.uniform(0, tau);
    for (int i = 0; i < rows; ++i) {
        cursor += 1;
        for (int j = -3; j <= 3; ++j)
            add(out, spin(alpha + i * turn) * along(j * spacing) * spin(quarter) * launch(rapidity), cursor, index);
    }
    return cursor;
}

void emit_hyperboloid(const pattern& p, std::uint8_t index, double cursor, double scale, shell::rng& r,
                      std::vector<object>& out)
{
    // Reference: ring radius U[.35,.45], offset U[.15,.25]; the table holds each range's centre.
    double ring = r.uniform(p.radius - 0.05, p.radius + 0.05) * scale;
    double offset = r.uniform(p.offset - 0.05, p.offset + 0.05) * scale;
    double rapidity = pick(r, p.rapidity), alpha = r.uniform(0, tau);
    int n = pick_count(r, p);
    mat4 centre = spin(alpha) * along(offset);
    for (int k = 0; k < n; ++k)
        add(out, centre * spin(k * tau / n) * along(ring) * math::boost(1, 3, rapidity), cursor, index);
}

double emit_machine_gun(const pattern& p, std::uint8_t index, double cursor, shell::rng& r, std::vector<object>& out)
{
    double alpha = r.uniform(0, tau), rapidity = pick(r, p.rapidity), step = pick(r, p.step);
    int n = p.count_lo + static_cast<int>(std::floor(1 / (0.05 + r.uniform01())));
    if (n > p.count_hi) n = p.count_hi;
    for (int k = 0; k < n; ++k) {
        cursor += step;
        add(out, spin(alpha) * launch(rapidity), cursor, index);
    }
    return cursor;
}

// The reference's death spiral sent every bullet through the star at one instant (rapidities
// e^{(i-15)/5}, directions 168 degrees apart), which reads as a burst, not a spiral. Here the
// bullets leave through the star one after another at one rapidity, each direction turned by
// `turn` from the last, like water from a turning hose: in space they lie on a spiral arm that
// unwinds from the star.
double emit_death_spiral(const pattern& p, std::uint8_t index, double cursor, shell::rng& r, std::vector<object>& out)
{
    double alpha = r.uniform(0, tau), rapidity = pick(r, p.rapidity), step = pick(r, p.step);
    int n = pick_count(r, p);
    for (int k = 0; k < n; ++k) {
        cursor += step;
        add(out, spin(alpha + k * p.turn) * launch(rapidity), cursor, index);
    }
    return cursor;
}

}  // namespace

mat4 divergent_rotation()
{
    mat4 d;
    d.m = {{{1, 0, 0.5, 0.5}, {0, 1, 0, 0}, {-0.5, 0, 0.875, -0.125}, {0.5, 0, 0.125, 1.125}}};
    return d;
}

mat4 convergent_rotation()
{
    mat4 c;
    c.m = {{{1, 0, 0.5, -0.5}, {0, 1, 0, 0}, {-0.5, 0, 0.875, 0.125}, {-0.5, 0, -0.125, 1.125}}};
    return c;
}

std::span<const pattern> default_patterns()
{
    //                name                    how                     w   lead        tail        rapidity    step          count    ring  offset
    static const pattern table[] = {
        {"death cross of four", construction::cross, 1, {0.5, 1}, {0.5, 1}, {1, 3}, {0, 0}, 4, 4, 0, 0},
        {"death cross of three", construction::cross, 1, {0.5, 1}, {0.5, 1}, {1, 3}, {0, 0}, 3, 3, 0, 0},
        {"static starry field", construction::static_field, 1, {1, 2}, {1, 2}, {0, 0}, {0, 0}, 100, 100, 0, 0},
        {"chaotic starry field", construction::chaotic_field, 1, {2, 3}, {2, 3}, {0, 3}, {0, 0}, 50, 50, 0, 0},
        {"divergent spiral", construction::divergent, 1, {0.3, 0.7}, {0, 0}, {0, 0}, {0.17, 0.23}, 45, 45, 0, 0},
        {"convergent spiral", construction::convergent, 1, {0.3, 0.7}, {0, 0}, {0, 0}, {0.17, 0.23}, 45, 45, 0, 0},
        {"rack", construction::rack, 1, {0, 0}, {0, 0}, {1, 3}, {0.45, 0.75}, 3, 6, 0, 0},
        {"hyperboloid", construction::hyperboloid, 1, {2, 3}, {2, 3}, {-3, 3}, {0, 0}, 20, 29, 0.4, 0.2},
        {"machine-gun", construction::machine_gun, 1, {0, 0}, {0, 0}, {3, 6}, {0.1, 0.15}, 10, 29, 0, 0},
        {"death spiral", construction::death_spiral, 1, {0.5, 1}, {0.5, 1}, {1, 2}, {0.06, 0.09}, 30, 45, 0, 0, tau / 20},
    };
    return table;
}

double emit(const pattern& p, std::uint8_t index, double cursor, double scale, shell::rng& r, std::vector<object>& out)
{
    cursor += pick(r, p.lead);
    switch (p.how) {
    case construction::cross: emit_cross(p, index, cursor, r, out); break;
    case construction::static_field:
    case construction::chaotic_field: emit_field(p, index, cursor, r, out); break;
    case construction::divergent:
    case construction::convergent: cursor = emit_spiral(p, index, cursor, r, out); break;
    case construction::rack: cursor = emit_rack(p, index, cursor, scale, r, out); break;
    case construction::hyperboloid: emit_hyperboloid(p, index, cursor, scale, r, out); break;
    case construction::machine_gun: cursor = emit_machine_gun(p, index, cursor, r, out); break;
    case construction::death_spiral: cursor = emit_death_spiral(p, index, cursor, r, out); break;
    }
    return cursor + pick(r, p.tail);
}

void schedule(std::span<const pattern> table, double until, double scale, shell::rng& r, double& cursor,
              std::vector<object>& out)
{
    double total = 0;
    for (const pattern& p : table) total += p.weight;
    if (!(total > 0)) return;
    while (cursor < until) {
        double u = r.uniform(0, total);
        std::size_t i = 0;
        while (i + 1 < table.size() && u >= table[i].weight) u -= table[i++].weight;
        double next = emit(table[i], static_cast<std::uint8_t>(i), cursor, scale, r, out);
        cursor = next > cursor ? next : cursor + 1;  // a pattern that takes no time cannot stall
    }
}

void schedule_pickups(double until, double scale, shell::rng& r, double& cursor, std::vector<object>& out)
{
    while (cursor < until) {
        double gap = r.uniform(0.5, 1) * (1 + std::fabs(cursor) / 10);
        cursor += gap;
        double direction = r.uniform(0, tau), distance = r.uniform(0.2, 0.5) * scale, rapidity = r.uniform(0, 3);
        object o;
        o.T = spin(direction) * along(distance) * spin(quarter) * launch(rapidity);
        o.tb = cursor;
        o.kind = object_kind::pickup;
        o.what = static_cast<resource>(r.below(4));
        out.push_back(o);
    }
}

}  // namespace ds
