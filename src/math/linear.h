// Vectors and 4x4 matrices of a pseudo-Euclidean space R^{p,q}, in double.
//
// Coordinates are indexed 0..3 in code; the paper (and rhcalc) counts 1..4,
// so the paper's R^a_{34} is rotation(2, 3, a) here. Matrices act on column
// vectors and A*B applies B first.
#pragma once

#include <array>
#include <cmath>

namespace math {

struct vec4 {
    std::array<double, 4> x{};

    double& operator[](int i) { return x[i]; }
    double operator[](int i) const { return x[i]; }
};

inline vec4 operator+(const vec4& a, const vec4& b) { return {{a[0] + b[0], a[1] + b[1], a[2] + b[2], a[3] + b[3]}}; }
inline vec4 operator-(const vec4& a, const vec4& b) { return {{a[0] - b[0], a[1] - b[1], a[2] - b[2], a[3] - b[3]}}; }
inline vec4 operator*(double s, const vec4& a) { return {{s * a[0], s * a[1], s * a[2], s * a[3]}}; }
inline vec4 operator-(const vec4& a) { return -1.0 * a; }

// The signs sigma_i of g(x, y) = sum sigma_i x_i y_i.
struct signature {
    std::array<int, 4> sign;
};

inline constexpr signature ads_signature{{+1, +1, -1, -1}};  // AdS: g(x, x) = -1
inline constexpr signature ds_signature{{+1, +1, +1, -1}};   // dS:  g(x, x) = +1

// g(a, b) = sum sigma_i a_i b_i
inline double inner(const signature& s, const vec4& a, const vec4& b)
{
    double sum = 0;
    for (int i = 0; i < 4; ++i) sum += s.sign[i] * a[i] * b[i];
    return sum;
}

struct mat4 {
    std::array<std::array<double, 4>, 4> m{};

    std::array<double, 4>& operator[](int r) { return m[r]; }
    const std::array<double, 4>& operator[](int r) const { return m[r]; }

    static mat4 identity()
    {
        mat4 r;
        for (int i = 0; i < 4; ++i) r[i][i] = 1;
        return r;
    }
    vec4 column(int c) const { return {{m[0][c], m[1][c], m[2][c], m[3][c]}}; }
    void set_column(int c, const vec4& v)
    {
        for (int r = 0; r < 4; ++r) m[r][c] = v[r];
    }
};

// Each entry is the sum 0 + a_i0 b_0j + a_i1 b_1j + a_i2 b_2j + a_i3 b_3j, in that order (the
// same rounding as a plain loop over k); a whole row is summed at once, so that the compiler
// keeps it in vector registers.
inline mat4 operator*(const mat4& a, const mat4& b)
{
    mat4 r;
    for (int i = 0; i < 4; ++i) {
        std::array<double, 4> row{};
        for (int k = 0; k < 4; ++k)
            for (int j = 0; j < 4; ++j) row[j] += a[i][k] * b[k][j];
        r[i] = row;
    }
    return r;
}

inline vec4 operator*(const mat4& a, const vec4& v)
{
    vec4 r;
    for (int i = 0; i < 4; ++i) r[i] = a[i][0] * v[0] + a[i][1] * v[1] + a[i][2] * v[2] + a[i][3] * v[3];
    return r;
}

inline mat4 operator*(double s, const mat4& a)
{
    mat4 r;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) r[i][j] = s * a[i][j];
    return r;
}

// R^a_ij: x_i <- x_i cos a + x_j sin a, x_j <- x_j cos a - x_i sin a.
// For i, j of equal sign this is an isometry (a rotation).
inline mat4 rotation(int i, int j, double a)
{
    mat4 r = mat4::identity();
    double c = std::cos(a), s = std::sin(a);
    r[i][i] = c;
    r[i][j] = s;
    r[j][i] = -s;
    r[j][j] = c;
    return r;
}

// L^a_ij: x_i <- x_i cosh a + x_j sinh a, x_j <- x_j cosh a + x_i sinh a.
// For i, j of opposite sign this is an isometry (a boost of rapidity a).
inline mat4 boost(int i, int j, double a)
{
    mat4 r = mat4::identity();
    double c = std::cosh(a), s = std::sinh(a);
    r[i][i] = c;
    r[i][j] = s;
    r[j][i] = s;
    r[j][j] = c;
    return r;
}

// The inverse of an isometry M of g: from M^T G M = G (G = diag sigma) it is
// M^-1 = G M^T G, exact and cheap, with no general inversion.
inline mat4 isometry_inverse(const signature& s, const mat4& a)
{
    mat4 r;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) r[i][j] = s.sign[i] * s.sign[j] * a[j][i];
    return r;
}

// Largest |g(M e_i, M e_j) - sigma_i delta_ij|: how far M is from an isometry.
inline double isometry_error(const signature& s, const mat4& a)
{
    double worst = 0;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
            double want = i == j ? s.sign[i] : 0;
            worst = std::fmax(worst, std::fabs(inner(s, a.column(i), a.column(j)) - want));
        }
    return worst;
}

// Gram-Schmidt in the signature: columns are taken in `order`; each has its
// components along the columns already done removed (coefficient g(c, c_j)
// sigma_j, since g(c_j, c_j) = sigma_j) and is then scaled to g(c, c) = sigma.
// The first column in the order keeps its direction, so pass the column that
// holds the object's position (M O) first. Deterministic: the same input gives
// the same bits, so it may run on a fixed tick schedule inside the simulation.
inline void renormalise(const signature& s, mat4& a, const std::array<int, 4>& order)
{
    for (int k = 0; k < 4; ++k) {
        int c = order[k];
        vec4 col = a.column(c);
        for (int j = 0; j < k; ++j) {
            vec4 prev = a.column(order[j]);
            col = col - (inner(s, col, prev) * s.sign[order[j]]) * prev;
        }
        double n = inner(s, col, col);
        col = (1.0 / std::sqrt(std::fabs(n))) * col;
        a.set_column(c, col);
    }
}

}  // namespace math
