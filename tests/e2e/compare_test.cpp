// ttesim compare: child runs, one table, overlay plots, exit codes.
#include <gtest/gtest.h>

#include <filesystem>

#include "tests/e2e/e2e_support.h"
#include "tests/support/test_paths.h"

namespace tte::test {
namespace {

TEST(compare, two_variants_give_a_table_csv_and_plots) {
    const std::string dir = scratch_dir("compare_two");
    std::string out;
    ASSERT_EQ(ttesim("compare topologies/acc_ideal.yaml topologies/acc_10ms_sync.yaml --duration '2 s' --out " + dir, &out), 0)
        << out;
    EXPECT_NE(out.find("acc_ideal"), std::string::npos) << out;
    EXPECT_NE(out.find("acc_10ms_sync"), std::string::npos) << out;
    const auto csv = split(read_file(dir + "/compare.csv"), '\n');
    ASSERT_EQ(csv.size(), 3u);   // header + two variants
    EXPECT_EQ(csv[1].rfind("acc_ideal,", 0), 0u);
    for (const char* f : {"velocity.svg", "velocity_zoom.svg", "gap.svg", "compare.md", "acc_ideal/plant.json",
                          "acc_10ms_sync/signals.csv"})
        EXPECT_TRUE(std::filesystem::exists(dir + "/" + f)) << f;
    EXPECT_NE(read_file(dir + "/velocity.svg").find("acc_10ms_sync"), std::string::npos);   // in the legend
}

TEST(compare, a_scenario_without_plant_is_reported_and_exits_one) {
    const std::string dir = scratch_dir("compare_noplant");
    std::string out;
    EXPECT_EQ(ttesim("compare topologies/two_node_loop.yaml --out " + dir, &out), 1) << out;
    EXPECT_NE(out.find("no plant figures"), std::string::npos) << out;
}

TEST(compare, bad_usage_exits_two) {
    std::string out;
    EXPECT_EQ(ttesim("compare", &out), 2) << out;
    EXPECT_EQ(ttesim("compare topologies/nope.yaml", &out), 2) << out;
    EXPECT_NE(out.find("cannot read 'topologies/nope.yaml'"), std::string::npos) << out;
    EXPECT_EQ(ttesim("compare topologies/acc_ideal.yaml --zoom 45,25", &out), 2) << out;
}

} // namespace
} // namespace tte::test
