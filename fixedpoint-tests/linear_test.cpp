// The pseudo-Euclidean linear algebra of src/math/linear.h.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "math/linear.h"

using namespace math;

TEST(Linear, RotationAndBoostFollowThePaper)
{
    // R^a_ij: x_i <- x_i cos a + x_j sin a, x_j <- x_j cos a - x_i sin a
    vec4 x{{1, 2, 3, 4}};
    vec4 r = rotation(0, 1, 0.3) * x;
    EXPECT_DOUBLE_EQ(r[0], 1 * std::cos(0.3) + 2 * std::sin(0.3));
    EXPECT_DOUBLE_EQ(r[1], 2 * std::cos(0.3) - 1 * std::sin(0.3));
    // L^a_ij: x_i <- x_i cosh a + x_j sinh a, x_j <- x_j cosh a + x_i sinh a
    vec4 l = boost(0, 2, 0.7) * x;
    EXPECT_DOUBLE_EQ(l[0], 1 * std::cosh(0.7) + 3 * std::sinh(0.7));
    EXPECT_DOUBLE_EQ(l[2], 3 * std::cosh(0.7) + 1 * std::sinh(0.7));
    EXPECT_EQ(l[1], 2);
    EXPECT_EQ(l[3], 4);
}

TEST(Linear, IsometryInverseUndoesTheProduct)
{
    mat4 a = rotation(0, 1, 0.4) * boost(0, 2, 1.3) * rotation(2, 3, 2.0) * boost(1, 3, -0.8);
    EXPECT_LT(isometry_error(ads_signature, a), 1e-12);
    mat4 p = isometry_inverse(ads_signature, a) * a;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) EXPECT_NEAR(p[i][j], i == j ? 1 : 0, 1e-12);
}

TEST(Linear, RenormaliseRestoresTheSignature)
{
    mat4 a = boost(0, 3, 0.5) * rotation(0, 1, 0.2);
    a[0][0] += 1e-6;
    a[2][3] -= 2e-6;
    EXPECT_GT(isometry_error(ds_signature, a), 1e-7);
    renormalise(ds_signature, a, {2, 3, 0, 1});
    EXPECT_LT(isometry_error(ds_signature, a), 1e-14);
}

// The matrix product sums each entry as 0 + a_i0 b_0j + ... + a_i3 b_3j in that order: bit for
// bit the plain loop over k, signed zeros included (the view and the simulation depend on it).
TEST(Linear, TheProductRoundsAsThePlainLoop)
{
    std::uint64_t state = 12345;
    auto next = [&] {
        state = state * 6364136223846793005ull + 1442695040888963407ull;
        int pick = static_cast<int>(state >> 60);
        if (pick == 0) return 0.0;
        if (pick == 1) return -0.0;
        return std::ldexp(static_cast<double>(state >> 11) / 9007199254740992.0 - 0.5, static_cast<int>(pick) - 8);
    };
    for (int trial = 0; trial < 2000; ++trial) {
        mat4 a, b;
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j) a[i][j] = next(), b[i][j] = next();
        mat4 p = a * b;
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j) {
                double sum = 0;
                for (int k = 0; k < 4; ++k) sum += a[i][k] * b[k][j];
                EXPECT_EQ(std::signbit(p[i][j]), std::signbit(sum));
                EXPECT_EQ(p[i][j], sum) << trial;
            }
    }
}
