// A switch without a synchronisation role between two clusters: it relays every PCF it gets
// to its other ports, except a CM's PCF towards another CM (tte_switch.h).
//
//   sm1 -- cm1 --+          +-- cm2 -- sm2
//                +-- sw ----+
//                     |
//                    es            (no role: drops the PCFs that reach it)
#include <gtest/gtest.h>

#include "tests/support/bench.h"

namespace tte::test {
namespace {

const char* const two_clusters = R"(
name: pcf_relay
duration: 30 ms
network:
  integration_cycle: 1 ms
  cluster_cycle: 1 ms
  precision: 1 us
  sync:
    thresholds: { sm_integrate_to_sync: 1, sm_unsync_to_sync: 1, sm_tentative_to_sync: 1, sm_sync_sync: 1,
                  sm_stable_sync: 1, cm_integrate_to_sync: 1, cm_unsync_to_sync: 1, cm_tentative_to_sync: 1,
                  cm_sync_sync: 1, cm_stable_sync: 1, cm_wait_sync: 1, sm_tentative_sync_sync: 1,
                  cm_tentative_sync_sync: 1 }
  devices:
    - { name: sm1, kind: end_system, sync: SM }
    - { name: sm2, kind: end_system, sync: SM }
    - { name: cm1, kind: switch, sync: CM }
    - { name: cm2, kind: switch, sync: CM }
    - { name: sw, kind: switch }
    - { name: es, kind: end_system }
  links:
    - { ends: [sm1, cm1], length: 10 m }
    - { ends: [sm2, cm2], length: 10 m }
    - { ends: [cm1, sw], length: 10 m }
    - { ends: [cm2, sw], length: 10 m }
    - { ends: [sw, es], length: 10 m }
)";

TEST(pcf_relay, a_plain_switch_relays_pcfs_but_not_from_one_cm_to_another) {
    bench b(two_clusters);
    b.run();
    const auto sw = static_cast<std::uint16_t>(b.device("sw"));
    const auto cm1 = static_cast<std::uint16_t>(b.device("cm1"));
    const auto cm2 = static_cast<std::uint16_t>(b.device("cm2"));
    // Ports of sw in link order: 0 towards cm1, 1 towards cm2, 2 towards es.
    std::size_t to_cm = 0, to_es = 0;
    for (const auto& t : b.rec.sent_by(sw, traffic_class::pcf)) (t.at.port == 2 ? to_es : to_cm)++;
    EXPECT_EQ(to_cm, 0u);
    // Every PCF a CM sends towards sw (port 1 of each: its SM's link comes first) goes on to es.
    std::size_t from_cms = 0;
    for (auto cm : {cm1, cm2})
        for (const auto& t : b.rec.sent_by(cm, traffic_class::pcf)) from_cms += t.at.port == 1;
    EXPECT_GE(from_cms, 2u * 25);   // both CMs, one compressed IN per 1 ms cycle once synchronised
    EXPECT_EQ(to_es, from_cms);
    // Each cluster synchronised on its own SM.
    for (const char* d : {"sm1", "sm2", "cm1", "cm2"})
        EXPECT_EQ(b.top().device(static_cast<std::size_t>(b.device(d))).role()->state(), sync_state::stable) << d;
}

} // namespace
} // namespace tte::test
