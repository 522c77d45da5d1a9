// Long products stay isometries: 10^6 random compositions with renormalisation on a fixed
// schedule keep g(x, x) at -1 (AdS) / +1 (dS) within 1e-12.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "math/ads.h"
#include "math/ds.h"
#include "math/factor.h"

using namespace math;

namespace {

constexpr int compositions = 1000000;
constexpr int renormalise_every = 64;

// Small steps as in play: clock ticks, turns and thrusts.
std::vector<shift_matrix> ads_steps()
{
    std::mt19937_64 rng(31);
    std::uniform_real_distribution<double> tick(-0.3, 0.3), thrust(-1e-3, 1e-3);
    std::vector<shift_matrix> steps;
    for (int i = 0; i < 16; ++i) {
        steps.push_back(factor_lift({factor_kind::m, tick(rng)}));
        steps.push_back(factor_lift({factor_kind::r34, tick(rng)}));
        steps.push_back(factor_lift({factor_kind::r12, tick(rng)}));
        steps.push_back(factor_lift({i % 2 ? factor_kind::l13 : factor_kind::l23, thrust(rng)}));
    }
    return steps;
}

std::vector<mat4> ds_steps()
{
    std::mt19937_64 rng(32);
    std::uniform_real_distribution<double> tick(-0.3, 0.3), thrust(-0.05, 0.05);
    std::vector<mat4> steps;
    for (int i = 0; i < 16; ++i) {
        steps.push_back(factor_matrix(factor_kind::l34, tick(rng)));
        steps.push_back(factor_matrix(factor_kind::r12, tick(rng)));
        steps.push_back(factor_matrix(i % 2 ? factor_kind::r13 : factor_kind::r23, tick(rng)));
        steps.push_back(factor_matrix(i % 2 ? factor_kind::l14 : factor_kind::l24, thrust(rng)));
    }
    return steps;
}

// de Sitter space pushes everything away from the star (its static patch is unstable), so a
// random walk escapes within a few steps; re-anchor as the game does when the object strays,
// by changes of the reference frame on the left: a rotation of the sphere puts the position
// over the star, star time moves into tb, and a boost at O brings the velocity back to rest.
void ds_reanchor(ds_frame& f)
{
    vec4 p = f.T.column(2);
    if (p[2] > 0.9 && std::fabs(p[3]) < 0.3 && f.T[3][3] < 1.5) return;
    mat4 turn = rotation(0, 1, -std::atan2(p[1], p[0])) * rotation(2, 0, -std::atan2(std::hypot(p[0], p[1]), p[2]));
    f.T = isometry_inverse(ds_signature, turn) * f.T;
    if (std::optional<ds_frame> r = ds_rebase(f)) f = *r;
    f.T = isometry_inverse(ds_signature, slice_translation(f.T.column(3))) * f.T;
}

}  // namespace

TEST(MathDrift, AdsMillionCompositionsStayOnTheHyperboloid)
{
    std::vector<shift_matrix> steps = ads_steps();
    std::mt19937_64 rng(33);
    std::uniform_int_distribution<size_t> pick(0, steps.size() - 1);
    shift_matrix a;
    double worst = 0;
    for (int n = 1; n <= compositions; ++n) {
        a = compose(a, steps[pick(rng)]);
        // Re-anchor, as the map does with tiles: a left translation commutes with M^h, so
        // undoing the one to T O puts the object back on O's worldline.
        if (a.T[3][3] > 1.1) a = compose(lift(isometry_inverse(ads_signature, left_translation(a.T.column(3)))), a);
        if (n % renormalise_every == 0) {
            renormalise(a);
            double d = drift(a);
            worst = std::isfinite(d) ? std::fmax(worst, d) : 1;
        }
    }
    EXPECT_LT(worst, 1e-12);
    vec4 o = a.T.column(3);
    EXPECT_NEAR(inner(ads_signature, o, o), -1, 1e-12);
}

TEST(MathDrift, DsMillionCompositionsStayOnTheHyperboloid)
{
    std::vector<mat4> steps = ds_steps();
    std::mt19937_64 rng(34);
    std::uniform_int_distribution<size_t> pick(0, steps.size() - 1);
    ds_frame f;
    double worst = 0;
    for (int n = 1; n <= compositions; ++n) {
        f.T = f.T * steps[pick(rng)];
        ds_reanchor(f);
        if (n % renormalise_every == 0) {
            ds_renormalise(f.T);
            vec4 o = f.T.column(2);
            double d = std::fmax(std::fabs(inner(ds_signature, o, o) - 1), isometry_error(ds_signature, f.T));
            worst = std::isfinite(d) ? std::fmax(worst, d) : 1;
        }
    }
    EXPECT_LT(worst, 1e-12);
    EXPECT_NE(f.tb, 0);
}
