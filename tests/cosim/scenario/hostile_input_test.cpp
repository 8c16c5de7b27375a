// Hostile scenario input: huge, deeply nested, absurd or not text. Every such file is rejected
// with a diagnostic naming the file, line and column, and in bounded memory and time — bounded
// by construction, by the limits of scenario_limits (loader.h), which these tests probe at and
// just past their boundaries. tests/cosim/scenario/hostile/ holds one file per kind of hostile
// input, each listing the diagnostics it must produce ("# expect:" lines, as broken/ does).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cosim/scenario/loader.h"
#include "tests/support/test_paths.h"

namespace tte::cosim {
namespace {

std::string read_text(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

std::string all_errors(const load_result& r) {
    std::string out;
    for (const diagnostic& d : r.errors) out += d.to_string() + "\n";
    return out;
}

load_result load(const std::string& yaml) { return load_scenario_text(yaml, "hostile.yaml"); }

// "LINE:COLUMN: path: message start" of the only diagnostic, or what there was instead.
std::string only_error(const load_result& r) {
    if (r.errors.size() != 1) return std::to_string(r.errors.size()) + " errors:\n" + all_errors(r);
    const std::string s = r.errors[0].to_string();
    return s.substr(r.errors[0].file.size() + 1);
}

bool starts_with(const std::string& s, const std::string& prefix) { return s.compare(0, prefix.size(), prefix) == 0; }

// "LINE:COLUMN" (1-based, bytes) of the first `needle` in `text`, by plain text search:
// positions for the expectations found independently of the loader.
std::string at(const std::string& text, const std::string& needle) {
    const std::size_t i = text.find(needle);
    EXPECT_NE(i, std::string::npos) << needle;
    const std::size_t line_start = text.rfind('\n', i) == std::string::npos ? 0 : text.rfind('\n', i) + 1;
    return std::to_string(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(i), '\n') + 1) + ":" +
           std::to_string(i - line_start + 1);
}

std::string zeros(std::size_t n) {
    std::string s;
    for (std::size_t i = 0; i < n; ++i) s += "[0]";
    return s;
}

const std::string network = R"(name: hostile
duration: 1 s
network:
  devices:
    - { name: a, kind: end_system }
    - { name: b, kind: end_system }
    - { name: sw, kind: switch }
  links:
    - { ends: [a, sw], length: 1 m }
    - { ends: [b, sw], length: 1 m }
)";

// ------------------------------------------------------------------ the files

std::vector<std::string> hostile_files() {
    std::vector<std::string> out;
    for (const auto& e : std::filesystem::directory_iterator(test::source_path("tests/cosim/scenario/hostile")))
        if (e.path().extension() == ".yaml") out.push_back(e.path().filename().string());
    std::sort(out.begin(), out.end());
    return out;
}

class HostileFiles : public ::testing::TestWithParam<std::string> {};

TEST_P(HostileFiles, AreRejectedWithExactlyTheExpectedDiagnostics) {
    const std::string path = test::source_path("tests/cosim/scenario/hostile/" + GetParam());
    std::vector<std::string> expected;
    std::istringstream text(read_text(path));
    for (std::string line; std::getline(text, line);)
        if (line.rfind("# expect: ", 0) == 0) expected.push_back(line.substr(10));
    ASSERT_FALSE(expected.empty()) << "no '# expect:' lines in " << path;

    const auto r = load_scenario_file(path);
    EXPECT_FALSE(r.value.has_value());
    std::vector<bool> used(r.errors.size(), false);
    for (const std::string& e : expected) {
        bool found = false;
        for (std::size_t i = 0; i < r.errors.size() && !found; ++i)
            if (!used[i] && starts_with(r.errors[i].to_string(), path + ":" + e)) used[i] = found = true;
        EXPECT_TRUE(found) << "expected " << e.substr(0, 300) << "\ngot:\n" << all_errors(r).substr(0, 2000);
    }
    EXPECT_EQ(r.errors.size(), expected.size()) << all_errors(r).substr(0, 2000);
    for (const diagnostic& d : r.errors) EXPECT_GT(d.line, 0) << d.to_string().substr(0, 300);
}

INSTANTIATE_TEST_SUITE_P(All, HostileFiles, ::testing::ValuesIn(hostile_files()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                             return info.param.substr(0, info.param.size() - 5);
                         });

TEST(HostileFilesList, CoversEveryClassOfTheIssue) {
    const auto files = hostile_files();
    EXPECT_GE(files.size(), 30u);
    // Deeply nested; 10^9 devices; 1e30 frames per second; 0-byte frames; negative times; NaN;
    // non-UTF-8 bytes; an alias bomb (huge once expanded). Huge files are made below.
    for (const char* f : {"deep_flow_lists.yaml", "deep_block_maps.yaml", "deep_unclosed_maps.yaml",
                          "ten_to_the_nine_devices.yaml", "be_1e30_frames_per_second.yaml", "frame_of_0_bytes.yaml",
                          "negative_times.yaml", "nan_values.yaml", "non_utf8_latin1.yaml", "alias_bomb.yaml"})
        EXPECT_NE(std::find(files.begin(), files.end(), f), files.end()) << f;
}

// ------------------------------------------------------------------ size

// Comment lines of 81 bytes (with the newline), the rest one comment line of the remaining
// bytes: 1 MiB + 1 = 12945 lines + 32 bytes, so the first byte past the limit is on line
// 12946, column 32.
std::string comment_lines(std::size_t bytes) {
    const std::string line = "# " + std::string(78, 'x') + "\n";
    std::string out;
    while (out.size() + line.size() <= bytes) out += line;
    if (out.size() < bytes) out += "#" + std::string(bytes - out.size() - 1, 'x');
    return out;
}

TEST(Size, OneByteOverTheLimitIsReportedWhereTheLimitIsPassed) {
    ASSERT_EQ(scenario_limits::file_bytes, 1048576u);
    const std::string text = comment_lines(scenario_limits::file_bytes + 1);
    EXPECT_TRUE(starts_with(only_error(load(text)), "12946:32: <document>: the file is larger than 1048576 bytes"))
        << only_error(load(text));
}

TEST(Size, AFileOfExactlyTheLimitIsRead) {
    // Only comments: read, and found empty.
    const auto r = load(comment_lines(scenario_limits::file_bytes - 1) + "\n");
    EXPECT_NE(only_error(r).find("the scenario is empty"), std::string::npos) << only_error(r);
}

// A 10 GiB file (sparse: no disk space) is rejected after reading one byte past the limit: the
// loader never reads more, so neither memory nor time grows with the file.
TEST(Size, AHugeFileIsNotReadBeyondTheLimit) {
    const std::string path = test::scratch_dir("hostile_huge") + "/huge.yaml";
    std::ofstream(path) << "name: huge\n";
    std::filesystem::resize_file(path, std::uintmax_t{10} << 30);
    const auto r = load_scenario_file(path);
    std::filesystem::remove(path);
    // "name: huge\n" is line 1; then zeros, without line breaks: byte 1048576 is on line 2,
    // column 1048576 - 11 + 1.
    EXPECT_TRUE(starts_with(only_error(r), "2:1048566: <document>: the file is larger than")) << only_error(r);
}

// ------------------------------------------------------------------ text

TEST(Text, Utf16IsNotUtf8) {
    std::string text = "\xFF\xFE";   // UTF-16LE byte-order mark, then "name: x"
    for (char c : std::string("name: x\n")) text += std::string(1, c) + '\0';
    EXPECT_TRUE(starts_with(only_error(load(text)), "1:1: <document>: byte 0xFF is not valid UTF-8")) << only_error(load(text));
}

TEST(Text, Utf8LineEndingsTabsAndBomAreFine) {
    // A UTF-8 byte-order mark, CRLF line ends, a tab inside a comment and non-ASCII letters in
    // a name (2-, 3- and 4-byte sequences): all valid text.
    std::string text = "\xEF\xBB\xBF" + network + "#\tcomment\n";
    text.replace(text.find("hostile"), 7, "Stra\xC3\x9F" "e \xE2\x9C\x93 \xF0\x9F\x9A\x97");
    std::string crlf;
    for (char c : text) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
    const auto r = load(crlf);
    EXPECT_TRUE(r.ok()) << all_errors(r);
}

// ------------------------------------------------------------------ shape

std::string nested_lists(std::size_t depth) { return std::string(depth, '[') + std::string(depth, ']'); }

TEST(Shape, NestingUpToTheLimitIsNotAShapeError) {
    // `x: ...` at the top: the root map is level 1, so 31 lists reach level 32.
    const auto r = load(network + "x: " + nested_lists(31) + "\n");
    EXPECT_TRUE(starts_with(only_error(r), "11:1: x: unknown key 'x'")) << only_error(r);
    // The 32nd list (column 3 + 32), element 0 of the 31 around it, is at level 33.
    const auto deeper = load(network + "x: " + nested_lists(32) + "\n");
    EXPECT_TRUE(starts_with(only_error(deeper), "11:35: x" + zeros(31) + ": lists and maps nested deeper than 32 levels"))
        << only_error(deeper);
}

std::string list_of(std::size_t n) {
    std::string s = "[";
    for (std::size_t i = 0; i < n; ++i) s += i ? ",0" : "0";
    return s + "]";
}

TEST(Shape, ListsUpToTheLimitAreNotAShapeError) {
    const auto r = load(network + "x: " + list_of(scenario_limits::list_entries) + "\n");
    EXPECT_TRUE(starts_with(only_error(r), "11:1: x: unknown key 'x'")) << only_error(r);
    // Entry 1 is at column 5 ("x: [0"), entry i at 5 + 2 (i - 1): entry 65537 at 131077.
    const auto longer = load(network + "x: " + list_of(scenario_limits::list_entries + 1) + "\n");
    EXPECT_TRUE(starts_with(only_error(longer), "11:131077: x: a list of more than 65536 entries")) << only_error(longer);
}

TEST(Shape, NodesAreCountedWithAliasesExpanded) {
    // The root map, key s and its anchored scalar (3 nodes), then lists l0, l1, ... of 1000
    // aliases of the scalar: 1002 nodes each with their key. 199 lists: 3 + 199 * 1002 = 199401.
    auto file = [](int lists) {
        std::string s = "s: &s x\n";
        for (int i = 0; i < lists; ++i) {
            s += "l" + std::to_string(i) + ": [";
            for (int k = 0; k < 1000; ++k) s += k ? ",*s" : "*s";
            s += "]\n";
        }
        return s;
    };
    const auto r = load(file(199));
    for (const diagnostic& d : r.errors) EXPECT_EQ(d.message.find("YAML nodes"), std::string::npos) << d.to_string();
    // 200 lists: l199 (line 201) starts at 199401 + 2 (key and list); its alias k (from 1)
    // makes 199403 + k, over 200000 at k = 598: element [597], column 8 + 3 * 597.
    const auto over = load(file(200));
    EXPECT_TRUE(starts_with(only_error(over), "201:1799: l199[597]: more than 200000 YAML nodes")) << only_error(over);
}

// ------------------------------------------------------------------ errors

TEST(Errors, AThousandProblemsAreCutAtTheLimit) {
    std::string text = network;
    for (int i = 0; i < 1000; ++i) text += "k" + std::to_string(i) + ": 1\n";
    const auto r = load(text);
    ASSERT_EQ(r.errors.size(), scenario_limits::errors + 1);
    EXPECT_EQ(r.errors[0].line, 0);
    EXPECT_EQ(r.errors[0].message, "more than 100 problems: only the first 100 found are listed");
    // The first 100 in file order, each at its own line.
    for (std::size_t i = 1; i < r.errors.size(); ++i) {
        EXPECT_EQ(r.errors[i].line, static_cast<int>(10 + i)) << r.errors[i].to_string();
        EXPECT_TRUE(starts_with(r.errors[i].message, "unknown key 'k" + std::to_string(i - 1) + "'"))
            << r.errors[i].to_string();
    }
}

// ------------------------------------------------------------------ rates

TEST(Rates, FramesAtMostOncePerMinimumFrameSlotOfGigabitEthernet) {
    // (64 B + 8 B preamble/SFD + 12 B IFG) x 8 bit at 1 Gbit/s = 672 ns.
    ASSERT_EQ(scenario_limits::min_frame_interval, 672'000);
    const auto be = [](const std::string& interval) {
        return network + "  best_effort:\n    - { from: a, to: b, size: 64 B, interval: " + interval + " }\n";
    };
    EXPECT_TRUE(load(be("672 ns")).ok()) << all_errors(load(be("672 ns")));
    const std::string fast = be("671.999 ns");
    EXPECT_TRUE(starts_with(only_error(load(fast)), at(fast, "671.999") + ": network.best_effort[0].interval: "
                                                                          "'671.999 ns': 671.999 ns is shorter than 672 ns"))
        << only_error(load(fast));
    const auto rc = [](const std::string& bag) {
        return network + "  virtual_links:\n    - { id: 1, class: RC, from: a, to: b, size: 64 B, bag: " + bag + " }\n";
    };
    EXPECT_TRUE(load(rc("672 ns")).ok()) << all_errors(load(rc("672 ns")));
    const std::string rc_fast = rc("671999 ps");
    EXPECT_TRUE(starts_with(only_error(load(rc_fast)),
                            at(rc_fast, "671999") + ": network.virtual_links[0].bag: 671.999 ns is shorter than 672 ns"))
        << only_error(load(rc_fast));
}

TEST(Rates, OtherPeriodsAtLeastOneMicrosecond) {
    ASSERT_EQ(scenario_limits::min_period, 1'000'000);
    const auto walk = [](const std::string& every) {
        return network + "  clock: { max_ppm: 10 ppm, walk: { every: " + every + ", step: 1 ppm } }\n";
    };
    EXPECT_TRUE(load(walk("1 us")).ok()) << all_errors(load(walk("1 us")));
    const std::string fast = walk("999 ns");
    EXPECT_TRUE(starts_with(only_error(load(fast)), at(fast, "999 ns") + ": network.clock.walk.every: 999 ns is shorter than 1 us"))
        << only_error(load(fast));
}

// The TT overlap check sorts every transmission of the cluster cycle: at most 10^6 of them.
// One VL a -> sw -> b (2 hops) at 1 Gbit/s with a 1 us period: cluster_cycle / 1 us per hop.
TEST(Rates, TtScheduleOfAtMostAMillionTransmissions) {
    const auto tt = [](const std::string& cluster) {
        std::string text = network;
        text.replace(text.find("network:\n"), 9, "network:\n  rate: 1 Gbit/s\n  cluster_cycle: " + cluster + "\n");
        return text + "  virtual_links:\n    - { id: 1, class: TT, from: a, to: b, size: 64 B, period: 1 us }\n";
    };
    EXPECT_TRUE(load(tt("500 ms")).ok()) << all_errors(load(tt("500 ms")));   // 2 x 500000
    const std::string over = tt("500.001 ms");                                 // 2 x 500001
    EXPECT_TRUE(starts_with(only_error(load(over)), at(over, "500.001 ms") +
                                                        ": network.cluster_cycle: the TT schedule has 1000002 transmissions"))
        << only_error(load(over));
}

// Local clocks run at most twice simulation time (drift < 100 %): a run of at most 30 days keeps
// every local time within 64-bit picoseconds (2^63 ps = 106.75 days).
TEST(Time, RunsOfAtMostThirtyDays) {
    ASSERT_EQ(scenario_limits::max_duration, 2'592'000LL * 1'000'000'000'000LL);
    ASSERT_LT(2 * scenario_limits::max_duration + scenario_limits::max_duration / 10, INT64_MAX);
    const auto run = [](const std::string& duration) {
        std::string text = network;
        text.replace(text.find("duration: 1 s"), 13, "duration: " + duration);
        return text;
    };
    EXPECT_TRUE(load(run("2592000 s")).ok()) << all_errors(load(run("2592000 s")));
    const std::string by_1ps = run("2592000.000000000001 s");
    const std::string e = only_error(load(by_1ps));
    EXPECT_TRUE(starts_with(e, at(by_1ps, "2592000.0") + ": duration: duration ")) << e;
    EXPECT_NE(e.find("is longer than the longest run, 30 days"), std::string::npos) << e;
    const std::string over = run("2592001 s");
    EXPECT_TRUE(starts_with(only_error(load(over)),
                            at(over, "2592001 s") + ": duration: duration 2592001 s is longer than the longest run"))
        << only_error(load(over));
}

} // namespace
} // namespace tte::cosim
