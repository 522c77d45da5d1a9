// Reading and writing the small text files of sysfs and configfs.
#pragma once

#include <string>
#include <vector>

namespace guest {

// Writes text to an existing file in one write(); false on any error.
bool write_file(const std::string& path, const std::string& text);

// The file's first line without its newline and trailing blanks; "" when unreadable.
std::string read_line(const std::string& path);

// Names in directory dir starting with prefix (unsorted); empty when dir is missing.
std::vector<std::string> entries_starting(const std::string& dir, const std::string& prefix);

}  // namespace guest
