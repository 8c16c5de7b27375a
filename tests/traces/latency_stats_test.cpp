// latency_stats fed by hand: exact statistics for known latencies, counters, and the reports.
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "tests/support/test_paths.h"
#include "tests/traces/trace_test_frames.h"
#include "traces/latency_stats.h"

namespace tte {
namespace {

using test::node1;
using test::node2;
using test::sw0;
using traces::latency_stats;

// Delivers `f` at node `dest` `latency` ps after it left its source at `tx`.
void deliver(latency_stats& s, frame& f, std::uint16_t dest, ps_t tx, ps_t latency) {
    f.source_tx = tx;
    s.on_deliver(dest, f, tx + latency);
}

std::string read_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// --- a minimal JSON reader: enough to prove the output parses and to look values up ------

struct json {
    enum kind_t { null, boolean, number, string, array, object } kind = null;
    std::string text;                                      // number (as written) or string
    std::vector<json> items;                               // array
    std::vector<std::pair<std::string, json>> members;     // object, in file order

    const json& operator[](const std::string& key) const {
        for (const auto& [k, v] : members)
            if (k == key) return v;
        throw std::out_of_range("no key " + key);
    }
    const json& operator[](std::size_t i) const { return items.at(i); }
};

class json_parser {
  public:
    explicit json_parser(std::string s) : s_(std::move(s)) {}
    json parse() {
        json v = value();
        skip_space();
        if (i_ != s_.size()) fail("trailing characters");
        return v;
    }

  private:
    [[noreturn]] void fail(const std::string& what) {
        throw std::runtime_error("JSON: " + what + " at offset " + std::to_string(i_));
    }
    void skip_space() {
        while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
    }
    void expect(char c) {
        skip_space();
        if (i_ >= s_.size() || s_[i_] != c) fail(std::string("expected '") + c + "'");
        ++i_;
    }
    bool next_is(char c) {
        skip_space();
        return i_ < s_.size() && s_[i_] == c;
    }
    json value() {
        skip_space();
        if (i_ >= s_.size()) fail("unexpected end");
        const char c = s_[i_];
        if (c == '{') return object();
        if (c == '[') return array();
        if (c == '"') return json{json::string, string_body(), {}, {}};
        if (c == '-' || std::isdigit(static_cast<unsigned char>(c))) return number();
        for (const char* word : {"true", "false", "null"}) {
            if (s_.compare(i_, std::strlen(word), word) == 0) {
                i_ += std::strlen(word);
                return json{word[0] == 'n' ? json::null : json::boolean, word, {}, {}};
            }
        }
        fail("unexpected character");
    }
    json object() {
        json v{json::object, "", {}, {}};
        expect('{');
        if (next_is('}')) return ++i_, v;
        do {
            skip_space();
            if (!next_is('"')) fail("expected a key");
            std::string key = string_body();
            expect(':');
            v.members.emplace_back(std::move(key), value());
        } while (next_is(',') && ++i_);
        expect('}');
        return v;
    }
    json array() {
        json v{json::array, "", {}, {}};
        expect('[');
        if (next_is(']')) return ++i_, v;
        do v.items.push_back(value());
        while (next_is(',') && ++i_);
        expect(']');
        return v;
    }
    std::string string_body() {
        ++i_;   // opening quote
        std::string out;
        while (i_ < s_.size() && s_[i_] != '"') {
            if (static_cast<unsigned char>(s_[i_]) < 0x20) fail("control character in string");
            if (s_[i_] == '\\') {
                if (++i_ >= s_.size()) fail("bad escape");
                if (s_[i_] == 'u') {
                    out += char(std::stoi(s_.substr(i_ + 1, 4), nullptr, 16));
                    i_ += 4;
                } else {
                    out += s_[i_];
                }
            } else {
                out += s_[i_];
            }
            ++i_;
        }
        if (i_ >= s_.size()) fail("unterminated string");
        ++i_;
        return out;
    }
    json number() {
        const std::size_t start = i_;
        if (s_[i_] == '-') ++i_;
        auto digits = [&] {
            const std::size_t from = i_;
            while (i_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[i_]))) ++i_;
            if (i_ == from) fail("expected digits");
        };
        digits();
        if (i_ < s_.size() && s_[i_] == '.') {
            ++i_;
            digits();
        }
        return json{json::number, s_.substr(start, i_ - start), {}, {}};
    }
    std::string s_;
    std::size_t i_ = 0;
};

// --- statistics ----------------------------------------------------------------------------

