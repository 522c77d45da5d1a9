// libFuzzer target: the config_ini parser (seeds in fixedpoint-tests/corpus/config_ini/).
#include "input/fuzz_entry.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    input::fuzz_one(input::fuzz_parser::config_ini, data, size);
    return 0;
}
