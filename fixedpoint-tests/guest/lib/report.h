// Countable results of the device tests: one "PASS name" or "FAIL name: why" line per check.
#pragma once

#include <string>

namespace guest {

// Prints the line for one check and counts it; returns ok so callers can stop early.
bool check(bool ok, const std::string& name, const std::string& why_not = "");

// Exit status for main(): 0 when every check so far passed (and at least one ran).
int exit_status();

// "what: strerror(errno)", for the why_not of a failed system call.
std::string errno_text(const std::string& what);

}  // namespace guest
