// Runs every fuzz seed corpus (fixedpoint-tests/corpus/<parser>/) once
// through the same entry points the libFuzzer targets use.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include "input/fuzz_entry.h"

using namespace input;

namespace {

std::filesystem::path corpus_root()
{
    const char* dir = std::getenv("RELHELL_CORPUS");
    return dir ? std::filesystem::path(dir) : std::filesystem::path("fixedpoint-tests/corpus");
}

std::vector<std::uint8_t> slurp(const std::filesystem::path& p)
{
    std::ifstream in(p, std::ios::binary);
    return std::vector<std::uint8_t>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace

TEST(InputCorpus, EverySeedRunsAndSomeParse)
{
    for (int i = 0; i < static_cast<int>(fuzz_parser::count); ++i) {
        auto parser = static_cast<fuzz_parser>(i);
        std::filesystem::path dir = corpus_root() / fuzz_parser_name(parser);
        ASSERT_TRUE(std::filesystem::is_directory(dir)) << dir << " missing (run from the top of the tree)";
        int files = 0, accepted = 0;
        for (const auto& entry : std::filesystem::directory_iterator(dir)) {
            if (!entry.is_regular_file()) continue;
            std::vector<std::uint8_t> data = slurp(entry.path());
            ++files;
            accepted += fuzz_one(parser, data.data(), data.size()) ? 1 : 0;
        }
        EXPECT_GE(files, 2) << dir;
        EXPECT_GE(accepted, 1) << dir << ": no seed parses as valid data";
    }
}

TEST(InputCorpus, RejectsAreRejectedNotCrashed)
{
    // Each parser on bytes that are not its format, of several lengths.
    std::vector<std::uint8_t> noise(300);
    for (std::size_t i = 0; i < noise.size(); ++i) noise[i] = static_cast<std::uint8_t>(i * 37 + 11);
    for (int i = 0; i < static_cast<int>(fuzz_parser::count); ++i) {
        for (std::size_t n : {0u, 1u, 2u, 17u, 300u}) {
            bool ok = fuzz_one(static_cast<fuzz_parser>(i), noise.data(), n);
            if (static_cast<fuzz_parser>(i) == fuzz_parser::hid_descriptor) {
                EXPECT_FALSE(ok) << n;
            }
        }
    }
    EXPECT_EQ(fuzz_parser_of_name("evdev_stream"), static_cast<int>(fuzz_parser::evdev_stream));
    EXPECT_EQ(fuzz_parser_of_name("nothing"), -1);
}
