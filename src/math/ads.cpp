// Shift points and shift matrices of the AdS universal cover (see ads.h for the conventions).
//
// Why the shifts come out exact. Write a shift as k pi + r with |r| <= pi/2; M^(k pi) is central,
// so only j(T) applied to an event q = M^r j(y) (y in S, T O in S) needs care. q lies in the slab
// |theta| <= pi/2 between the sheets theta = -pi/2 and theta = pi/2, and those sheets are the
// points at proper time pi/2 before / after O on timelike geodesics. j(T) maps them to the points
// at proper time pi/2 around T O, whose angles lie in (-pi, 0) and (0, pi) (timelike geodesics
// from any event refocus after exactly pi, with the angle grown by exactly pi). So the angle of
// j(T) q lies in (-pi, pi). We compute it as a continuous sum of two turns, never reading the
// principal value near its cut: along the image of a geodesic segment, the (x3, x2) components
// are a positive multiple of a straight segment of the plane (a cosh s + b sinh s ~ a + tanh(s) b,
// a cos s + b sin s ~ a + tan(s) b for |s| < pi/2) that misses the origin (x2^2 + x3^2 >= 1), so
// the angle it sweeps is the principal signed angle between its ends. The path is O -> y along S,
// then y -> M^r y along a timelike geodesic; the sum picks the branch of the principal angle.
#include "math/ads.h"

#include <cmath>

