// Running the programs built beside the test binary (build/ or build/asan/) the way a user or
// a service manager runs them: no terminal anywhere (stdin from /dev/null), stdout and stderr
// captured together, the exit status kept.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <climits>
#include <cstdio>
#include <string>

namespace test_run {

inline std::string beside_tests(const char* name)
{
    char self[PATH_MAX] = {};
    ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
    std::string path(self, n > 0 ? static_cast<std::size_t>(n) : 0);
    return path.substr(0, path.rfind('/') + 1) + name;
}

struct result {
    int status = -1;  // the exit status, -1 if the command could not run or was killed
    std::string out;  // stdout and stderr
};

inline result run(const std::string& command)
{
    result r;
    FILE* p = popen((command + " </dev/null 2>&1").c_str(), "r");
    if (p == nullptr) return r;
    char buf[4096];
    std::size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
    int raw = pclose(p);
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    return r;
}

// build/relhell with `args`, reading no user configuration and keeping its data (scores,
// replays) in `data_dir`.
inline result run_relhell(const std::string& args, const std::string& data_dir)
{
    return run("XDG_CONFIG_HOME=/nonexistent XDG_DATA_HOME=" + data_dir + " " + beside_tests("relhell") + " " + args);
}

}  // namespace test_run
