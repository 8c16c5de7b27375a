// The switch's MAC table: learns, relearns a moved station, ignores multicast sources, and
// keeps every entry through its growth (a core switch of a large network learns thousands).
#include "ttethernet/switch/mac_table.h"

#include <gtest/gtest.h>

#include <cstdint>

namespace tte {
namespace {

mac_address station(std::uint64_t n) { return mac_address::from_u64(0x0a0000000000ull + n); }

TEST(mac_table, an_unknown_station_has_no_port) {
    mac_table t;
    EXPECT_EQ(t.find(station(1)), -1);
    t.learn(station(1), 3);
    EXPECT_EQ(t.find(station(1)), 3);
    EXPECT_EQ(t.find(station(2)), -1);
}

TEST(mac_table, a_station_that_moves_is_found_behind_its_new_port) {
    mac_table t;
    t.learn(station(7), 1);
    t.learn(station(7), 4);
    EXPECT_EQ(t.find(station(7)), 4);
    EXPECT_EQ(t.size(), 1u);
}

TEST(mac_table, multicast_sources_are_never_learned) {
    mac_table t;
    t.learn(mac_address::broadcast(), 2);
    t.learn(mac_address::from_u64(0x01005e000001ull), 2);   // an IPv4 multicast group
    EXPECT_EQ(t.size(), 0u);
    EXPECT_EQ(t.find(mac_address::broadcast()), -1);
}

TEST(mac_table, thousands_of_stations_keep_their_ports_through_growth) {
    mac_table t;
    // Consecutive MACs and MACs that differ only in their second and third bytes (both must spread).
    for (std::uint64_t n = 0; n < 3000; ++n) {
        t.learn(station(n), static_cast<std::uint16_t>(n % 48));
        t.learn(mac_address::from_u64((n << 24) | 0x0200'0000'0000ull), static_cast<std::uint16_t>(n % 7 + 100));
    }
    EXPECT_EQ(t.size(), 6000u);
    for (std::uint64_t n = 0; n < 3000; ++n) {
        ASSERT_EQ(t.find(station(n)), static_cast<int>(n % 48)) << n;
        ASSERT_EQ(t.find(mac_address::from_u64((n << 24) | 0x0200'0000'0000ull)), static_cast<int>(n % 7 + 100)) << n;
    }
    EXPECT_EQ(t.find(station(3000)), -1);
    // The highest port number there is.
    t.learn(station(5), 0xfffe);
    EXPECT_EQ(t.find(station(5)), 0xfffe);
}

} // namespace
} // namespace tte
