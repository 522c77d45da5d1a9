// Named one-parameter factors (R12:0.5, L13:1, M:3, ...) of the AdS and dS isometry groups.
//
// Names use the paper's indices: R_ij is rotation(i-1, j-1, a) and L_ij is boost(i-1, j-1, a).
// AdS: R12 R34 L13 L14 L23 L24 M (M:t = R34:t R12:t); dS: R12 R13 R23 L14 L24 L34.
// A factor is lifted to the AdS cover along its own path s -> F(s a), s in [0, 1].
#pragma once

#include <optional>
#include <string_view>
#include <vector>

#include "math/ads.h"

namespace math {

enum class space { ads, ds };

enum class factor_kind { r12, r13, r23, r34, l13, l14, l23, l24, l34, m };

struct factor {
    factor_kind kind;
    double value;
};

// The factor with this name in this space, or nothing (e.g. "R13" is not an AdS factor).
std::optional<factor_kind> factor_by_name(space where, std::string_view name);
std::string_view factor_name(factor_kind kind);

// The matrix of R^4 of F(a).
mat4 factor_matrix(factor_kind kind, double a);

// The AdS cover lift of F(a) along its path: R34 and M turn O's angle by a, the others keep
// O at angle 0 (R12, L13, L23 fix O; L14, L24 move it inside S).
shift_matrix factor_lift(const factor& f);

// The product F1 F2 ... Fn: wrapped matrices, or lifted and composed in the cover.
mat4 product_matrix(const std::vector<factor>& fs);
shift_matrix product_lift(const std::vector<factor>& fs);

}  // namespace math
