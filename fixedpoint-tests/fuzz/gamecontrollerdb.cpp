// libFuzzer target: the gamecontrollerdb parser (seeds in fixedpoint-tests/corpus/gamecontrollerdb/).
#include "input/fuzz_entry.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    input::fuzz_one(input::fuzz_parser::gamecontrollerdb, data, size);
    return 0;
}
