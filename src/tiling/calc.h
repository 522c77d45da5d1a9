// The rhcalc commands of the tessellation: "tile ball", "tile walk", "tile locate".
//
//   tile ball N          -> N+1 integers: tiles at each tile distance 0..N from the origin tile
//   tile walk k1 ... kn  -> D ID: the first step crosses edge 0 of the origin tile, each later one
//                           edge (entry + k) mod 7 (k = 0..6, 0 goes back); D is the distance of
//                           the last tile from the origin tile, ID its address
//   tile locate F ...    -> D ID y1 y2 y3 y4 h: the tile containing F(O) (F a list of AdS factors
//                           NAME:value as in "ads point") and the point relative to its frame
//
// One calculator keeps one tessellation for the whole session, so later commands reuse the
// tiles earlier ones generated; addresses do not depend on that order.
#pragma once

#include <string>

#include "tiling/tessellation.h"

namespace tiling {

class calculator {
public:
    // Answers one line that starts with the word "tile": the one output line, without the
    // newline; a bad line gives "error: <reason>".
    std::string run(const std::string& line);

private:
    tessellation tiles_;
};

}  // namespace tiling
