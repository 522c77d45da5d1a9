// Shared helpers of the spacetime and tour tests: golden frames of the views.
//
// A golden frame is compared pixel by pixel with a committed PNG in fixedpoint-tests/, within 3
// per channel (room for libm differences in flattened curves). Rewrite them after an intended
// change with
//     RH_UPDATE_GOLDEN=1 build/relhell-tests --gtest_filter='Spacetime*:Tour*'
// and look at them before committing; a failing comparison writes <name>_actual.png into
// build/golden-failures/.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "../platform/png.h"
#include "render/canvas.h"

namespace spacetime_test {

inline std::filesystem::path test_dir() { return std::filesystem::path(__FILE__).parent_path(); }

inline void compare_with_golden(render::canvas& got, const std::string& name)
{
    std::string error;
    std::filesystem::path golden = test_dir() / (name + ".png");
    const char* update = std::getenv("RH_UPDATE_GOLDEN");
    if (update && *update && std::string(update) != "0") {
        ASSERT_TRUE(platform::write_png(golden.string(), got.view(), error)) << error;
        return;
    }
    render::canvas want;
    ASSERT_TRUE(platform::read_png(golden.string(), want, error)) << error << " (regenerate with RH_UPDATE_GOLDEN=1)";
    ASSERT_EQ(want.width(), got.width());
    ASSERT_EQ(want.height(), got.height());
    int bad = 0;
    for (int y = 0; y < got.height(); ++y)
        for (int x = 0; x < got.width(); ++x)
            for (int shift : {16, 8, 0}) {
                int d = static_cast<int>(got.row(y)[x] >> shift & 255) - static_cast<int>(want.row(y)[x] >> shift & 255);
                if (d > 3 || d < -3) {
                    ++bad;
                    break;
                }
            }
    if (bad) {
        std::filesystem::create_directories("build/golden-failures");
        platform::write_png("build/golden-failures/" + name + "_actual.png", got.view(), error);
    }
    EXPECT_EQ(bad, 0) << name << ": pixels differ; see build/golden-failures/" << name << "_actual.png";
}

}  // namespace spacetime_test
