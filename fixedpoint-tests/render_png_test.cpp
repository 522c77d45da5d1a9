// PNG writing and reading: an exact round trip and one-line errors that name the file.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <random>
#include <fstream>
#include <string>

#include "../platform/png.h"

namespace {

// Unique per run, so parallel runs (plain and sanitised) never share files.
std::string temp_path(const char* name)
{
    static const std::string tag = std::to_string(std::random_device{}());
    return (std::filesystem::temp_directory_path() / ("rh-" + tag + "-" + name)).string();
}

TEST(RenderPng, RoundTripIsExactWithStride)
{
    render::canvas c(13, 7, 16);
    for (int y = 0; y < 7; ++y)
        for (int x = 0; x < 13; ++x)
            c.row(y)[x] = static_cast<std::uint32_t>((x * 19) << 16 | (y * 33) << 8 | (x ^ y) * 9);
    const std::string path = temp_path("render_png_roundtrip.png");
    std::string error;
    ASSERT_TRUE(platform::write_png(path, c.view(), error)) << error;
    render::canvas back;
    ASSERT_TRUE(platform::read_png(path, back, error)) << error;
    ASSERT_EQ(back.width(), 13);
    ASSERT_EQ(back.height(), 7);
    for (int y = 0; y < 7; ++y)
        for (int x = 0; x < 13; ++x)
            EXPECT_EQ(back.row(y)[x], c.row(y)[x]);
    std::remove(path.c_str());
}

TEST(RenderPng, MissingAndCorruptFilesGiveOneLineErrors)
{
    render::canvas c(2, 2);
    std::string error;
    const std::string missing = temp_path("render_png_no_such_file.png");
    EXPECT_FALSE(platform::read_png(missing, c, error));
    EXPECT_NE(error.find(missing), std::string::npos);
    EXPECT_EQ(error.find('\n'), std::string::npos);

    const std::string corrupt = temp_path("render_png_corrupt.png");
    {
        std::ofstream f(corrupt, std::ios::binary);
        f << "\x89PNG\r\n\x1a\n this is not a PNG stream";
    }
    error.clear();
    EXPECT_FALSE(platform::read_png(corrupt, c, error));
    EXPECT_NE(error.find(corrupt), std::string::npos);
    EXPECT_EQ(c.width(), 2);  // untouched on failure
    std::remove(corrupt.c_str());

    error.clear();
    EXPECT_FALSE(platform::write_png("/nonexistent-dir/x.png", c.view(), error));
    EXPECT_NE(error.find("/nonexistent-dir/x.png"), std::string::npos);
}

}  // namespace
