// rhcalc: the spacetime core on the command line, one command a line.
#include <cstdio>
#include <iostream>
#include <string>

int main()
{
    std::string line;
    while (std::getline(std::cin, line)) std::printf("error: unknown command\n");
    return 0;
}
