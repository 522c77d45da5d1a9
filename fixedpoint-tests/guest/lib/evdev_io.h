// Small functions shared by the input device tests: finding the event node of a device and
// reading its events with a time limit.
#pragma once

#include <linux/input.h>

#include <string>
#include <vector>

namespace guest {

// /dev/input/eventN of the input device whose sysfs directory is sys_dir (the one holding
// eventN/), waiting up to 3 s for devtmpfs to create the node. Empty when none.
std::string event_node_in(const std::string& sys_dir);

// Events read from fd until an EV_SYN/SYN_REPORT, or timeout_ms without one.
std::vector<input_event> read_frame(int fd, int timeout_ms = 3000);

// True when events holds (type, code, value), in any position.
bool has_event(const std::vector<input_event>& events, int type, int code, int value);

// Bit `bit` of the EVIOCGBIT(type) bitmap of fd.
bool has_bit(int fd, int type, int bit);

}  // namespace guest
