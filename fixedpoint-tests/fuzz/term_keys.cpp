// libFuzzer target: the term_keys parser (seeds in fixedpoint-tests/corpus/term_keys/).
#include "input/fuzz_entry.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    input::fuzz_one(input::fuzz_parser::term_keys, data, size);
    return 0;
}
