// Every input the scenario-loader fuzzer ever found a problem with (tests/fuzz/regressions/
// scenario_loader/), and its seed corpus, through the fuzzer's own entry point
// (tests/fuzz/scenario_loader_entry.h): each must be loaded or rejected cleanly.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "tests/fuzz/scenario_loader_entry.h"
#include "tests/support/test_paths.h"

namespace tte::fuzz {
namespace {

std::vector<std::string> files_in(const std::string& dir) {
    std::vector<std::string> out;
    for (const auto& e : std::filesystem::directory_iterator(test::source_path(dir)))
        if (e.is_regular_file()) out.push_back(e.path().string());
    std::sort(out.begin(), out.end());
    return out;
}

std::string check_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    return check_scenario_loader(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
}

TEST(FuzzRegressions, ScenarioLoader) {
    const auto files = files_in("tests/fuzz/regressions/scenario_loader");
    EXPECT_FALSE(files.empty());
    for (const auto& f : files) EXPECT_EQ(check_file(f), "") << f;
}

TEST(FuzzCorpus, ScenarioLoader) {
    const auto files = files_in("tests/fuzz/corpus/scenario_loader");
    EXPECT_GE(files.size(), 30u);
    for (const auto& f : files) EXPECT_EQ(check_file(f), "") << f;
}

} // namespace
} // namespace tte::fuzz
