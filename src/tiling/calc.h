// The rhcalc commands of the tessellation: "tile ball", "tile walk", "tile locate".
//
//   tile ball N          -> N+1 integers: tiles at each tile distance 0..N from the origin tile
//   tile walk k1 ... kn  -> D ID: n steps from the origin tile; the first crosses edge 0 of the
//                           origin tile (k1 must be 0..6 but does not change it), step m > 1
//                           crosses edge (entry + km) mod 7, entry being the edge just entered
//                           by (k = 0 goes back); D is the distance of the last tile from the
//                           origin tile, ID its address (equal exactly for the same tile)
//   tile locate F ...    -> D ID y1 y2 y3 y4 h: the tile containing F(O) (F a list of AdS factors
//                           NAME:value as in "ads point") and the point relative to its frame
//
// One calculator keeps one tessellation for the whole run, so later commands reuse the
// tiles earlier ones generated; addresses do not depend on that order.
#pragma once

#include <string>

#include "tiling/tessellation.h"

namespace tiling {

class calculator {
public:
    // Whether the line is a tile command (its first word is "tile").
    static bool handles(const std::string& line);

    // Answers one line that starts with the word "tile": the one output line, without the
    // newline; a bad line gives "error: <reason>".
    std::string run(const std::string& line);

private:
    tessellation tiles_;
};

}  // namespace tiling
