// The results of the device suite (the QEMU guest of tools/guest/) as tests of this runner, so
// `make test` counts every guest check in its final line. The suite writes one "PASS name" or
// "FAIL name: why" line per check to the file named by RH_DEVICE_RESULTS; each line becomes
// the test Device.<name>, failing with its reason. Without RH_DEVICE_RESULTS nothing is added;
// with it set and the file missing or without a result, one failing test says so.
#include <gtest/gtest.h>

#include <cctype>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

namespace {

struct device_result {
    std::string name;
    bool passed = false;
    std::string why;
};

// gtest names: letters, digits and '_' only (the guest's names use '/', '.', '-').
std::string test_name(const std::string& check)
{
    std::string out;
    for (char c : check) out += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
    return out;
}

std::vector<device_result> read_results(const std::string& path, std::string& problem)
{
    std::ifstream in(path);
    if (!in) return problem = path + ": no results (the device suite did not run)", std::vector<device_result>{};
    std::vector<device_result> out;
    std::string line;
    while (std::getline(in, line)) {
        const bool pass = line.rfind("PASS ", 0) == 0, fail = line.rfind("FAIL ", 0) == 0;
        if (!pass && !fail) continue;
        std::string rest = line.substr(5);
        const std::size_t colon = rest.find(": ");
        device_result r{rest.substr(0, fail ? colon : std::string::npos), pass, ""};
        if (fail && colon != std::string::npos) r.why = rest.substr(colon + 2);
        out.push_back(r);
    }
    if (out.empty()) problem = path + ": no PASS or FAIL line";
    return out;
}

class device_check : public ::testing::Test {
public:
    explicit device_check(device_result r) : result_(std::move(r)) {}
    void TestBody() override { EXPECT_TRUE(result_.passed) << result_.name << ": " << result_.why; }

private:
    device_result result_;
};

void register_one(const device_result& r, int line)
{
    ::testing::RegisterTest("Device", test_name(r.name).c_str(), nullptr, nullptr, __FILE__, line,
                            [r]() -> ::testing::Test* { return new device_check(r); });
}

const bool registered = [] {
    const char* path = std::getenv("RH_DEVICE_RESULTS");
    if (path == nullptr || *path == '\0') return false;
    std::string problem;
    std::vector<device_result> results = read_results(path, problem);
    if (!problem.empty()) register_one({"results", false, problem}, __LINE__);
    for (const device_result& r : results) register_one(r, __LINE__);
    return true;
}();

}  // namespace
