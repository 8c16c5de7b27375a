// Every input the frame-decoder and capture-reader fuzzers ever found a problem with
// (tests/fuzz/regressions/{pcf_decoder,pcap_reader}/), and their seed corpora, through the
// fuzzers' own entry points (tests/fuzz/*_entry.h): each must be handled cleanly.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "tests/fuzz/pcap_reader_entry.h"
#include "tests/fuzz/pcf_decoder_entry.h"
#include "tests/support/test_paths.h"

namespace tte::fuzz {
namespace {

using check_fn = std::string (*)(const std::uint8_t*, std::size_t);

// Runs every file of `dir` through `check`; returns how many there were.
std::size_t check_all(const std::string& dir, check_fn check) {
    std::vector<std::string> files;
    for (const auto& e : std::filesystem::directory_iterator(test::source_path(dir)))
        if (e.is_regular_file()) files.push_back(e.path().string());
    std::sort(files.begin(), files.end());
    for (const auto& f : files) {
        std::ifstream in(f, std::ios::binary);
        const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        EXPECT_EQ(check(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()), "") << f;
    }
    return files.size();
}

TEST(FuzzRegressions, PcfDecoder) { EXPECT_GE(check_all("tests/fuzz/regressions/pcf_decoder", check_pcf_decoder), 1u); }
TEST(FuzzRegressions, PcapReader) { EXPECT_GE(check_all("tests/fuzz/regressions/pcap_reader", check_pcap_reader), 1u); }
TEST(FuzzCorpus, PcfDecoder) { EXPECT_GE(check_all("tests/fuzz/corpus/pcf_decoder", check_pcf_decoder), 6u); }
TEST(FuzzCorpus, PcapReader) { EXPECT_GE(check_all("tests/fuzz/corpus/pcap_reader", check_pcap_reader), 6u); }

} // namespace
} // namespace tte::fuzz
