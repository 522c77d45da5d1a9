// The file store: the only way src/ reads or writes a file (configuration,
// high scores, replays). Implemented for Linux by platform/files.cpp and in
// memory by memory_files.h for tests.
#pragma once

#include <map>
#include <string>
#include <string_view>

namespace host {

enum class read_status { ok, missing, failed };

struct read_result {
    read_status status = read_status::failed;
    std::string data;   // the whole file when status == ok
    std::string error;  // "PATH: reason" when status != ok
};

// Every call is synchronous and reports failure in a one-line message that
// names the path; none throws.
class file_store {
public:
    virtual ~file_store() = default;
    virtual read_result read(const std::string& path) = 0;
    // Replaces `path` so that a crash at any moment leaves either the old or
    // the new contents, never a mixture: temporary file in the same
    // directory, flushed, renamed over the old one, directory flushed.
    // Returns "" on success, else the error.
    virtual std::string write_atomic(const std::string& path, std::string_view data) = 0;
    // Moves a file (e.g. a corrupt table aside). Returns "" or the error.
    virtual std::string rename(const std::string& from, const std::string& to) = 0;
    // Creates `dir` and its missing parents. Returns "" or the error.
    virtual std::string make_dirs(const std::string& dir) = 0;
    virtual bool exists(const std::string& path) = 0;
};

// The machine's file system; implemented in platform/files.cpp.
file_store& system_files();

// Files held in a map: for tests and for headless runs that must not touch
// the disk. Directories always exist.
class memory_files final : public file_store {
public:
    read_result read(const std::string& path) override
    {
        auto it = files.find(path);
        if (it == files.end()) return {read_status::missing, {}, path + ": no such file"};
        return {read_status::ok, it->second, {}};
    }
    std::string write_atomic(const std::string& path, std::string_view data) override
    {
        files[path] = std::string(data);
        return {};
    }
    std::string rename(const std::string& from, const std::string& to) override
    {
        auto it = files.find(from);
        if (it == files.end()) return from + ": no such file";
        files[to] = std::move(it->second);
        files.erase(from);
        return {};
    }
    std::string make_dirs(const std::string&) override { return {}; }
    bool exists(const std::string& path) override { return files.count(path) != 0; }

    std::map<std::string, std::string> files;
};

}  // namespace host
