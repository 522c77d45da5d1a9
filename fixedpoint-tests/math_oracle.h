// The slow reference for the AdS cover: follow each factor's path in many small steps and
// unwrap the time angle step by step, so that no step turns it by more than a small amount.
#pragma once

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "math/factor.h"

namespace oracle {

using math::factor;
using math::factor_kind;
using math::mat4;
using math::vec4;

// A point of R^4 with its unwrapped angle (summed with compensation, so that a million small
// turns add up to within rounding of the total).
struct event {
    vec4 x;
    double angle;
    double carry = 0;
};

inline void add_turn(event& e, const vec4& to, double d)
{
    double y = d - e.carry;
    double t = e.angle + y;
    e.carry = (t - e.angle) - y;
    e.angle = t;
    e.x = to;
}

inline double small_turn(const vec4& a, const vec4& b)
{
    return std::atan2(a[3] * b[2] - a[2] * b[3], a[3] * b[3] + a[2] * b[2]);
}

// The walk's step sizes: the first try, and the largest turn allowed in one step (far less
// than pi/2; a step that turns more is halved).
struct pace {
    double step = 0.02;
    double max_turn = 0.05;
};

// Moves e along s -> F(s) base for s from s0 to s1 (a path the fast code never sees: it only
// knows the end points).
inline void march(factor_kind kind, const vec4& base, double s0, double s1, event& e, pace p, int depth = 0)
{
    vec4 q = math::factor_matrix(kind, s1) * base;
    double d = small_turn(e.x, q);
    if (std::fabs(d) > p.max_turn && depth < 40) {
        double mid = 0.5 * (s0 + s1);
        march(kind, base, s0, mid, e, p, depth + 1);
        march(kind, base, mid, s1, e, p, depth + 1);
        return;
    }
    add_turn(e, q, d);
}

// The cover image of the event `start` under F1 F2 ... Fn, each along its own path: first
// Fn's path acts on the start, then F(n-1)'s on the result, and so on.
inline event image(const std::vector<factor>& fs, event start, pace p = {})
{
    for (auto f = fs.rbegin(); f != fs.rend(); ++f) {
        vec4 base = start.x;
        int steps = 1 + static_cast<int>(std::fabs(f->value) / p.step);
        for (int k = 0; k < steps; ++k)
            march(f->kind, base, f->value * k / steps, f->value * (k + 1) / steps, start, p);
    }
    return start;
}

inline event image(const std::vector<factor>& fs, pace p = {}) { return image(fs, {math::ads_origin, 0, 0}, p); }

// A random AdS factor list: rotations and clocks up to +-4, boosts up to +-2.
inline std::vector<factor> random_ads_factors(std::mt19937_64& rng, int max_len = 6)
{
    static constexpr factor_kind kinds[] = {factor_kind::r12, factor_kind::r34, factor_kind::l13, factor_kind::l14,
                                            factor_kind::l23, factor_kind::l24, factor_kind::m};
    std::uniform_int_distribution<int> len(1, max_len), which(0, 6);
    std::uniform_real_distribution<double> angle(-4, 4), rapidity(-2, 2);
    std::vector<factor> fs;
    for (int n = len(rng); n > 0; --n) {
        factor_kind k = kinds[which(rng)];
        bool is_boost = k == factor_kind::l13 || k == factor_kind::l14 || k == factor_kind::l23 || k == factor_kind::l24;
        fs.push_back({k, is_boost ? rapidity(rng) : angle(rng)});
    }
    return fs;
}

// The inverse list: reversed, each value negated.
inline std::vector<factor> inverse_factors(const std::vector<factor>& fs)
{
    std::vector<factor> r(fs.rbegin(), fs.rend());
    for (factor& f : r) f.value = -f.value;
    return r;
}

inline std::vector<factor> concat(std::vector<factor> a, const std::vector<factor>& b)
{
    a.insert(a.end(), b.begin(), b.end());
    return a;
}

inline double max_entry(const mat4& a)
{
    double m = 0;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) m = std::fmax(m, std::fabs(a[i][j]));
    return m;
}

// The closed causal past / future of O, read off the unwrapped angle: everything at angle
// beyond pi/2, and nearer than that whatever is timelike or null from O (x3 <= 1).
inline bool in_past(const event& e) { return e.angle < 0 && (e.angle <= -std::numbers::pi / 2 || e.x[3] <= 1); }
inline bool in_future(const event& e) { return e.angle > 0 && (e.angle >= std::numbers::pi / 2 || e.x[3] <= 1); }

// The worldline F1...Fn M^t O: the oracle's image of O, then on along P M^s O (P the product
// matrix) in small unwrapped steps; F's lift maps the path M^s O to exactly this path.
struct worldline {
    mat4 p;
    event start;

    explicit worldline(const std::vector<factor>& fs) : p(math::product_matrix(fs)), start(image(fs)) {}

    // From the event e at proper time s0 on to s1.
    event walk(event e, double s0, double s1, int depth = 0) const
    {
        int steps = 1 + static_cast<int>(std::fabs(s1 - s0) / 0.02);
        for (int k = 0; k < steps; ++k) {
            double a = s0 + (s1 - s0) * k / steps, b = s0 + (s1 - s0) * (k + 1) / steps;
            vec4 q = p * (math::time_rotation(b) * math::ads_origin);
            double d = small_turn(e.x, q);
            if (std::fabs(d) > 0.05 && depth < 40) {
                e = walk(e, a, b, depth + 1);
                continue;
            }
            add_turn(e, q, d);
        }
        return e;
    }
    event at(double t) const { return walk(start, 0, t); }

    // The last t in [lo, hi] where pred holds, pred being true up to some t and false after:
    // a scan in short steps, then bisection inside the bracket.
    template <class Pred>
    double last_true(Pred pred, double lo, double hi) const
    {
        event e = at(lo);
        double s = lo;
        while (s < hi) {
            double next = std::fmin(hi, s + 0.02);
            event f = walk(e, s, next);
            if (!pred(f)) break;
            e = f;
            s = next;
        }
        double a = s, b = std::fmin(hi, s + 0.02);
        for (int i = 0; i < 60; ++i) {
            double mid = 0.5 * (a + b);
            event m = walk(e, a, mid);
            if (pred(m)) {
                e = m;
                a = mid;
            } else {
                b = mid;
            }
        }
        return 0.5 * (a + b);
    }

    // The present crossing: the angle grows, by less than pi within pi of proper time, so the
    // root lies within pi of -angle(0).
    double present_time() const
    {
        return last_true([](const event& e) { return e.angle < 0; }, -start.angle - 4, -start.angle + 4);
    }
    // The cone crossings, within pi of the present crossing.
    double past_cone_time() const
    {
        double t0 = present_time();
        return last_true([](const event& e) { return in_past(e); }, t0 - 4, t0);
    }
    double future_cone_time() const
    {
        double t0 = present_time();
        return last_true([](const event& e) { return !in_future(e); }, t0, t0 + 4);
    }
};

// Largest entry difference relative to the size of the entries.
inline double matrix_gap(const mat4& a, const mat4& b)
{
    double gap = 0, size = 1;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
            gap = std::fmax(gap, std::fabs(a[i][j] - b[i][j]));
            size = std::fmax(size, std::fabs(b[i][j]));
        }
    return gap / size;
}

inline double point_gap(const vec4& a, const vec4& b)
{
    double gap = 0, size = 1;
    for (int i = 0; i < 4; ++i) {
        gap = std::fmax(gap, std::fabs(a[i] - b[i]));
        size = std::fmax(size, std::fabs(b[i]));
    }
    return gap / size;
}

}  // namespace oracle
