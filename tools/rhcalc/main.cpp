// rhcalc: the spacetime core on the command line, one command a line (see math/calc.h).
#include <cstdio>
#include <iostream>
#include <string>

#include "math/calc.h"

int main()
{
    std::string line;
    while (std::getline(std::cin, line)) {
        std::string out = math::calc_line(line);
        std::fwrite(out.data(), 1, out.size(), stdout);
        std::fputc('\n', stdout);
        std::fflush(stdout);
    }
    return 0;
}
