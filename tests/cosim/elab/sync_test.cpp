// AS6802 synchronisation running in the assembled network: startup, precision, late
// joiners, a fail-silent SM, cliques, and the PCFs on the wire. Each TEST runs one
// simulation (its own process). Expected times are derived by hand from the parameters of
// topologies/sync_medium.yaml (ticks of 80 ns):
//   listen timeout 12500, cs_offset 1548, ca_offset 3400, mtd 609, cmd 246 (80 + 5 + 161),
//   int cycle 12500 = 1 ms, num_stable_cycles 3, precision P = 80 ticks = 6.4 us.
#include <gtest/gtest.h>

#include <memory>

#include "cosim/elab/simulation.h"
#include "cosim/scenario/loader.h"
#include "tests/e2e/e2e_support.h"
#include "tests/support/bench.h"

namespace tte {
namespace {

constexpr ps_t tick = 80 * ps_per_ns;

struct sync_run {
    cosim::scenario scenario;
    std::unique_ptr<cosim::simulation> sim;
    test::recorder rec;
    cosim::run_report report;

    sync_run(const std::string& file, std::vector<std::pair<std::string, std::string>> overrides,
             const std::string& out_dir = "") {
        cosim::load_options o;
        o.overrides = std::move(overrides);
        auto r = cosim::load_scenario_file(test::source_path(file), o);
        if (!r.ok()) {
            std::string all;
            for (const auto& d : r.errors) all += d.to_string() + "\n";
            throw std::invalid_argument(all);
        }
        scenario = std::move(*r.value);
        cosim::run_options ro;
        ro.out_dir = out_dir;
        sim = std::make_unique<cosim::simulation>(scenario, ro);
        sim->top().attach(&rec);
    }
    void run() {
        std::ostringstream log;
        report = sim->run(log);
    }
    const traces::sync_trace& trace() const { return *sim->sync(); }
    const traces::sync_trace::device_summary& dev(const std::string& name) const {
        return *trace().device(static_cast<std::uint16_t>(scenario.device_index(name)));
    }
};

const char* const all_devices[] = {"sm1", "sm2", "sm3", "sm4", "sm5", "sm6", "sc1", "cm1", "cm2"};

TEST(sync_medium, every_device_reaches_stable_within_the_startup_bound_and_stays_precise) {
    sync_run r("topologies/sync_medium.yaml", {{"duration", "1.2 s"}});
    r.run();
    // §4.6 bound: listen + cs_offset + CA round trip (2 mtd + cmd) + ca_offset
    //   + (1 + num_stable_cycles) cycles, plus the CS relay (2 mtd: SM -> CM -> SM) and the
    //   sync evaluation pit within the last cycle (smc_scheduled_receive_pit + AW/2 =
    //   2 mtd + cmd + P = 1464 + 80 ticks):
    //   12500 + 1548 + 1464 + 3400 + 4 * 12500 + 1218 + 1544 = 71674 ticks = 5.73392 ms.
    const ps_t bound = 71'674 * tick;
    for (const char* d : all_devices) {
        const auto& s = r.dev(d);
        EXPECT_EQ(s.state, sync_state::stable) << d;
        ASSERT_GE(s.first_stable, 0) << d << " never reached STABLE";
        EXPECT_LE(s.first_stable, bound) << d;
        EXPECT_EQ(s.restarts, 0u) << d;
    }
    // Over 1,100+ integration cycles in SYNC/STABLE the clocks stay within P.
    EXPECT_GE(r.trace().precision_samples(), 8u * 1100u);
    EXPECT_LE(r.trace().worst_precision(), 80 * tick);
    EXPECT_GT(r.trace().worst_precision(), 0) << "clocks drift: a zero spread means nothing was measured";
    // TT runs on the synchronised time base: VL 10 reaches sc1 every cycle once sm1 is SYNC.
    EXPECT_EQ(r.sim->stats()->dropped(traffic_class::tt, drop_reason::tt_outside_window), 0u);
    EXPECT_GT(r.sim->stats()->delivered(traffic_class::tt), 1190u);
}

TEST(sync_medium, high_integrity_cms_relay_cs_and_ca_and_the_cluster_still_starts) {
    sync_run r("topologies/sync_medium.yaml", {{"duration", "100 ms"}, {"network.sync.integrity", "high"}});
    r.run();
    // The HI CM relays each CA instead of compressing: the round trip is 2 mtd, one cmd
    // (246 ticks) shorter, so the SMs start 19.68 us earlier than with SI CMs (5.7339 ms bound).
    for (const char* d : all_devices) {
        EXPECT_EQ(r.dev(d).state, sync_state::stable) << d;
        EXPECT_LE(r.dev(d).first_stable, (71'674 - 246) * tick) << d;
        EXPECT_EQ(r.dev(d).restarts, 0u) << d;
    }
    EXPECT_LE(r.trace().worst_precision(), 80 * tick);
}

// Every popcount threshold of the scenario set to `n` (as6802.md §4): with 6 SMs and n = 5 the
// cluster runs with one SM missing.
std::vector<std::pair<std::string, std::string>> thresholds(int n) {
    std::vector<std::pair<std::string, std::string>> out;
    for (const char* t :
         {"sm_integrate_to_sync", "sm_integrate_to_wait", "sm_unsync_to_sync", "sm_unsync_to_tentative",
          "sm_tentative_to_sync", "sm_tentative_sync_sync", "sm_sync_sync", "sm_stable_sync", "cm_integrate_to_sync",
          "cm_integrate_to_wait", "cm_unsync_to_sync", "cm_unsync_to_tentative", "cm_wait_sync", "cm_tentative_to_sync",
          "cm_tentative_sync_sync", "cm_sync_sync", "cm_stable_sync", "sc_integrate_to_sync", "sc_sync_sync",
          "sc_stable_sync"})
        out.push_back({std::string("network.sync.thresholds.") + t, std::to_string(n)});
    return out;
}

// Every state transition, in order.
struct state_log : network_observer {
    struct change {
        std::uint16_t device;
        sync_state from, to;
        std::string reason;
        ps_t when;
    };
    std::vector<change> changes;
    void on_sync_state(std::uint16_t d, sync_state a, sync_state b, const char* why, ps_t t) override {
        changes.push_back({d, a, b, why, t});
    }
    std::vector<change> of(int device) const {
        std::vector<change> out;
        for (const auto& c : changes)
            if (c.device == device) out.push_back(c);
        return out;
    }
};

TEST(sync_medium, a_late_sm_integrates_without_a_new_coldstart) {
    auto o = thresholds(5);
    o.push_back({"duration", "100 ms"});
    o.push_back({"network.devices.sm6.power_on", "50 ms"});
    sync_run r("topologies/sync_medium.yaml", o);
    state_log log;
    r.sim->top().attach(&log);
    r.run();
    for (const char* d : all_devices) {
        EXPECT_EQ(r.dev(d).state, sync_state::stable) << d;
        EXPECT_EQ(r.dev(d).restarts, 0u) << d;
    }
    // sm6 powers on into a running cluster: it adopts a compressed IN and never coldstarts.
    const auto sm6 = log.of(r.scenario.device_index("sm6"));
    ASSERT_GE(sm6.size(), 3u);
    EXPECT_EQ(sm6.front().when, 50 * ps_per_ms);
    for (const auto& c : sm6) {
        EXPECT_NE(c.to, sync_state::unsync) << c.reason;
        EXPECT_NE(c.to, sync_state::flood) << c.reason;
    }
    EXPECT_GT(r.dev("sm6").first_stable, 50 * ps_per_ms);
    // Within one listen timeout plus the stable cycles: 50 + 1 + 1 + 3 cycles of 1 ms.
    EXPECT_LT(r.dev("sm6").first_stable, 56 * ps_per_ms);
    // Nobody else changed state after sm6 powered on: no new coldstart.
    for (const auto& c : log.changes) {
        if (c.device != r.scenario.device_index("sm6")) {
            EXPECT_LT(c.when, 50 * ps_per_ms) << c.reason;
        }
    }
}

TEST(sync_medium, one_fail_silent_sm_causes_no_restart_when_thresholds_allow) {
    auto o = thresholds(5);
    o.push_back({"duration", "200 ms"});
    o.push_back({"faults", "[{at: 100 ms, device: sm3, fail: silent}]"});
    sync_run r("topologies/sync_medium.yaml", o);
    r.run();
    for (const char* d : all_devices) {
        if (std::string(d) == "sm3") continue;
        EXPECT_EQ(r.dev(d).state, sync_state::stable) << d;
        EXPECT_EQ(r.dev(d).restarts, 0u) << d;
    }
    EXPECT_LE(r.trace().worst_precision(), 80 * tick);
    // The same fault with every threshold at 6 breaks the cluster: the rule is really applied.
    EXPECT_GT(r.sim->stats()->dropped(drop_reason::device_down), 0u);
}

TEST(sync_medium, one_fail_silent_sm_forces_a_restart_when_all_six_are_required) {
    sync_run r("topologies/sync_medium.yaml", {{"duration", "200 ms"}, {"faults", "[{at: 100 ms, device: sm3, fail: silent}]"}});
    r.run();
    std::uint32_t restarts = 0;
    for (const char* d : all_devices) restarts += r.dev(d).restarts;
    EXPECT_GT(restarts, 0u);
}

TEST(sync_clique, a_healed_partition_ends_in_one_clique_with_every_device_stable) {
    const std::string out = test::scratch_dir("sync_clique");
    sync_run r("topologies/sync_clique.yaml", {}, out);
    state_log log;
    r.sim->top().attach(&log);
    r.run();
    for (std::size_t i = 0; i < r.scenario.network.devices.size(); ++i) {
        const auto& d = r.scenario.network.devices[i];
        if (d.sync == sync_role_kind::none) continue;
        EXPECT_EQ(r.dev(d.name).state, sync_state::stable) << d.name;
    }
    // The trace shows how: a clique detection and the restart it caused.
    bool clique = false, restart = false;
    for (const auto& c : log.changes) {
        if (c.reason.find("clique") != std::string::npos) clique = true;
        if (c.from == sync_state::sync || c.from == sync_state::stable) restart |= c.to == sync_state::integrate || c.to == sync_state::unsync;
    }
    EXPECT_TRUE(clique);
    EXPECT_TRUE(restart);
    // The smaller clique (sm5, sm6, cm2) is the one that yields; the larger never restarts.
    for (const char* d : {"sm1", "sm2", "sm3", "sm4", "cm1"}) EXPECT_EQ(r.dev(d).restarts, 0u) << d;
    for (const char* d : {"sm5", "sm6", "cm2"}) EXPECT_EQ(r.dev(d).restarts, 1u) << d;
    // While partitioned, the two cliques run 400 us apart; once merged (all STABLE again by
    // 36 ms) every precision sample is within P = 6.4 us.
    std::size_t after = 0;
    for (const auto& line : test::split(test::read_file(out + "/sync.csv"), '\n')) {
        const auto f = test::split(line, ',');
        if (f.size() < 6 || f[2] != "precision") continue;
        if (std::atoll(f[0].c_str()) < 36 * ps_per_ms) continue;
        ++after;
        EXPECT_LE(std::atoll(f[5].c_str()), 80 * tick) << line;
    }
    EXPECT_GT(after, 100u);
}

TEST(sync_medium, same_seed_gives_the_same_sync_trace_and_pcap_another_seed_does_not) {
    std::string out[3];
    for (int i = 0; i < 3; ++i) {
        out[i] = test::scratch_dir("sync_seed_" + std::to_string(i));
        std::string log;
        ASSERT_EQ(test::ttesim("run topologies/sync_medium.yaml --quiet --duration '30 ms' --out '" + out[i] + "'" +
                                   (i == 2 ? " --seed 2" : ""),
                               &log),
                  0)
            << log;
    }
    EXPECT_EQ(test::read_file(out[0] + "/sync.csv"), test::read_file(out[1] + "/sync.csv"));
    EXPECT_EQ(test::read_file(out[0] + "/cm1.pcap"), test::read_file(out[1] + "/cm1.pcap"));
    EXPECT_NE(test::read_file(out[0] + "/sync.csv"), test::read_file(out[2] + "/sync.csv"));
}

// PCFs seen at one device's ports, as the model reported them.
struct pcf_log : network_observer {
    std::uint16_t device;
    struct row {
        ps_t first_bit;
        pcf_fields f;
    };
    std::vector<row> rows;
    explicit pcf_log(std::uint16_t d) : device(d) {}
    void on_transmit(port_id at, const frame& f, ps_t first, ps_t) override { note(at, f, first); }
    void on_receive(port_id at, const frame& f, ps_t first, ps_t) override { note(at, f, first); }
    void note(port_id at, const frame& f, ps_t first) {
        if (at.device == device && f.cls == traffic_class::pcf) rows.push_back({first, f.pcf});
    }
};

TEST(sync_medium, tshark_decodes_every_pcf_of_a_startup_with_the_fields_the_model_used) {
    if (!test::have_tshark()) GTEST_SKIP() << "tshark not installed";
    const std::string out = test::scratch_dir("sync_pcap");
    sync_run r("topologies/sync_medium.yaml", {{"duration", "10 ms"}}, out);
    pcf_log log(static_cast<std::uint16_t>(r.scenario.device_index("cm1")));
    r.sim->top().attach(&log);
    r.run();
    std::string text;
    ASSERT_EQ(test::run_command("(tshark -r '" + out + "/cm1.pcap' -Y tte_pcf -T fields -e frame.time_epoch -e tte_pcf.type "
                                "-e tte_pcf.ic -e tte_pcf.mn -e tte_pcf.tc -e tte_pcf.sd -e tte_pcf.sp 2>/dev/null)",
                                &text),
              0);
    std::vector<std::vector<std::string>> wire;
    for (const auto& line : test::split(text, '\n'))
        if (!line.empty()) wire.push_back(test::split(line, '\t'));
    // Startup: CS, relayed CS, CA, compressed CA, then IN every cycle: all of them decode.
    ASSERT_EQ(wire.size(), log.rows.size());
    ASSERT_GT(wire.size(), 100u);
    std::stable_sort(log.rows.begin(), log.rows.end(), [](auto& a, auto& b) { return a.first_bit < b.first_bit; });
    bool saw[16] = {};
    for (std::size_t i = 0; i < wire.size(); ++i) {
        const auto& w = wire[i];
        const auto& m = log.rows[i];
        ASSERT_GE(w.size(), 7u);
        const ps_t ns = m.first_bit / 1000;
        char ts[32];
        std::snprintf(ts, sizeof ts, "%lld.%09lld", static_cast<long long>(ns / 1'000'000'000),
                      static_cast<long long>(ns % 1'000'000'000));
        EXPECT_EQ(w[0], ts) << "PCF " << i;
        EXPECT_EQ(std::strtoul(w[1].c_str(), nullptr, 0), m.f.type) << "PCF " << i;
        EXPECT_EQ(std::strtoul(w[2].c_str(), nullptr, 0), m.f.integration_cycle) << "PCF " << i;
        EXPECT_EQ(std::strtoul(w[3].c_str(), nullptr, 0), m.f.membership_new) << "PCF " << i;
        EXPECT_EQ(std::strtoull(w[4].c_str(), nullptr, 0), m.f.transparent_clock) << "PCF " << i;
        EXPECT_EQ(std::strtoul(w[5].c_str(), nullptr, 0), 2u);   // sync domain
        EXPECT_EQ(std::strtoul(w[6].c_str(), nullptr, 0), 4u);   // sync priority
        saw[m.f.type & 0xf] = true;
    }
    EXPECT_TRUE(saw[0x4] && saw[0x8] && saw[0x2]) << "a startup has CS, CA and IN";
}

} // namespace
} // namespace tte