TEST(latency_stats, known_latencies_give_exact_statistics) {
    latency_stats s(test::test_network());
    frame_pool pool;
    auto f = test::critical_frame(pool, traffic_class::tt, 100, 64);
    // 30.770, 30.771, 30.772 us: mean 30.771 us, jitter 2 ns, sample stddev exactly 1 ns.
    deliver(s, *f, node2, 10 * ps_per_ms, 30'770'000);
    deliver(s, *f, node2, 20 * ps_per_ms, 30'772'000);
    deliver(s, *f, node2, 30 * ps_per_ms, 30'771'000);
    const auto* st = s.find(traffic_class::tt, 100, node2);
    ASSERT_NE(st, nullptr);
    EXPECT_EQ(st->count, 3u);
    EXPECT_EQ(st->min, 30'770'000);
    EXPECT_EQ(st->max, 30'772'000);
    EXPECT_EQ(st->jitter(), 2'000);
    EXPECT_EQ(st->mean_ps_rounded(), 30'771'000);
    EXPECT_DOUBLE_EQ(static_cast<double>(st->mean_ps()), 30'771'000.0);
    EXPECT_NEAR(static_cast<double>(st->stddev_ps()), 1000.0, 1e-9);
    EXPECT_EQ(st->source_device, node1);
    EXPECT_EQ(st->destination_device, node2);
    EXPECT_EQ(s.delivered(traffic_class::tt), 3u);
    EXPECT_EQ(s.find(traffic_class::tt, 100, sw0), nullptr);
    EXPECT_EQ(s.find(traffic_class::rc, 100, node2), nullptr);
}

TEST(latency_stats, statistics_stay_exact_for_large_latencies) {
    latency_stats s(test::test_network());
    frame_pool pool;
    auto f = test::critical_frame(pool, traffic_class::rc, 7, 64);
    // Around 100 s, 1 ps apart: a double could not even hold the sums exactly.
    const ps_t base = 100 * ps_per_s + 1;
    for (int i = 0; i < 1000; ++i) deliver(s, *f, node2, 0, base + (i % 2));
    const auto* st = s.find(traffic_class::rc, 7, node2);
    ASSERT_NE(st, nullptr);
    EXPECT_EQ(st->jitter(), 1);
    EXPECT_EQ(st->mean_ps_rounded(), base + 1);   // 0.5 rounds away from zero
    EXPECT_NEAR(static_cast<double>(st->mean_ps() - static_cast<long double>(base)), 0.5, 1e-6);
    // 500 zeros and 500 ones: variance = 250 / 999.
    EXPECT_NEAR(static_cast<double>(st->stddev_ps()), std::sqrt(250.0 / 999.0), 1e-9);
}

TEST(latency_stats, single_sample_has_zero_stddev) {
    latency_stats s(test::test_network());
    frame_pool pool;
    auto f = test::critical_frame(pool, traffic_class::tt, 1, 64);
    deliver(s, *f, node2, 5, 12345);
    EXPECT_EQ(s.find(traffic_class::tt, 1, node2)->stddev_ps(), 0);
}

TEST(latency_stats, flows_are_keyed_by_class_vl_and_destination) {
    latency_stats s(test::test_network());
    frame_pool pool;
    auto tt = test::critical_frame(pool, traffic_class::tt, 5, 64);
    auto rc = test::critical_frame(pool, traffic_class::rc, 5, 64);
    auto be = test::be_frame(pool, 5, 64);
    deliver(s, *tt, node2, 0, 100);
    deliver(s, *tt, sw0, 0, 50);   // a multicast VL: a second destination is a second flow
    deliver(s, *rc, node2, 0, 200);
    deliver(s, *be, node2, 0, 300);
    be->vl = 6;
    deliver(s, *be, node2, 0, 400);
    EXPECT_EQ(s.flows().size(), 5u);
    EXPECT_EQ(s.find(traffic_class::tt, 5, node2)->min, 100);
    EXPECT_EQ(s.find(traffic_class::tt, 5, sw0)->min, 50);
    EXPECT_EQ(s.find(traffic_class::rc, 5, node2)->min, 200);
    EXPECT_EQ(s.find(traffic_class::be, 5, node2)->min, 300);
    EXPECT_EQ(s.find(traffic_class::be, 6, node2)->min, 400);
}

TEST(latency_stats, deliveries_without_source_tx_carry_no_sample) {
    latency_stats s(test::test_network());
    frame_pool pool;
    auto f = test::be_frame(pool, 1, 64);   // source_tx left at -1
    s.on_deliver(node2, *f, 1000);
    EXPECT_EQ(s.delivered(traffic_class::be), 1u);
    EXPECT_EQ(s.delivered_without_source_tx(), 1u);
    EXPECT_TRUE(s.flows().empty());
}

TEST(latency_stats, transmissions_aborts_and_drops_are_counted) {
    latency_stats s(test::test_network());
    frame_pool pool;
    auto tt = test::critical_frame(pool, traffic_class::tt, 1, 64);
    auto rc = test::critical_frame(pool, traffic_class::rc, 2, 64);
    auto be = test::be_frame(pool, 3, 1518);
    s.on_transmit({node1, 0}, *tt, 0, 1);
    s.on_transmit({sw0, 1}, *tt, 2, 3);   // the same frame on its second hop
    s.on_transmit({node1, 0}, *be, 4, 5);
    s.on_abort({node1, 0}, *be, 4, 5);
    s.on_drop({sw0, 0}, *rc, drop_reason::rc_policing, 10);
    s.on_drop({sw0, 0}, *rc, drop_reason::rc_policing, 11);
    s.on_drop({node2, 0}, *rc, drop_reason::rc_policing, 12);
    s.on_drop({sw0, 0}, *tt, drop_reason::tt_outside_window, 13);
    s.on_drop({sw0, 1}, *be, drop_reason::queue_full, 14);
    EXPECT_EQ(s.transmitted(traffic_class::tt), 2u);
    EXPECT_EQ(s.transmitted(traffic_class::be), 1u);
    EXPECT_EQ(s.transmitted(traffic_class::rc), 0u);
    EXPECT_EQ(s.aborted(traffic_class::be), 1u);
    EXPECT_EQ(s.aborted(), 1u);
    EXPECT_EQ(s.dropped(drop_reason::rc_policing), 3u);
    EXPECT_EQ(s.dropped(traffic_class::rc, drop_reason::rc_policing), 3u);
    EXPECT_EQ(s.dropped(traffic_class::rc, drop_reason::rc_policing, sw0), 2u);
    EXPECT_EQ(s.dropped(traffic_class::rc, drop_reason::rc_policing, node2), 1u);
    EXPECT_EQ(s.dropped(drop_reason::tt_outside_window), 1u);
    EXPECT_EQ(s.dropped(drop_reason::queue_full), 1u);
    EXPECT_EQ(s.dropped(drop_reason::no_route), 0u);
    EXPECT_EQ(s.total_dropped(), 5u);
}

// --- reports -------------------------------------------------------------------------------

// Two flows and a few drops, shared by the report tests.
latency_stats sample_stats(frame_pool& pool) {
    latency_stats s(test::test_network());
    auto tt = test::critical_frame(pool, traffic_class::tt, 100, 64);
    deliver(s, *tt, node2, 0, 30'770'000);
    deliver(s, *tt, node2, 0, 30'770'001);   // mean 30770000.5 ps
    auto be = test::be_frame(pool, 3, 1518);
    deliver(s, *be, node2, 0, 250'000'000);
    s.on_transmit({node1, 0}, *tt, 0, 1);
    s.on_drop({sw0, 0}, *be, drop_reason::queue_full, 5);
    s.on_drop({sw0, 0}, *be, drop_reason::queue_full, 6);
    return s;
}

TEST(latency_stats, summary_lists_flows_counts_and_drops) {
    frame_pool pool;
    const latency_stats s = sample_stats(pool);
    std::ostringstream out;
    s.print_summary(out);
    const std::string text = out.str();
    EXPECT_NE(text.find("TT VL 100 node1 -> node2: n=2 min= 30.770000 us mean= 30.770001 us max= 30.770001 us "
                        "jitter=0.000001 us"),
              std::string::npos)
        << text;
    EXPECT_NE(text.find("BE VL   3 node1 -> node2: n=1 min=250.000000 us"), std::string::npos) << text;
    EXPECT_NE(text.find("queue_full"), std::string::npos) << text;
    EXPECT_EQ(text.find("no drops"), std::string::npos) << text;
}

TEST(latency_stats, summary_says_no_drops) {
    latency_stats s(test::test_network());
    std::ostringstream out;
    s.print_summary(out);
    EXPECT_NE(out.str().find("Drops: no drops"), std::string::npos) << out.str();
}

TEST(latency_stats, csv_has_one_row_per_flow) {
    frame_pool pool;
    const latency_stats s = sample_stats(pool);
    const std::string path = test::scratch_dir("latency_stats_csv") + "/latency.csv";
    s.write_csv(path);
    std::istringstream in(read_file(path));
    std::vector<std::string> lines;
    for (std::string l; std::getline(in, l);) lines.push_back(l);
    ASSERT_EQ(lines.size(), 3u);
    EXPECT_EQ(lines[0], "class,vl,source,destination,count,min_ps,mean_ps,max_ps,jitter_ps,stddev_ps");
    EXPECT_EQ(lines[1], "TT,100,node1,node2,2,30770000,30770000.500,30770001,1,0.707");
    EXPECT_EQ(lines[2], "BE,3,node1,node2,1,250000000,250000000.000,250000000,0,0.000");
}

TEST(latency_stats, json_parses_and_holds_flows_counts_and_drops) {
    frame_pool pool;
    const latency_stats s = sample_stats(pool);
    const std::string path = test::scratch_dir("latency_stats_json") + "/latency.json";
    s.write_json(path);
    const json j = json_parser(read_file(path)).parse();
    ASSERT_EQ(j.kind, json::object);
    const json& flows = j["flows"];
    ASSERT_EQ(flows.items.size(), 2u);
    EXPECT_EQ(flows[0]["class"].text, "TT");
    EXPECT_EQ(flows[0]["vl"].text, "100");
    EXPECT_EQ(flows[0]["source"].text, "node1");
    EXPECT_EQ(flows[0]["destination"].text, "node2");
    EXPECT_EQ(flows[0]["count"].text, "2");
    EXPECT_EQ(flows[0]["min_ps"].text, "30770000");
    EXPECT_EQ(flows[0]["mean_ps"].text, "30770000.500");
    EXPECT_EQ(flows[0]["max_ps"].text, "30770001");
    EXPECT_EQ(flows[0]["jitter_ps"].text, "1");
    EXPECT_EQ(flows[0]["stddev_ps"].text, "0.707");
    EXPECT_EQ(flows[1]["class"].text, "BE");
    EXPECT_EQ(j["transmitted"]["TT"].text, "1");
    EXPECT_EQ(j["transmitted"]["PCF"].text, "0");
    EXPECT_EQ(j["delivered"]["TT"].text, "2");
    EXPECT_EQ(j["delivered"]["BE"].text, "1");
    EXPECT_EQ(j["aborted"]["BE"].text, "0");
    const json& drops = j["drops"];
    ASSERT_EQ(drops.items.size(), 1u);
    EXPECT_EQ(drops[0]["class"].text, "BE");
    EXPECT_EQ(drops[0]["reason"].text, "queue_full");
    EXPECT_EQ(drops[0]["device"].text, "sw0");
    EXPECT_EQ(drops[0]["count"].text, "2");
    EXPECT_EQ(j["total_dropped"].text, "2");
}

TEST(latency_stats, empty_json_parses) {
    latency_stats s(test::test_network());
    const std::string path = test::scratch_dir("latency_stats_empty_json") + "/latency.json";
    s.write_json(path);
    const json j = json_parser(read_file(path)).parse();
    EXPECT_TRUE(j["flows"].items.empty());
    EXPECT_TRUE(j["drops"].items.empty());
    EXPECT_EQ(j["total_dropped"].text, "0");
}

TEST(latency_stats, names_are_escaped_in_csv_and_json) {
    network_names n = test::test_network();
    n.devices[node1].name = "ecu \"1\", left";
    latency_stats s(n);
    frame_pool pool;
    auto f = test::critical_frame(pool, traffic_class::tt, 1, 64);
    deliver(s, *f, node2, 0, 10);
    const std::string dir = test::scratch_dir("latency_stats_escape");
    s.write_csv(dir + "/l.csv");
    EXPECT_NE(read_file(dir + "/l.csv").find("TT,1,\"ecu \"\"1\"\", left\",node2,"), std::string::npos);
    s.write_json(dir + "/l.json");
    EXPECT_EQ(json_parser(read_file(dir + "/l.json")).parse()["flows"][0]["source"].text, "ecu \"1\", left");
}

TEST(latency_stats, unwritable_output_names_the_file) {
    latency_stats s(test::test_network());
    const std::string path = test::scratch_dir("latency_stats_unwritable") + "/no/such/dir/l.csv";
    try {
        s.write_csv(path);
        FAIL() << "no exception";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
    EXPECT_THROW(s.write_json(path), std::runtime_error);
}

} // namespace
} // namespace tte
