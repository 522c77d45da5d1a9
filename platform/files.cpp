// The file store on a POSIX file system: whole-file reads and crash-safe
// replacement (write a temporary in the same directory, fsync it, rename it
// over the target, fsync the directory so the rename itself is durable).
//
// Depends on: open/read/write/fsync/rename/mkdir only. Restores nothing on
// exit; a temporary left by a crash is named PATH.tmp.PID and is harmless.
#include <cerrno>
#include <cstring>
#include <string>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "host/files.h"

namespace platform {
namespace {

std::string failure(const std::string& path, const char* what)
{
    return path + ": " + what + ": " + std::strerror(errno);
}

std::string parent_dir(const std::string& path)
{
    auto slash = path.find_last_of('/');
    if (slash == std::string::npos) return ".";
    if (slash == 0) return "/";
    return path.substr(0, slash);
}

// Writes all of `data`, retrying short writes and EINTR.
bool write_all(int fd, std::string_view data)
{
    while (!data.empty()) {
        ssize_t n = ::write(fd, data.data(), data.size());
        if (n < 0) {
            if (errno == EINTR) continue;
            return false;
        }
        data.remove_prefix(static_cast<std::size_t>(n));
    }
    return true;
}

std::string sync_dir(const std::string& dir)
{
    int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) return failure(dir, "open directory");
    bool ok = ::fsync(fd) == 0;
    std::string error = ok ? std::string() : failure(dir, "fsync directory");
    ::close(fd);
    return error;
}

class posix_files final : public host::file_store {
public:
    host::read_result read(const std::string& path) override
    {
        host::read_result result;
        int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
        if (fd < 0) {
            result.status = errno == ENOENT ? host::read_status::missing : host::read_status::failed;
            result.error = failure(path, "open");
            return result;
        }
        char buffer[65536];
        for (;;) {
            ssize_t n = ::read(fd, buffer, sizeof buffer);
            if (n < 0 && errno == EINTR) continue;
            if (n < 0) {
                result.error = failure(path, "read");
                ::close(fd);
                return result;
            }
            if (n == 0) break;
            result.data.append(buffer, static_cast<std::size_t>(n));
        }
        ::close(fd);
        result.status = host::read_status::ok;
        return result;
    }

    std::string write_atomic(const std::string& path, std::string_view data) override
    {
        std::string temp = path + ".tmp." + std::to_string(::getpid());
        int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
        if (fd < 0) return failure(temp, "create");
        if (!write_all(fd, data) || ::fsync(fd) != 0) {
            std::string error = failure(temp, "write");
            ::close(fd);
            ::unlink(temp.c_str());
            return error;
        }
        if (::close(fd) != 0) {
            std::string error = failure(temp, "close");
            ::unlink(temp.c_str());
            return error;
        }
        if (::rename(temp.c_str(), path.c_str()) != 0) {
            std::string error = failure(path, "rename");
            ::unlink(temp.c_str());
            return error;
        }
        return sync_dir(parent_dir(path));
    }

    std::string rename(const std::string& from, const std::string& to) override
    {
        if (::rename(from.c_str(), to.c_str()) != 0) return failure(from, "rename");
        return sync_dir(parent_dir(to));
    }

    std::string make_dirs(const std::string& dir) override
    {
        for (std::size_t i = 1; i <= dir.size(); ++i) {
            if (i != dir.size() && dir[i] != '/') continue;
            std::string prefix = dir.substr(0, i);
            if (::mkdir(prefix.c_str(), 0755) != 0 && errno != EEXIST) return failure(prefix, "mkdir");
        }
        struct stat info;
        if (::stat(dir.c_str(), &info) != 0) return failure(dir, "stat");
        if (!S_ISDIR(info.st_mode)) return dir + ": not a directory";
        return {};
    }

    bool exists(const std::string& path) override
    {
        struct stat info;
        return ::stat(path.c_str(), &info) == 0;
    }
};

}  // namespace
}  // namespace platform

host::file_store& host::system_files()
{
    static platform::posix_files files;
    return files;
}
