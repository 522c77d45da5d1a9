// libFuzzer target: the hid_generic parser (seeds in fixedpoint-tests/corpus/hid_generic/).
#include "input/fuzz_entry.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    input::fuzz_one(input::fuzz_parser::hid_generic, data, size);
    return 0;
}
