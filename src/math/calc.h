// The rhcalc protocol: one command line in, one answer line out (see README.md, rhcalc).
//
//   ads point F...        y1 y2 y3 y4 h      canonical shift point of F1...Fn applied to O
//   ads inv F...          y1 y2 y3 y4 h      the same for the inverse
//   ads matrix F...       16 entries, h      canonical shift matrix, row-major
//   ads cross F...        t y1 y2 y3 y4 h    F M^t O meets the present slice
//   ads cone-past F...    t y1 y2 y3 y4 h    ... the past light cone of O (or none)
//   ads cone-future F...  t y1 y2 y3 y4 h    ... the future light cone of O (or none)
//   ads light F...        t y1 y2 y3 y4 h    the light ray F (O + t (1,0,1,0)) meets the slice (or none)
//   ads relation F... | G...                 past / future / elsewhere: G(O) seen from F(O)
//   ds point F...         x1 x2 x3 x4        F1...Fn applied to (0,0,1,0)
//   ds cross F...         t x1 x2 x3 x4      F L34^t O meets x4 = 0 (or none)
//   ds cone-past F... / ds cone-future F...  t x1 x2 x3 x4 (or none)
//
// A factor is NAME:value with the paper's indices; numbers are printed with 17 significant
// digits; a bad line gives "error: <reason>".
#pragma once

#include <string>
#include <string_view>

namespace math {

std::string calc_line(std::string_view line);

}  // namespace math
