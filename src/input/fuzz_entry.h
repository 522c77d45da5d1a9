// One entry point per byte parser, shared by the libFuzzer targets
// (fixedpoint-tests/fuzz/) and the test that runs each seed corpus once.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace input {

enum class fuzz_parser : std::uint8_t {
    hid_descriptor,    // descriptor bytes
    hid_report,        // [pad kind 0..3] report bytes
    hid_generic,       // [len lo, len hi] descriptor, then reports of [len] bytes each
    evdev_stream,      // [0: 24-byte records, 1: 16-byte] event bytes, a gamepad's caps
    gamecontrollerdb,  // text
    config_ini,        // text: [input] [keys] [pad] [gpio]
    debounce,          // pairs (gap in 0.1 ms, level)
    term_keys,         // terminal bytes, split into reads at 0xff bytes
    count
};

// Returns true when the input parsed as valid data (the corpus test checks
// some seeds do). Aborts (__builtin_trap) when an invariant of the parser is
// broken, so the fuzzer reports it.
bool fuzz_one(fuzz_parser p, const std::uint8_t* data, std::size_t size);

const char* fuzz_parser_name(fuzz_parser p);  // also the corpus folder name
int fuzz_parser_of_name(std::string_view name);

}  // namespace input
