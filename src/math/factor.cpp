// Named one-parameter factors and their products, wrapped and lifted to the AdS cover.
#include "math/factor.h"

#include <array>

namespace math {

namespace {

struct factor_entry {
    std::string_view name;
    factor_kind kind;
    int i, j;  // code indices of the plane
    bool is_boost;
    bool in_ads, in_ds;
};

constexpr std::array<factor_entry, 10> factor_table{{
    {"R12", factor_kind::r12, 0, 1, false, true, true},
    {"R13", factor_kind::r13, 0, 2, false, false, true},
    {"R23", factor_kind::r23, 1, 2, false, false, true},
    {"R34", factor_kind::r34, 2, 3, false, true, false},
    {"L13", factor_kind::l13, 0, 2, true, true, false},
    {"L14", factor_kind::l14, 0, 3, true, true, true},
    {"L23", factor_kind::l23, 1, 2, true, true, false},
    {"L24", factor_kind::l24, 1, 3, true, true, true},
    {"L34", factor_kind::l34, 2, 3, true, false, true},
    {"M", factor_kind::m, 0, 0, false, true, false},
}};

const factor_entry& entry(factor_kind kind)
{
    for (const factor_entry& e : factor_table)
        if (e.kind == kind) return e;
    return factor_table[0];
}

}  // namespace

std::optional<factor_kind> factor_by_name(space where, std::string_view name)
{
    for (const factor_entry& e : factor_table)
        if (e.name == name && (where == space::ads ? e.in_ads : e.in_ds)) return e.kind;
    return std::nullopt;
}

std::string_view factor_name(factor_kind kind) { return entry(kind).name; }

mat4 factor_matrix(factor_kind kind, double a)
{
    if (kind == factor_kind::m) return time_rotation(a);
    const factor_entry& e = entry(kind);
    return e.is_boost ? boost(e.i, e.j, a) : rotation(e.i, e.j, a);
}

shift_matrix factor_lift(const factor& f)
{
    switch (f.kind) {
    case factor_kind::m: return time_shift(f.value);
    case factor_kind::r34: return ship_clock(f.value);
    default: return lift(factor_matrix(f.kind, f.value));
    }
}

mat4 product_matrix(const std::vector<factor>& fs)
{
    mat4 p = mat4::identity();
    for (const factor& f : fs) p = p * factor_matrix(f.kind, f.value);
    return p;
}

shift_matrix product_lift(const std::vector<factor>& fs)
{
    shift_matrix p;
    for (const factor& f : fs) p = compose(p, factor_lift(f));
    return p;
}

}  // namespace math
