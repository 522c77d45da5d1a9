// Test runner: GoogleTest, ending with the one summary line that CI reads,
// "tests: N passed, M failed", alone on the last line.
#include <gtest/gtest.h>

#include <cstdio>

int main(int argc, char** argv)
{
    ::testing::InitGoogleTest(&argc, argv);
    int status = RUN_ALL_TESTS();
    const ::testing::UnitTest& run = *::testing::UnitTest::GetInstance();
    std::fflush(stdout);
    std::printf("tests: %d passed, %d failed\n", run.successful_test_count(), run.failed_test_count());
    return status == 0 && run.failed_test_count() == 0 ? 0 : 1;
}
