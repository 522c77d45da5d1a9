// Device test of access as a plain user: with the device nodes owned as udev's rules own them
// on a Debian system (root:video 0660 for fb and DRM), a user in the group opens them and a
// user outside it gets EACCES. `exec` runs any program that way (the game, later).
//
//   guest-perm selftest
//   guest-perm exec UID GID[,GID...] PROGRAM [ARGS...]    GID list may be "-" for none
#include <fcntl.h>
#include <grp.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "lib/report.h"

namespace {

// Debian's static ids for the groups of the nodes (base-passwd): video 44, input is dynamic
// there, so any id works as long as node and user agree.
constexpr gid_t video_gid = 44;
constexpr uid_t plain_uid = 1000;
constexpr gid_t plain_gid = 1000;

bool drop_to(uid_t uid, gid_t gid, const std::vector<gid_t>& groups) {
    return setgroups(groups.size(), groups.data()) == 0 && setgid(gid) == 0 && setuid(uid) == 0;
}

// errno of open(path, O_RDWR) in a child running as plain_uid with `groups`; 0 on success.
int open_errno_as(const std::string& path, const std::vector<gid_t>& groups) {
    int pipefd[2];
    if (pipe(pipefd) != 0) return -1;
    const pid_t pid = fork();
    if (pid == 0) {
        int err = drop_to(plain_uid, plain_gid, groups) ? 0 : -1;
        if (err == 0) {
            const int fd = open(path.c_str(), O_RDWR | O_CLOEXEC);
            err = fd >= 0 ? 0 : errno;
        }
        if (write(pipefd[1], &err, sizeof err) != sizeof err) _exit(1);
        _exit(0);
    }
    close(pipefd[1]);
    int err = -1;
    if (pid < 0 || read(pipefd[0], &err, sizeof err) != sizeof err) err = -1;
    close(pipefd[0]);
    if (pid > 0) waitpid(pid, nullptr, 0);
    return err;
}

void check_node(const std::string& path) {
    const std::string name = "perm." + path.substr(path.rfind('/') + 1);
    if (!guest::check(chown(path.c_str(), 0, video_gid) == 0 && chmod(path.c_str(), 0660) == 0, name + "-setup",
                      guest::errno_text("chown/chmod " + path)))
        return;
    const int in_group = open_errno_as(path, {video_gid});
    guest::check(in_group == 0, name + "-video-member", "open as uid 1000 in video: " + std::string(std::strerror(in_group)));
    const int outside = open_errno_as(path, {});
    guest::check(outside == EACCES, name + "-non-member-eacces",
                 "open as uid 1000 outside video gave " + std::string(outside == 0 ? "success" : std::strerror(outside)));
}

int exec_as(int argc, char** argv) {
    std::vector<gid_t> groups;
    const std::string list = argv[3];
    if (list != "-")
        for (std::size_t at = 0; at < list.size();) {
            const std::size_t comma = list.find(',', at);
            groups.push_back(static_cast<gid_t>(std::stoul(list.substr(at, comma - at))));
            at = comma == std::string::npos ? list.size() : comma + 1;
        }
    const auto uid = static_cast<uid_t>(std::stoul(argv[2]));
    if (!drop_to(uid, uid, groups)) {
        std::perror("guest-perm: dropping privileges");
        return 126;
    }
    execv(argv[4], argv + 4);
    std::fprintf(stderr, "guest-perm: cannot run %s: %s\n", argv[4], std::strerror(errno));
    (void)argc;
    return 127;
}

}  // namespace

int main(int argc, char** argv) {
    const std::string cmd = argc > 1 ? argv[1] : "";
    if (cmd == "selftest" && argc == 2) {
        for (const char* node : {"/dev/fb0", "/dev/dri/card0"})
            if (access(node, F_OK) == 0) check_node(node);
        return guest::exit_status();
    }
    if (cmd == "exec" && argc >= 5) return exec_as(argc, argv);
    std::fprintf(stderr, "usage: guest-perm selftest | exec UID GID[,GID...]|- PROGRAM [ARGS...]\n");
    return 2;
}
