// Scripted faults in the assembled network (scenario `faults:`): each kind acts at its
// instants, on exactly its target, and is named by the drops and the traces. The scenarios
// are those of validation/faults/ (their headers draw them), shortened where that suffices.
// Each TEST runs one simulation (its own process). Expected figures are derived by hand:
// 100 Mbit/s, 64 B frames: wire time 72 B x 80 ns = 5.76 us, with the IFG 6.72 us.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>

#include "cosim/elab/simulation.h"
#include "tests/e2e/e2e_support.h"
#include "tests/support/bench.h"
#include "ttethernet/endsystem/end_system.h"

namespace tte {
namespace {

std::string scenario_text(const std::string& name) {
    std::ifstream in(test::source_path("validation/faults/" + name));
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

cosim::load_options with(std::vector<std::pair<std::string, std::string>> sets) {
    cosim::load_options o;
    o.overrides = std::move(sets);
    return o;
}

constexpr ps_t us = ps_per_us;
constexpr ps_t ms = ps_per_ms;

// PCFs as they leave a device: when and what they carry.
struct pcf_log : network_observer {
    struct sent {
        std::uint16_t device;
        ps_t first_bit;
        std::uint32_t membership, cycle;
        std::uint8_t type;
    };
    std::vector<sent> out;
    std::uint16_t port_filter = 0;   // one port per device: a PCF goes out on every port
    void on_transmit(port_id at, const frame& f, ps_t a, ps_t) override {
        if (f.cls == traffic_class::pcf && at.port == port_filter && f.source_device == at.device)
            out.push_back({at.device, a, f.pcf.membership_new, f.pcf.integration_cycle, f.pcf.type});
    }
    // The IN of `device` in the cycle whose dispatch is nearest to `t`.
    const sent* in_near(std::uint16_t device, ps_t t) const {
        const sent* best = nullptr;
        for (const sent& s : out)
            if (s.device == device && s.type == 0x2 && (!best || std::llabs(s.first_bit - t) < std::llabs(best->first_bit - t)))
                best = &s;
        return best;
    }
};

TEST(faults, a_babbling_rc_idiot_sends_at_its_interval_and_the_policer_drops_exactly_those_frames) {
    test::bench b(scenario_text("babble_rc.yaml"));
    b.run();
    const auto es1 = static_cast<std::uint16_t>(b.device("es1"));
    const auto sw1 = static_cast<std::uint16_t>(b.device("sw1"));
    // es1 sends VL 20 at 20.01 ms + k x 20 us, k = 0..1999 (the last before 60 ms), with
    // sequence numbers from babble_seq_base, besides its 100 regular frames at k ms.
    std::vector<ps_t> babbled;
    std::size_t regular = 0;
    for (const auto& t : b.rec.sent_by(es1, traffic_class::rc, 20)) {
        if (t.seq >= end_system::babble_seq_base) babbled.push_back(t.first_bit);
        else ++regular;
    }
    ASSERT_EQ(babbled.size(), 2000u);
    for (std::size_t k = 0; k < babbled.size(); ++k)
        ASSERT_EQ(babbled[k], 20'010 * us + static_cast<ps_t>(k) * 20 * us) << "babble frame " << k;
    EXPECT_EQ(regular, 100u);
    // At sw1 every babble frame is policed (it comes < BAG - jitter = 995 us after the regular
    // frame of its millisecond) and no regular frame is.
    std::size_t policed = 0;
    for (const auto& d : b.rec.drops) {
        ASSERT_EQ(d.why, drop_reason::rc_policing);
        ASSERT_EQ(d.at.device, sw1);
        ASSERT_GE(d.seq, end_system::babble_seq_base);
        ++policed;
    }
    EXPECT_EQ(policed, 2000u);
    EXPECT_EQ(b.rec.delivered_to(static_cast<std::uint16_t>(b.device("es3")), traffic_class::rc, 20).size(), 100u);
}

TEST(faults, a_babbling_tt_idiot_is_dropped_outside_the_window_and_stops_at_until) {
    test::bench b(scenario_text("babble_tt.yaml"));
    b.run();
    const auto es1 = static_cast<std::uint16_t>(b.device("es1"));
    std::size_t babbled = 0;
    for (const auto& t : b.rec.sent_by(es1, traffic_class::tt, 10))
        if (t.seq >= end_system::babble_seq_base) {
            ++babbled;
            EXPECT_GE(t.first_bit, 20'025 * us);
            EXPECT_LT(t.first_bit, 40 * ms);   // until: the babbling stops
        }
    EXPECT_EQ(babbled, 400u);   // (40 ms - 20.025 ms) / 50 us, rounded up
    EXPECT_EQ(b.rec.drops.size(), 400u);
    for (const auto& d : b.rec.drops) EXPECT_EQ(d.why, drop_reason::tt_outside_window);
}

TEST(faults, a_corrupting_link_drops_every_nth_frame_at_the_receiver_as_bad_fcs) {
    test::bench b(scenario_text("corrupt.yaml"));
    struct corrupt_log : network_observer {
        std::vector<std::pair<port_id, std::uint32_t>> seen;
        void on_corrupt(port_id at, const frame& f, ps_t, ps_t) override { seen.push_back({at, f.seq}); }
    } log;
    b.top().attach(&log);
    b.run();
    const auto es3 = static_cast<std::uint16_t>(b.device("es3"));
    // Frames reaching es3 in 20.5..60.5 ms, in order (arrival 19.62 us after the send): per
    // 2 ms from 20.5 ms VL 30 (20.7 ms), 20 (21.0), 10 (21.3), 20 (22.0), 10 (22.3): 100 in all;
    // positions 4, 8, ..., 100 are corrupted: 25, reported at es3's port as bad_fcs.
    ASSERT_EQ(b.rec.drops.size(), 25u);
    ASSERT_EQ(log.seen.size(), 25u);
    std::map<std::uint16_t, int> per_vl;
    for (std::size_t i = 0; i < b.rec.drops.size(); ++i) {
        const auto& d = b.rec.drops[i];
        EXPECT_EQ(d.why, drop_reason::bad_fcs);
        EXPECT_EQ(d.at.device, es3);
        EXPECT_EQ(log.seen[i].first.device, es3);
        EXPECT_EQ(log.seen[i].second, d.seq);
        EXPECT_GE(d.when, 20'500 * us);
        EXPECT_LE(d.when, 60'500 * us);
        ++per_vl[d.vl];
    }
    EXPECT_EQ(per_vl[10], 10);
    EXPECT_EQ(per_vl[20], 10);
    EXPECT_EQ(per_vl[30], 5);
    // The 4th frame of the window is VL 20 of 22 ms: seq 22.
    EXPECT_EQ(b.rec.drops.front().vl, 20);
    EXPECT_EQ(b.rec.drops.front().seq, 22u);
    EXPECT_EQ(b.rec.delivered_to(es3, traffic_class::tt, 10).size(), 90u);
}

TEST(faults, a_late_sm_sends_its_in_pcfs_offset_late_only_while_the_fault_lasts) {
    test::bench b(scenario_text("sm_late.yaml"), with({{"duration", "160 ms"}}));
    pcf_log log;
    b.top().attach(&log);
    b.run();
    const auto sm1 = static_cast<std::uint16_t>(b.device("sm1"));
    const auto sm2 = static_cast<std::uint16_t>(b.device("sm2"));
    // Synchronised SMs dispatch their INs within the precision of each other (160 ns here);
    // sm2's leave 3 us late from 50.3 ms to 150.3 ms.
    int checked = 0;
    for (const auto& s : log.out) {
        if (s.device != sm1 || s.type != 0x2 || s.first_bit < 10 * ms) continue;
        const auto* other = log.in_near(sm2, s.first_bit);
        ASSERT_NE(other, nullptr);
        const ps_t late = other->first_bit - s.first_bit;
        const bool faulty = s.first_bit > 50'300 * us && s.first_bit < 150'300 * us;
        if (faulty) EXPECT_NEAR(static_cast<double>(late), 3e6, 0.3e6) << "at " << s.first_bit;
        else EXPECT_LT(std::llabs(late), 300'000) << "at " << s.first_bit;
        EXPECT_EQ(other->cycle, s.cycle);
        ++checked;
    }
    EXPECT_GT(checked, 140);
}

TEST(faults, an_early_sm_sends_the_next_rounds_in_offset_early_with_its_cycle) {
    test::bench b(scenario_text("sm_early.yaml"), with({{"duration", "160 ms"}}));
    pcf_log log;
    b.top().attach(&log);
    b.run();
    const auto sm1 = static_cast<std::uint16_t>(b.device("sm1"));
    const auto sm2 = static_cast<std::uint16_t>(b.device("sm2"));
    int early = 0;
    for (const auto& s : log.out) {
        if (s.device != sm1 || s.type != 0x2 || s.first_bit < 52 * ms || s.first_bit > 150 * ms) continue;
        const auto* other = log.in_near(sm2, s.first_bit);
        ASSERT_NE(other, nullptr);
        EXPECT_NEAR(static_cast<double>(s.first_bit - other->first_bit), 3e6, 0.3e6) << "at " << s.first_bit;
        EXPECT_EQ(other->cycle, s.cycle) << "an early IN carries the cycle it is early for";
        ++early;
    }
    EXPECT_GT(early, 95);
    // One IN per cycle: the on-time IN of each faulty round is withheld (none within 1 us of sm1's).
    for (const auto& s : log.out)
        if (s.device == sm2 && s.type == 0x2 && s.first_bit > 52 * ms && s.first_bit < 150 * ms) {
            const auto* ref = log.in_near(sm1, s.first_bit);
            EXPECT_GT(std::llabs(ref->first_bit - s.first_bit), 1'000'000);
        }
}

TEST(faults, a_faulty_sm_carries_the_wrong_membership_only_while_the_fault_lasts) {
    test::bench b(scenario_text("sm_membership.yaml"), with({{"duration", "160 ms"}}));
    pcf_log log;
    b.top().attach(&log);
    b.run();
    const auto sm2 = static_cast<std::uint16_t>(b.device("sm2"));
    int wrong = 0, own = 0;
    for (const auto& s : log.out) {
        if (s.device != sm2) continue;
        const bool faulty = s.first_bit >= 50'300 * us && s.first_bit < 150'300 * us;
        EXPECT_EQ(s.membership, faulty ? 0x1u : 0x2u) << "at " << s.first_bit;   // sm1's bit / its own (bit 1)
        (faulty ? wrong : own) += 1;
    }
    EXPECT_EQ(wrong, 100);   // one IN per 1 ms cycle for 100 ms
    EXPECT_GT(own, 50);
}

TEST(faults, a_drift_fault_sets_the_clock_rate_at_its_instant) {
    test::bench b(scenario_text("drift_corrected.yaml"), with({{"duration", "60 ms"}}));
    auto& sm3 = b.top().device(static_cast<std::size_t>(b.device("sm3")));
    b.run_for(50 * ms);
    EXPECT_NE(sm3.clock().drift_ppb(), 500'000);
    b.run_for(1 * ms);
    EXPECT_EQ(sm3.clock().drift_ppb(), 500'000);
}

TEST(faults, a_restarted_sm_sends_nothing_while_off_and_integrates_again_from_power_on) {
    const std::string dir = test::scratch_dir("faults_restart");
    cosim::load_options o = with({{"duration", "100 ms"}});
    auto r = cosim::load_scenario_text(scenario_text("restart.yaml"), "restart.yaml", o);
    ASSERT_TRUE(r.ok());
    cosim::run_options ro;
    ro.out_dir = dir;
    cosim::simulation sim(*r.value, ro);
    test::recorder rec;
    sim.top().attach(&rec);
    std::ostringstream log;
    sim.run(log);
    const auto sm3 = static_cast<std::uint16_t>(r.value->device_index("sm3"));
    for (const auto& t : rec.transmits) {
        if (t.at.device == sm3) {
            EXPECT_TRUE(t.first_bit < 50'300 * us || t.first_bit >= 80'300 * us) << t.first_bit;
        }
    }
    // Every drop at sm3 is device_down while it is off: 2 CMs x 30 cycles.
    int down = 0;
    for (const auto& d : rec.drops) {
        EXPECT_EQ(d.why, drop_reason::device_down);
        EXPECT_EQ(d.at.device, sm3);
        EXPECT_GE(d.when, 50'300 * us);
        EXPECT_LE(d.when, 80'300 * us);
        ++down;
    }
    EXPECT_EQ(down, 60);
    // The trace: the fault's markers, then the new life from INIT at 80.3 ms to STABLE.
    const std::string csv = test::read_file(dir + "/sync.csv");
    EXPECT_NE(csv.find("50300000000,sm3,fault,,start,0,\"sm3 restart\"\n"), std::string::npos);
    EXPECT_NE(csv.find("80300000000,sm3,fault,,end,0,\"sm3 restart\"\n"), std::string::npos);
    EXPECT_NE(csv.find("80300000000,sm3,state,INIT,INTEGRATE,0,\"power-on\"\n"), std::string::npos);
    EXPECT_EQ(sim.sync()->device(sm3)->state, sync_state::stable);
    // The precision monitor counts the devices in SYNC/STABLE that are powered: all seven
    // (5 SMs, 2 CMs) once the cluster is up, six while sm3 is off (its last life's role
    // stays STABLE but it is not powered) and until its new life reaches SYNC, seven again
    // at the end.
    int before = 0, during = 0;
    std::string last_count;
    for (const auto& line : test::split(csv, '\n')) {
        const auto f = test::split(line, ',');
        if (f.size() < 5 || f[2] != "precision") continue;
        const ps_t at = std::stoll(f[0]);
        if (at >= 10 * ms && at < 50'300 * us) {
            EXPECT_EQ(f[4], "7") << line;
            ++before;
        } else if (at >= 50'300 * us && at <= 80'300 * us) {
            EXPECT_EQ(f[4], "6") << line;
            ++during;
        }
        last_count = f[4];
    }
    // Samples every 125 us (8 per 1 ms cycle) from 0: 10.000 .. 50.250 ms are 323, 50.375 ..
    // 80.250 ms are 240.
    EXPECT_EQ(before, 323);
    EXPECT_EQ(during, 240);
    EXPECT_EQ(last_count, "7");
    // drops.csv names the fault of every one of them.
    const auto lines = test::split(test::read_file(dir + "/drops.csv"), '\n');
    int named = 0;
    for (std::size_t i = 1; i < lines.size(); ++i)
        if (!lines[i].empty()) {
            EXPECT_EQ(lines[i].substr(lines[i].rfind(',') + 1), "sm3 restart") << lines[i];
            ++named;
        }
    EXPECT_EQ(named, 60);
}

} // namespace
} // namespace tte
