// libFuzzer target: the debounce parser (seeds in fixedpoint-tests/corpus/debounce/).
#include "input/fuzz_entry.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    input::fuzz_one(input::fuzz_parser::debounce, data, size);
    return 0;
}
