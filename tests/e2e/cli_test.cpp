// The command line as a script sees it: help texts, exit codes 0 / 1 / 2, and bad input
// reported, never a crash or a hang.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <cctype>
#include <string>
#include <utility>
#include <vector>

#include "tests/e2e/e2e_support.h"
#include "tests/traces/capture_bytes.h"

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

// "FILE.yaml:LINE:COLUMN: key.path: message". Checked by hand, not with std::regex: its
// recursive matcher needs stack in proportion to the line, and hostile files make long lines.
bool is_diagnostic(const std::string& line) {
    std::size_t i = line.find(".yaml:");
    if (i == std::string::npos || line.find(':') < i) return false;
    i += 6;
    const auto digits_then_colon = [&] {
        const std::size_t from = i;
        while (i < line.size() && std::isdigit(static_cast<unsigned char>(line[i]))) ++i;
        return i > from && i < line.size() && line[i++] == ':';
    };
    if (!digits_then_colon() || !digits_then_colon()) return false;
    if (i >= line.size() || line[i++] != ' ') return false;
    const std::size_t path_end = line.find(": ", i);
    if (path_end == std::string::npos || path_end == i || line.find(' ', i) < path_end) return false;
    return path_end + 2 < line.size();
}

bool is_error_count(const std::string& line) {
    std::size_t i = 0;
    while (i < line.size() && std::isdigit(static_cast<unsigned char>(line[i]))) ++i;
    return i > 0 && (line.substr(i) == " error" || line.substr(i) == " errors");
}

TEST(cli, diagnostic_form_is_recognised_exactly) {
    EXPECT_TRUE(is_diagnostic("a/b.yaml:5:11: duration: negative time"));
    EXPECT_FALSE(is_diagnostic("a/b.yaml:5: duration: negative time"));
    EXPECT_FALSE(is_diagnostic("a/b.yaml:5:x: duration: negative time"));
    EXPECT_FALSE(is_diagnostic("a/b.yaml:5:11: two words: message"));
    EXPECT_FALSE(is_diagnostic("a/b.yaml:5:11: duration:"));
    EXPECT_FALSE(is_diagnostic("x: a/b.yaml:5:11: duration: m"));
    EXPECT_TRUE(is_error_count("3 errors"));
    EXPECT_TRUE(is_error_count("1 error"));
    EXPECT_FALSE(is_error_count("errors"));
}

// Every file in tests/cosim/scenario/broken/ and hostile/ is rejected with exit 2, and every
// message has the form file:line:column: key.path: message.
void check_rejects_every_file_with_positions(const std::string& dir, int at_least) {
    namespace fs = std::filesystem;
    int files = 0;
    for (const auto& e : fs::directory_iterator(source_path(dir))) {
        if (e.path().extension() != ".yaml") continue;
        ++files;
        std::string out;
        const int rc = ttesim("check '" + e.path().string() + "'", &out);
        EXPECT_EQ(rc, 2) << e.path() << "\n" << out;
        int messages = 0;
        for (const auto& line : split(out, '\n')) {
            if (line.empty() || is_error_count(line)) continue;
            EXPECT_TRUE(is_diagnostic(line)) << e.path() << ": '" << line << "'";
            ++messages;
        }
        EXPECT_GE(messages, 1) << e.path();
    }
    EXPECT_GE(files, at_least) << dir;
}

TEST(cli, check_reports_every_error_of_broken_files_with_positions) {
    check_rejects_every_file_with_positions("tests/cosim/scenario/broken", 5);
}

TEST(cli, check_rejects_hostile_files_with_positions) {
    check_rejects_every_file_with_positions("tests/cosim/scenario/hostile", 30);
}

// `ttesim delays` on hostile captures (tests/traces/hostile_capture_test.cpp has the details):
// exit 2 and a message naming the file, for each capture and either argument position.
TEST(cli, delays_rejects_hostile_captures) {
    const std::string dir = scratch_dir("cli_hostile_captures");
    const std::string good = dir + "/good.pcap";
    std::ofstream(good, std::ios::binary) << capture_bytes(65535).frame(64).bytes;
    const std::vector<std::pair<std::string, std::string>> captures{
        {"huge_record", capture_bytes(0xffffffff).record(0xffffffff, 0xffffffff, 64).bytes},
        {"over_snaplen", capture_bytes(32).frame(64).bytes},
        {"over_length", capture_bytes(65535).record(64, 10, 64).bytes},
        {"truncated", capture_bytes(65535).frame(64).record(1518, 1518, 100).bytes},
        {"billion_records", capture_bytes(65535).bytes},
        {"not_a_capture", "name: a scenario, not a capture\n"},
    };
    for (const auto& [name, bytes] : captures) {
        const std::string path = dir + "/" + name + ".pcap";
        std::ofstream(path, std::ios::binary) << bytes;
        if (name == "billion_records") std::filesystem::resize_file(path, 24 + std::uintmax_t{16} * 1'000'000'000);
        for (const std::string& args : {"'" + path + "'", "'" + path + "' --from-send-stamp",
                                        "'" + good + "' '" + path + "'", "'" + path + "' '" + good + "'"}) {
            std::string out;
            EXPECT_EQ(ttesim("delays " + args, &out), 2) << args << "\n" << out;
            EXPECT_NE(out.find("cannot read capture " + path + ": "), std::string::npos) << args << "\n" << out;
        }
        std::filesystem::remove(path);
    }
    std::string out;
    EXPECT_EQ(ttesim("delays '" + good + "'", &out), 0) << out;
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
