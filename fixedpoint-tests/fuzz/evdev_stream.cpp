// libFuzzer target: the evdev_stream parser (seeds in fixedpoint-tests/corpus/evdev_stream/).
#include "input/fuzz_entry.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    input::fuzz_one(input::fuzz_parser::evdev_stream, data, size);
    return 0;
}
