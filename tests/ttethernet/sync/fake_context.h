#pragma once
// A hand-driven sync_context for testing the AS6802 roles without a SystemC kernel.
//
// Two time scales:
//   real  - the reference ("simulation") time of the test; it only moves forward;
//   local - the device's clock, local = real + offset. The role moves it with step_clock()
//           (a step changes the offset); it never drifts.
// Timers are kept in local time, as sync_context promises: a step moves them in real time,
// and a timer whose local time has already passed fires at once. PCFs can be injected at a
// local time (they behave like timers) or at a real time (they do not move with steps:
// useful when other devices' timing sets the arrival, as in a network).
//
// run_until_real()/run_for()/run_until_local() deliver every due event in time order;
// events at the same real time run in the order they were scheduled (a re-armed timer
// counts as newly scheduled), ranked timers before all others. Everything the role does is
// recorded with both times.
#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "ttethernet/sync/sync_types.h"

namespace tte::test {

inline pcf_fields make_pcf(pcf_type type, std::uint32_t integration_cycle, std::uint32_t membership,
                           std::uint8_t sync_domain = 2, std::uint8_t sync_priority = 4) {
    pcf_fields f;
    f.type = static_cast<std::uint8_t>(type);
    f.integration_cycle = integration_cycle;
    f.membership_new = membership;
    f.sync_domain = sync_domain;
    f.sync_priority = sync_priority;
    return f;
}

// Membership with bits 0..n-1 set (SMs 0..n-1).
inline std::uint32_t first_bits(std::uint32_t n) { return n >= 32 ? 0xFFFFFFFFu : (1u << n) - 1; }

class fake_context final : public sync_context {
  public:
    struct state_change {
        ps_t real, local;
        sync_state from, to;
        std::string reason;
    };
    struct dispatched {
        ps_t real, local;
        pcf_fields fields;
    };
    struct clock_step {
        ps_t real, local_before, delta;
        std::string why;
    };

    std::vector<state_change> states;
    std::vector<dispatched> sent;
    std::vector<clock_step> steps;
    std::uint64_t timers_fired = 0;
    // Optional hook called after each dispatch is recorded (e.g. to loop PCFs back).
    std::function<void(const dispatched&)> on_dispatch;

    explicit fake_context(ps_t local_at_real_zero = 0) : offset_(local_at_real_zero) {}

    void attach(sync_role& role) { role_ = &role; }

    // --- time -------------------------------------------------------------------------
    ps_t real_now() const { return real_; }
    ps_t local_now() const override { return real_ + offset_; }
    ps_t offset() const { return offset_; }

    // --- stimulus ---------------------------------------------------------------------
    void inject_at_local(ps_t local, const pcf_fields& f, std::uint16_t port = 0) {
        pending_.push_back({true, local, {f, 0, port}, next_seq_++});
    }
    void inject_at_real(ps_t real, const pcf_fields& f, std::uint16_t port = 0) {
        pending_.push_back({false, real, {f, 0, port}, next_seq_++});
    }

    // Deliver every event due at or before real time `real`, then stand at `real`.
    void run_until_real(ps_t real) {
        while (fire_next([&] { return real; })) {
        }
        if (real_ < real) real_ = real;
    }
    void run_for(ps_t d) { run_until_real(real_ + d); }
    // Deliver events until the local clock reads `local` (re-evaluated after every step).
    void run_until_local(ps_t local) {
        while (fire_next([&] { return local - offset_; })) {
        }
        if (local_now() < local) real_ = local - offset_;
    }

    // --- inspection -------------------------------------------------------------------
    bool timer_pending(std::uint32_t id) const { return id < timers_.size() && timers_[id].has_value(); }
    ps_t timer_at(std::uint32_t id) const { return timers_.at(id)->at; }
    std::vector<dispatched> sent_of(pcf_type t) const {
        std::vector<dispatched> out;
        for (const auto& d : sent)
            if (d.fields.type == static_cast<std::uint8_t>(t)) out.push_back(d);
        return out;
    }
    // The first recorded change into `to` (nullptr if none).
    const state_change* first_change_to(sync_state to) const {
        for (const auto& s : states)
            if (s.to == to) return &s;
        return nullptr;
    }
    // "FROM->TO (reason)" lines, for readable failure messages.
    std::string state_log() const {
        std::string out;
        for (const auto& s : states)
            out += std::to_string(s.real) + " ps: " + to_string(s.from) + " -> " + to_string(s.to) + " (" + s.reason +
                   ")\n";
        return out;
    }

    // --- sync_context -----------------------------------------------------------------
    void set_timer(std::uint32_t id, ps_t at) override { timers_.at(id) = timer{at, next_seq_++}; }
    // Before everything else due at the same time, by rank (as the device orders them).
    void set_ranked_timer(std::uint32_t id, ps_t at, std::uint32_t rank) override {
        timers_.at(id) = timer{at, rank};
    }
    void cancel_timer(std::uint32_t id) override { timers_.at(id).reset(); }
    void dispatch_pcf(const pcf_fields& f) override {
        dispatched d{real_, local_now(), f};
        d.fields.transparent_clock = 0;   // the originator sends TC = 0
        sent.push_back(d);
        if (on_dispatch) on_dispatch(sent.back());
    }
    void step_clock(ps_t delta, const char* why) override {
        steps.push_back({real_, local_now(), delta, why ? why : ""});
        offset_ += delta;
    }
    void state_changed(sync_state from, sync_state to, const char* reason) override {
        states.push_back({real_, local_now(), from, to, reason ? reason : ""});
    }

  private:
    struct timer {
        ps_t at;   // local
        std::uint64_t seq;
    };
    struct injection {
        bool local;   // `at` is local time (else real time)
        ps_t at;
        permanent_pcf pcf;
        std::uint64_t seq;
    };

    // Fire the earliest event due at or before the real time `limit()` returns; false if none.
    template <class Limit>
    bool fire_next(Limit limit) {
        enum { none, a_timer, an_injection } kind = none;
        std::size_t which = 0;
        ps_t best_real = 0;
        std::uint64_t best_seq = 0;
        auto consider = [&](ps_t real_at, std::uint64_t seq, decltype(kind) k, std::size_t i) {
            real_at = real_at < real_ ? real_ : real_at;   // already passed: fires at once
            if (kind == none || real_at < best_real || (real_at == best_real && seq < best_seq)) {
                kind = k;
                which = i;
                best_real = real_at;
                best_seq = seq;
            }
        };
        for (std::size_t i = 0; i < timers_.size(); ++i)
            if (timers_[i]) consider(timers_[i]->at - offset_, timers_[i]->seq, a_timer, i);
        for (std::size_t i = 0; i < pending_.size(); ++i)
            consider(pending_[i].local ? pending_[i].at - offset_ : pending_[i].at, pending_[i].seq, an_injection, i);
        if (kind == none || best_real > limit()) return false;

        real_ = best_real;
        if (kind == a_timer) {
            ++timers_fired;
            timers_[which].reset();
            if (role_) role_->on_timer(static_cast<std::uint32_t>(which));
        } else {
            permanent_pcf p = pending_[which].pcf;
            pending_.erase(pending_.begin() + static_cast<std::ptrdiff_t>(which));
            p.permanence_pit = local_now();
            if (role_) role_->on_permanent(p);
        }
        return true;
    }

    sync_role* role_ = nullptr;
    ps_t real_ = 0;
    ps_t offset_ = 0;
    std::uint64_t next_seq_ = timer_ranks;   // below: ranked timers
    std::array<std::optional<timer>, 32> timers_{};
    std::vector<injection> pending_;
};

} // namespace tte::test
