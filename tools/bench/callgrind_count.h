// Instructions counted by callgrind in one run of a benchmark under valgrind: the figure that
// does not move with the load of a shared machine and carries over to a Raspberry Pi. The
// benchmark marks what is measured with callgrind's client requests; `when_off` is the
// valgrind option that leaves the rest out ("--collect-atstart=no" for
// CALLGRIND_TOGGLE_COLLECT, "--instr-atstart=no" for CALLGRIND_START_INSTRUMENTATION).
#pragma once

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

namespace bench {

// The total callgrind reports for `program args`, or -1 when valgrind is missing or the run
// fails.
inline double callgrind_instructions(const std::string& when_off, const std::string& program, const std::string& args)
{
    std::string cmd = "valgrind --tool=callgrind " + when_off + " --callgrind-out-file=/dev/null " + program + " " +
                      args + " 2>&1";
    FILE* pipe = popen(cmd.c_str(), "r");
    if (!pipe) return -1;
    char line[512];
    double collected = -1;
    while (std::fgets(line, sizeof line, pipe)) {
        const char* at = std::strstr(line, "Collected : ");
        if (at) collected = std::atof(at + 12);
    }
    if (pclose(pipe) != 0) return -1;
    return collected;
}

}  // namespace bench