namespace math {

namespace {

constexpr double pi_hi = 3.141592653589793116;       // the double nearest pi
constexpr double pi_lo = 1.2246467991473532072e-16;  // pi - pi_hi
constexpr double half_pi = 1.5707963267948966192;
constexpr double two_pi = 6.2831853071795864769;

// Moves whole half turns out of rest until |rest| <= pi/2.
shift normalised(std::int64_t k, double r)
{
    if (!std::isfinite(r)) return {k, r};
    if (std::fabs(r) > 8) {
        shift s = shift::of(r);
        return {k + s.half_turns, s.rest};
    }
    while (r > half_pi) {
        r = (r - pi_hi) - pi_lo;
        ++k;
    }
    while (r < -half_pi) {
        r = (r + pi_hi) + pi_lo;
        --k;
    }
    return {k, r};
}

// theta(x) = atan2(x2, x3), principal.
double angle_of(const vec4& x) { return std::atan2(x[2], x[3]); }

// Signed angle from the (x3, x2) vector of a to that of b, in (-pi, pi].
double turn(const vec4& a, const vec4& b)
{
    double cross = a[3] * b[2] - a[2] * b[3];
    double dot = a[3] * b[3] + a[2] * b[2];
    return std::atan2(cross, dot);
}

// M^{-phi} applied on the left: rows (0,1) and (2,3) both rotated back by phi.
void unshift_rows(mat4& a, double phi)
{
    double c = std::cos(phi), s = std::sin(phi);
    for (int col = 0; col < 4; ++col) {
        double r0 = a[0][col], r1 = a[1][col], r2 = a[2][col], r3 = a[3][col];
        a[0][col] = c * r0 - s * r1;
        a[1][col] = c * r1 + s * r0;
        a[2][col] = c * r2 - s * r3;
        a[3][col] = c * r3 + s * r2;
    }
}

// M^{-phi} x for a point; the result lies in S, so x2 is set to 0 exactly.
vec4 unshift_point(const vec4& x, double phi)
{
    double c = std::cos(phi), s = std::sin(phi);
    return {{c * x[0] - s * x[1], c * x[1] + s * x[0], 0, std::hypot(x[2], x[3])}};
}

// A whole number of full turns, as a shift: 2 n pi (none when the input was not finite).
shift full_turns(double n) { return {std::fabs(n) < 1e18 ? 2 * static_cast<std::int64_t>(n) : 0, 0}; }

// The unwrapped angle of j(T) applied to the event M^r j(y) (y in S, |r| <= pi/2), given the
// point x = T M^r y: principal(T O) + turn(T O, T y) + turn(T y, x).
double lifted_angle(const mat4& t, const vec4& y, const vec4& x)
{
    vec4 a = t.column(3);
    vec4 b = t * y;
    double start = a[2] == 0 && a[3] > 0 ? 0 : angle_of(a);
    return start + turn(a, b) + turn(b, x);
}

// The canonical event for the point x whose unwrapped angle is known to be base + psi, where
// psi is exact up to rounding: principal angle for the coordinates, psi for the branch.
shift_point settle(const vec4& x, const shift& base, double psi)
{
    double phi = angle_of(x);
    double n = std::nearbyint((psi - phi) / two_pi);
    return {unshift_point(x, phi), base + shift::of(phi) + full_turns(n)};
}

shift_matrix settle(mat4 w, const shift& base, double psi)
{
    double phi = angle_of(w.column(3));
    double n = std::nearbyint((psi - phi) / two_pi);
    double r = std::hypot(w[2][3], w[3][3]);
    unshift_rows(w, phi);
    w[2][3] = 0;
    w[3][3] = r;
    return {w, base + shift::of(phi) + full_turns(n)};
}

bool in_slice(const vec4& y) { return y[2] == 0 && y[3] > 0; }

}  // namespace

shift shift::of(double h)
{
    double k = std::nearbyint(h / pi_hi);
    if (!(std::fabs(k) < 1e18)) return {0, h};  // not finite, or beyond any use: left as it is
    double r = std::fma(-k, pi_hi, h);
    r = std::fma(-k, pi_lo, r);
    return normalised(static_cast<std::int64_t>(k), r);
}

double shift::value() const
{
    double k = static_cast<double>(half_turns);
    return std::fma(k, pi_hi, std::fma(k, pi_lo, rest));
}

shift operator+(const shift& a, const shift& b) { return normalised(a.half_turns + b.half_turns, a.rest + b.rest); }
shift operator-(const shift& a) { return {-a.half_turns, -a.rest}; }
shift operator-(const shift& a, const shift& b) { return a + -b; }

mat4 time_rotation(double r)
{
    double c = std::cos(r), s = std::sin(r);
    mat4 m;
    m[0][0] = c;
    m[0][1] = s;
    m[1][0] = -s;
    m[1][1] = c;
    m[2][2] = c;
    m[2][3] = s;
    m[3][2] = -s;
    m[3][3] = c;
    return m;
}

mat4 time_rotation(const shift& r)
{
    double sign = r.half_turns % 2 == 0 ? 1.0 : -1.0;
    return sign * time_rotation(r.rest);
}

shift_point canonical(const vec4& x, const shift& h)
{
    double phi = angle_of(x);
    return {unshift_point(x, phi), h + shift::of(phi)};
}

shift_matrix canonical(const mat4& t, const shift& h) { return settle(t, h, angle_of(t.column(3))); }

vec4 wrapped(const shift_point& p) { return time_rotation(p.h) * p.y; }
mat4 wrapped(const shift_matrix& a) { return time_rotation(a.h) * a.T; }

// (T1, h1)(T2, h2) = M^h1 j(T1) M^(k pi) M^r j(T2) with h2 = k pi + r: M^(k pi) is central and
// its sign cancels between the matrix and the shift, so the matrix is M^-psi T1 M^r T2 and the
// shift h1 + k pi + psi, psi the lifted angle of T1 M^r T2 O.
shift_matrix compose(const shift_matrix& a, const shift_matrix& b)
{
    shift_matrix bc = in_slice(b.T.column(3)) ? b : canonical(b.T, b.h);
    mat4 right = bc.h.rest == 0 ? bc.T : time_rotation(bc.h.rest) * bc.T;
    mat4 w = a.T * right;
    double psi = lifted_angle(a.T, bc.T.column(3), w.column(3));
    return settle(w, a.h + shift{bc.h.half_turns, 0}, psi);
}

shift_point apply(const shift_matrix& a, const shift_point& p)
{
    shift_point pc = in_slice(p.y) ? p : canonical(p.y, p.h);
    vec4 x = a.T * (time_rotation(pc.h.rest) * pc.y);
    double psi = lifted_angle(a.T, pc.y, x);
    return settle(x, a.h + shift{pc.h.half_turns, 0}, psi);
}

// (M^h j(T))^-1 = j(T)^-1 M^-h. j(T)^-1 lifts T^-1 and takes j(T) O back to O at angle 0;
// j(T^-1) lifts T^-1 too, so the two differ by the full turns that j(T^-1) gives j(T) O.
shift_matrix inverse(const shift_matrix& a)
{
    shift_matrix back = lift(isometry_inverse(ads_signature, a.T));
    shift_point there = canonical(a.T.column(3));
    shift_point home = apply(back, there);
    double n = std::nearbyint(home.h.value() / two_pi);
    back.h = back.h - full_turns(n);
    return compose(back, time_shift(-a.h));
}

shift_matrix time_shift(const shift& t) { return {mat4::identity(), t}; }

shift_matrix ship_clock(const shift& t)
{
    // R^{-t}_12 with t = k pi + r: R^{-k pi}_12 is (-1)^k on the (x0, x1) block, exactly.
    mat4 m = rotation(0, 1, -t.rest);
    if (t.half_turns % 2 != 0)
        for (int i = 0; i < 2; ++i)
            for (int j = 0; j < 2; ++j) m[i][j] = -m[i][j];
    return {m, t};
}

mat4 slice_translation(const vec4& y)
{
    // [[I + u u^T / (1 + c), u], [u^T, c]] on (x0, x1, x3) with u = (y0, y1), c = y3.
    mat4 m = mat4::identity();
    double c = y[3];
    double u[2] = {y[0], y[1]};
    int idx[2] = {0, 1};
    for (int i = 0; i < 2; ++i) {
        for (int j = 0; j < 2; ++j) m[idx[i]][idx[j]] += u[i] * u[j] / (1 + c);
        m[idx[i]][3] = u[i];
        m[3][idx[i]] = u[i];
    }
    m[3][3] = c;
    return m;
}

mat4 left_translation(const vec4& q)
{
    mat4 m;
    m[0] = {q[3], -q[2], q[1], q[0]};
    m[1] = {q[2], q[3], -q[0], q[1]};
    m[2] = {q[1], -q[0], q[3], q[2]};
    m[3] = {q[0], q[1], -q[2], q[3]};
    return m;
}

shift_point worldline_event(const shift_matrix& a, const shift& t) { return apply(a, {ads_origin, t}); }

void renormalise(shift_matrix& a)
{
    renormalise(ads_signature, a.T, {3, 2, 0, 1});
    a = canonical(a.T, a.h);
}

double drift(const shift_matrix& a)
{
    vec4 o = a.T.column(3);
    double d = std::fmax(std::fabs(inner(ads_signature, o, o) + 1), isometry_error(ads_signature, a.T));
    return std::isfinite(d) && std::isfinite(a.h.rest) ? d : INFINITY;
}

}  // namespace math
