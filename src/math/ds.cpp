// de Sitter frames relative to the main star, and crossings with the slice and light cones of O.
#include "math/ds.h"

#include <cmath>

namespace math {

namespace {

bool finite(const vec4& x)
{
    for (int i = 0; i < 4; ++i)
        if (!std::isfinite(x[i])) return false;
    return true;
}

double size(const vec4& x) { return std::fmax(std::fmax(std::fabs(x[0]), std::fabs(x[1])), std::fmax(std::fabs(x[2]), std::fabs(x[3]))); }

// A L^t O = cosh t A e2 + sinh t A e3.
vec4 worldline_at(const mat4& a, double t) { return std::cosh(t) * a.column(2) + std::sinh(t) * a.column(3); }

}  // namespace

mat4 ds_wrapped(const ds_frame& f) { return ds_time(f.tb) * f.T; }

mat4 ds_relative(const ds_frame& viewer, const ds_frame& object)
{
    return isometry_inverse(ds_signature, viewer.T) * ds_time(object.tb - viewer.tb) * object.T;
}

// L^{tb} T = L^{tb + d} (L^{-d} T); L^{-d} sends x3 to x3 cosh d - x2 sinh d, which is 0 for
// tanh d = x3 / x2.
std::optional<ds_frame> ds_rebase(const ds_frame& f)
{
    vec4 p = f.T.column(2);
    if (!(std::fabs(p[3]) < std::fabs(p[2]))) return std::nullopt;
    double d = std::atanh(p[3] / p[2]);
    ds_frame r{ds_time(-d) * f.T, f.tb + d};
    r.T[3][2] = 0;
    return r;
}

std::optional<ds_crossing> ds_slice_crossing(const mat4& a)
{
    double q = -a[3][2] / a[3][3];
    if (!(std::fabs(q) < 1)) return std::nullopt;
    double t = std::atanh(q);
    vec4 x = worldline_at(a, t);
    x[3] = 0;
    return ds_crossing{t, x};
}

// a cosh t + b sinh t = 1 with u = e^t: (a + b) u^2 - 2 u + (a - b) = 0, discriminant
// D = 1 - (a + b)(a - b). The roots (1 + sqrt D) / (a + b) and (a - b) / (1 + sqrt D) are the
// same pair written without cancellation. A timelike worldline meets each nappe (x3 < 0 past,
// x3 > 0 future) at most once, so the nappe picks the root; a worldline through O meets both
// at the vertex.
std::optional<ds_crossing> ds_cone_crossing(const mat4& a, ds_cone which)
{
    double pa = a[2][2], pb = a[2][3];
    double disc = 1 - (pa + pb) * (pa - pb);
    if (disc < 0 && disc > -1e-12) disc = 0;  // a worldline through O, up to rounding
    if (!(disc >= 0)) return std::nullopt;
    double root = 1 + std::sqrt(disc);
    double us[2] = {root / (pa + pb), (pa - pb) / root};
    for (double u : us) {
        if (!(u > 0) || !std::isfinite(u)) continue;
        double t = std::log(u);
        vec4 x = worldline_at(a, t);
        if (!finite(x) || std::fabs(x[2] - 1) > 1e-9 * std::fmax(1.0, size(x))) continue;
        // O itself (x3 = 0) is the vertex of both nappes.
        if (which == ds_cone::past ? x[3] <= 0 : x[3] >= 0) return ds_crossing{t, x};
    }
    return std::nullopt;
}

std::optional<ds_crossing> ds_light_crossing(const mat4& a)
{
    double den = a[3][0] + a[3][3];
    double t = -a[3][2] / den;
    if (den == 0 || !std::isfinite(t)) return std::nullopt;
    vec4 x = a.column(2) + t * (a.column(0) + a.column(3));
    x[3] = 0;
    return ds_crossing{t, x};
}

void ds_renormalise(mat4& a) { renormalise(ds_signature, a, {2, 3, 0, 1}); }

}  // namespace math
