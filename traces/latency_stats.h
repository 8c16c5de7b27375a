#pragma once
// End-to-end latency and frame counts, collected from the observer hooks.
//
// Latency of a delivered frame = on_deliver time − frame.source_tx, i.e. from the first bit
// leaving the source end system to the moment the destination end system hands the frame to
// its host (on_deliver, which the models report at the last bit received, or at the end of a
// receive window where one applies). Frames without source_tx (< 0) are counted as delivered
// but carry no latency sample.
//
// Flows are keyed by (traffic class, VL id — the CT-ID for TT/RC/PCF, the BE flow number
// (frame.vl) for BE —, destination device). The source shown is frame.source_device of the
// first frame of the flow. Statistics are exact: min/max in integer ps; mean and variance
// from 128-bit integer sums of (latency − first latency of the flow), so rounding happens
// only when a value is printed. Jitter = max − min; stddev is the sample standard deviation
// (n − 1 in the denominator; 0 for fewer than two samples).
//
// Counts: transmitted(c) = on_transmit calls, i.e. frame-hops (one frame crossing one link),
// including transmissions later aborted; aborted(c) = on_abort calls; delivered(c) =
// on_deliver calls; drops per (class, reason, device reporting the drop).
#include <array>
#include <cstdint>
#include <iosfwd>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "traces/key_index.h"
#include "ttethernet/core/observer.h"

namespace tte::traces {

struct flow_stats {
    traffic_class cls = traffic_class::tt;
    std::uint16_t vl = 0;
    std::uint16_t source_device = 0;
    std::uint16_t destination_device = 0;
    std::uint64_t count = 0;   // latency samples
    ps_t min = 0;
    ps_t max = 0;

    ps_t jitter() const { return max - min; }
    long double mean_ps() const;       // exact to well below 1 ps
    ps_t mean_ps_rounded() const;      // nearest ps (halves away from zero), exact
    long double stddev_ps() const;     // sample standard deviation

    void add(ps_t latency);

    // Exact accumulators, relative to the first sample (keeps the squares small).
    ps_t reference = 0;
    __int128 sum_offsets = 0;
    unsigned __int128 sum_squared_offsets = 0;
};

class latency_stats final : public tte::network_observer {
  public:
    explicit latency_stats(const network_names& names);

    void on_transmit(port_id at, const frame& f, ps_t first_bit, ps_t last_bit) override;
    void on_abort(port_id at, const frame& f, ps_t first_bit, ps_t when) override;
    void on_drop(port_id at, const frame& f, drop_reason why, ps_t when) override;
    void on_deliver(std::uint16_t device, const frame& f, ps_t when) override;

    // --- queries ---
    const flow_stats* find(traffic_class c, std::uint16_t vl, std::uint16_t dest_device) const;
    std::vector<const flow_stats*> flows() const;   // ordered by (class, vl, destination)
    std::uint64_t transmitted(traffic_class c) const { return transmitted_[index(c)]; }
    std::uint64_t aborted(traffic_class c) const { return aborted_[index(c)]; }
    std::uint64_t aborted() const;
    std::uint64_t delivered(traffic_class c) const { return delivered_[index(c)]; }
    std::uint64_t delivered_without_source_tx() const { return no_source_tx_; }
    std::uint64_t dropped(drop_reason r) const;
    std::uint64_t dropped(traffic_class c, drop_reason r) const;
    std::uint64_t dropped(traffic_class c, drop_reason r, std::uint16_t device) const;
    std::uint64_t total_dropped() const;

    // --- reports ---
    // Fixed-width text: one line per flow (times in µs with 6 decimals, i.e. exact ps),
    // then frames per class, then drops per reason ("no drops" when none).
    void print_summary(std::ostream& out) const;
    // One row per flow: class,vl,source,destination,count,min_ps,mean_ps,max_ps,jitter_ps,stddev_ps
    // (mean and stddev with 3 decimals). Throws std::runtime_error if the file cannot be written.
    void write_csv(const std::string& path) const;
    // The flows plus counts and drops, as one JSON object (see traces/README.md).
    void write_json(const std::string& path) const;

  private:
    using flow_key = std::tuple<std::uint8_t, std::uint16_t, std::uint16_t>;  // class, vl, destination
    using drop_key = std::tuple<std::uint8_t, std::uint8_t, std::uint16_t>;   // class, reason, device
    static std::size_t index(traffic_class c) { return static_cast<std::size_t>(c); }
    std::string device_name(std::uint16_t device) const;

    // (class, vl or reason, device) packed into one integer, for the hash look-ups below.
    static std::uint64_t pack(std::uint8_t a, std::uint16_t b, std::uint16_t c) {
        return std::uint64_t{a} << 32 | std::uint64_t{b} << 16 | c;
    }

    network_names names_;
    std::map<flow_key, flow_stats> flows_;   // a map: reports come out in a fixed order
    std::map<drop_key, std::uint64_t> drops_;
    // Every delivery and drop finds its entry here in O(1) rather than by a tree search;
    // map nodes never move, so the pointers stay valid.
    key_index<flow_stats> flow_index_;
    key_index<std::uint64_t> drop_index_;
    std::array<std::uint64_t, traffic_class_count> transmitted_{};
    std::array<std::uint64_t, traffic_class_count> aborted_{};
    std::array<std::uint64_t, traffic_class_count> delivered_{};
    std::uint64_t no_source_tx_ = 0;
};

} // namespace tte::traces
