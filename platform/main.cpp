// main(): parses the command line and starts the game on a Linux machine.
#include <cstdio>
#include <cstring>

#include "version.h"

namespace {

void print_usage(std::FILE* to)
{
    std::fprintf(to,
                 "usage: relhell [--version] [--help]\n"
                 "  --version   print the version and exit\n"
                 "  --help      print this text and exit\n");
}

}  // namespace

int main(int argc, char** argv)
{
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--version") == 0) {
            std::printf("%s %s\n", rh::program_name, rh::version);
            return 0;
        }
        if (std::strcmp(argv[i], "--help") == 0) {
            print_usage(stdout);
            return 0;
        }
        std::fprintf(stderr, "relhell: unknown option '%s'\n", argv[i]);
        print_usage(stderr);
        return 2;
    }
    std::printf("%s %s\n", rh::program_name, rh::version);
    print_usage(stdout);
    return 0;
}
