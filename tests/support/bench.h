#pragma once
// A network bench for one test: scenario text -> loaded, elaborated network with a
// recorder and latency statistics attached. SystemC allows one elaboration per process,
// and CTest runs each TEST in its own process (gtest_discover_tests), so each TEST builds
// at most one bench.
#include <memory>
#include <string>
#include <vector>

#include "cosim/elab/network_top.h"
#include "cosim/scenario/loader.h"
#include "traces/latency_stats.h"

namespace tte::test {

// Everything the network reports, in order.
class recorder : public network_observer {
  public:
    struct tx {
        port_id at;
        traffic_class cls;
        std::uint16_t vl;
        std::uint32_t seq;
        std::uint16_t size;
        ps_t first_bit, last_bit;
    };
    struct rx {
        std::uint16_t device;
        traffic_class cls;
        std::uint16_t vl;
        std::uint32_t seq;
        ps_t source_tx, when;
    };
    struct dropped {
        port_id at;
        traffic_class cls;
        std::uint16_t vl;
        std::uint32_t seq;
        drop_reason why;
        ps_t when;
    };
    std::vector<tx> transmits, aborts;
    std::vector<rx> deliveries;
    std::vector<dropped> drops;

    void on_transmit(port_id at, const frame& f, ps_t a, ps_t b) override {
        transmits.push_back({at, f.cls, f.vl, f.seq, f.size, a, b});
    }
    void on_abort(port_id at, const frame& f, ps_t a, ps_t b) override {
        aborts.push_back({at, f.cls, f.vl, f.seq, f.size, a, b});
    }
    void on_drop(port_id at, const frame& f, drop_reason why, ps_t t) override {
        drops.push_back({at, f.cls, f.vl, f.seq, why, t});
    }
    void on_deliver(std::uint16_t d, const frame& f, ps_t t) override {
        deliveries.push_back({d, f.cls, f.vl, f.seq, f.source_tx, t});
    }

    // Transmissions from device `dev` (by index), optionally only of one class/VL.
    std::vector<tx> sent_by(std::uint16_t dev, traffic_class cls, int vl = -1) const;
    std::vector<rx> delivered_to(std::uint16_t dev, traffic_class cls, int vl = -1) const;
};

class bench {
  public:
    // Loads `yaml` (failing the test with every diagnostic if it does not load) and elaborates.
    explicit bench(const std::string& yaml, const cosim::load_options& options = {});
    ~bench();
    void run();                 // the scenario's duration
    void run_for(ps_t t);
    const cosim::scenario& scenario() const { return scenario_; }
    int device(const std::string& name) const;   // index
    cosim::network_top& top() { return *top_; }
    recorder rec;
    std::unique_ptr<traces::latency_stats> stats;

  private:
    cosim::scenario scenario_;
    std::unique_ptr<cosim::network_top> top_;
};

} // namespace tte::test
