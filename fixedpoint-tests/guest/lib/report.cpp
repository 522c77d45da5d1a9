// Countable results of the device tests.
#include "report.h"

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace guest {

namespace {
int passed = 0;
int failed = 0;
}  // namespace

bool check(bool ok, const std::string& name, const std::string& why_not) {
    if (ok) {
        ++passed;
        std::printf("PASS %s\n", name.c_str());
    } else {
        ++failed;
        std::printf("FAIL %s: %s\n", name.c_str(), why_not.empty() ? "check failed" : why_not.c_str());
    }
    std::fflush(stdout);
    return ok;
}

int exit_status() { return failed == 0 && passed > 0 ? 0 : 1; }

std::string errno_text(const std::string& what) { return what + ": " + std::strerror(errno); }

}  // namespace guest
