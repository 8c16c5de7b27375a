// The command line as a script sees it: help texts, exit codes 0 / 1 / 2, and bad input
// reported, never a crash or a hang.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

#include "tests/e2e/e2e_support.h"

namespace tte::test {
namespace {

TEST(cli, help_for_every_command_exits_zero) {
    std::string out;
    EXPECT_EQ(ttesim("--help", &out), 0);
    EXPECT_NE(out.find("run FILE"), std::string::npos) << out;
    EXPECT_EQ(ttesim("run --help", &out), 0);
    EXPECT_NE(out.find("--duration"), std::string::npos) << out;
    EXPECT_NE(out.find("--set"), std::string::npos) << out;
    EXPECT_EQ(ttesim("check --help", &out), 0);
    EXPECT_NE(out.find("file:line:column"), std::string::npos) << out;
}

TEST(cli, usage_errors_exit_two) {
    std::string out;
    EXPECT_EQ(ttesim("", &out), 2);
    EXPECT_EQ(ttesim("frobnicate", &out), 2);
    EXPECT_NE(out.find("unknown command"), std::string::npos) << out;
    EXPECT_EQ(ttesim("run", &out), 2);
    EXPECT_EQ(ttesim("run topologies/star.yaml --no-such-option", &out), 2);
    EXPECT_EQ(ttesim("run topologies/star.yaml --set nonsense", &out), 2);
    EXPECT_EQ(ttesim("run no/such/file.yaml", &out), 2);
    EXPECT_NE(out.find("no/such/file.yaml"), std::string::npos) << out;
    EXPECT_EQ(ttesim("run topologies/star.yaml --duration 'ten seconds'", &out), 2);
    EXPECT_EQ(ttesim("run topologies/star.yaml --set network.rate=fast", &out), 2);
    EXPECT_NE(out.find("network.rate"), std::string::npos) << out;
}

TEST(cli, unwritable_output_directory_is_a_runtime_failure_before_the_run) {
    std::string out;
    const std::string blocker = scratch_dir("cli_blocker") + "/file";
    std::ofstream(blocker) << "x";
    EXPECT_EQ(ttesim("run topologies/star.yaml --duration '1 ms' --out '" + blocker + "/sub'", &out), 1);
    EXPECT_NE(out.find(blocker), std::string::npos) << out;
}

TEST(cli, check_accepts_the_shipped_topologies) {
    std::string out;
    EXPECT_EQ(ttesim("check topologies/star.yaml topologies/delay_vs_size.yaml", &out), 0) << out;
    EXPECT_NE(out.find("star.yaml: OK"), std::string::npos) << out;
}

// Every file in tests/cosim/scenario/broken/ is rejected with exit 2, and every message has
// the form file:line:column: key.path: message.
TEST(cli, check_reports_every_error_of_broken_files_with_positions) {
    namespace fs = std::filesystem;
    const std::regex form(R"(^[^:]+\.yaml:\d+:\d+: [^ ]+: .+$)");
    int files = 0;
    for (const auto& e : fs::directory_iterator(source_path("tests/cosim/scenario/broken"))) {
        if (e.path().extension() != ".yaml") continue;
        ++files;
        std::string out;
        const int rc = ttesim("check '" + e.path().string() + "'", &out);
        EXPECT_EQ(rc, 2) << e.path() << "\n" << out;
        int messages = 0;
        for (const auto& line : split(out, '\n')) {
            if (line.empty() || std::regex_match(line, std::regex(R"(^\d+ errors?$)"))) continue;
            EXPECT_TRUE(std::regex_match(line, form)) << e.path() << ": '" << line << "'";
            ++messages;
        }
        EXPECT_GE(messages, 1) << e.path();
    }
    EXPECT_GE(files, 5);
}

TEST(cli, garbage_input_is_bad_input_not_a_crash) {
    const std::string dir = scratch_dir("cli_garbage");
    std::ofstream(dir + "/empty.yaml");
    {
        std::ofstream bin(dir + "/binary.yaml", std::ios::binary);
        for (int i = 0; i < 4096; ++i) bin.put(static_cast<char>((i * 7919) & 0xff));
    }
    std::ofstream(dir + "/deep.yaml") << std::string(5000, '[') << std::string(5000, ']') << "\n";
    std::ofstream(dir + "/scalar.yaml") << "just a string\n";
    for (const char* f : {"empty.yaml", "binary.yaml", "deep.yaml", "scalar.yaml"}) {
        std::string out;
        EXPECT_EQ(ttesim("check '" + dir + "/" + f + "'", &out), 2) << f << "\n" << out;
        EXPECT_EQ(ttesim("run '" + dir + "/" + f + "' --out '" + dir + "/o'", &out), 2) << f << "\n" << out;
    }
    std::string out;
    EXPECT_EQ(ttesim("check '" + dir + "'", &out), 2) << "a directory\n" << out;
}

} // namespace
} // namespace tte::test
