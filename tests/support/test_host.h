#pragma once
// A scripted Ethernet host for model tests: it puts given frames on its wire at given
// instants (ignoring its own queueing) and records what it receives. It lets a test send
// traffic a real end system never would: too early, too late, too often.
#include <vector>

#include <systemc>

#include "ttethernet/link/eth_protocol.h"

namespace tte::test {

class test_host : public sc_core::sc_module, private eth_receiver_if, private eth_sender_if {
  public:
    SC_HAS_PROCESS(test_host);
    eth_initiator_socket tx;
    eth_target_socket rx;

    struct received {
        frame_ref frame;
        ps_t last_bit;
    };
    std::vector<received> inbox;

    explicit test_host(sc_core::sc_module_name name) : sc_core::sc_module(name), tx("tx"), rx("rx") {
        tx.bind(static_cast<eth_sender_if&>(*this));
        rx.bind(static_cast<eth_receiver_if&>(*this));
        SC_THREAD(script);
    }
    // Queue a frame to start at `first_bit` (simulation time); call before sc_start.
    void send_at(ps_t first_bit, frame_ref f) { plan_.push_back({first_bit, std::move(f)}); }

  private:
    void script() {
        for (auto& [t, f] : plan_) {
            const ps_t now = now_ps();
            if (t > now) wait(to_sc(t - now));
            eth_transaction txn{eth_command::start, f, now_ps()};
            sc_core::sc_time zero = sc_core::SC_ZERO_TIME;
            tx->b_transport(txn, zero);
        }
    }
    void b_transport(eth_transaction& txn, sc_core::sc_time&) override {
        inbox.push_back({txn.frame, now_ps()});
    }
    std::vector<std::pair<ps_t, frame_ref>> plan_;
};

} // namespace tte::test
