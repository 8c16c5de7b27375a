#include <gtest/gtest.h>

#include <limits>

#include "tests/plant/core/counting_plant.h"

namespace tte::plant::test {
namespace {

TEST(Plant, FindsVariablesByName) {
    counting_plant p;
    EXPECT_EQ(p.find("u"), counting_plant::u);
    EXPECT_EQ(p.find("s"), counting_plant::s);
    EXPECT_FALSE(p.find("x"));
    EXPECT_FALSE(p.find(""));
}

TEST(Plant, SetAcceptsOnlyFiniteInputs) {
    counting_plant p;
    p.set(counting_plant::u, 2);
    EXPECT_EQ(p.get(counting_plant::u), 2);
    EXPECT_THROW(p.set(counting_plant::n, 1), std::invalid_argument);
    EXPECT_THROW(p.set(7, 1), std::invalid_argument);
    EXPECT_THROW(p.set(counting_plant::u, std::numeric_limits<double>::infinity()), std::invalid_argument);
    try {
        p.set(counting_plant::s, 1);
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("s is an output"), std::string::npos);
    }
}

TEST(Plant, TimeIsTheCompensatedSumOfTheSteps) {
    counting_plant p;
    double naive = 0;
    for (int k = 0; k < 1000000; ++k) {
        p.step(1e-3);
        naive += 1e-3;
    }
    EXPECT_EQ(p.time(), 1000.0);   // exactly the double nearest to 10^6 x 0.001
    EXPECT_NE(naive, 1000.0);      // what plain summation gives (drifts by ~1e-10)
}

} // namespace
} // namespace tte::plant::test
