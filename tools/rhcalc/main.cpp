// rhcalc: the spacetime core on the command line, one command a line (see math/calc.h, tiling/calc.h).
#include <cstdio>
#include <iostream>
#include <string>

#include "math/calc.h"
#include "tiling/calc.h"

int main()
{
    std::string line;
    tiling::calculator tiles;  // one tessellation for the whole run
    while (std::getline(std::cin, line)) {
        std::string out = tiling::calculator::handles(line) ? tiles.run(line) : math::calc_line(line);
        std::fwrite(out.data(), 1, out.size(), stdout);
        std::fputc('\n', stdout);
        std::fflush(stdout);
    }
    return 0;
}
