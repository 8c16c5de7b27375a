#pragma once
// Vocabulary shared by the AS6802 synchronisation roles (as6802.md §3–§5): states,
// parameters, and the interface through which a role uses its device.
//
// The roles (sm_role, cm_role, sc_role) are plain C++: they never touch the SystemC kernel.
// Their device gives them a local clock, one-shot timers in local time, PCF dispatch and
// clock steps through `sync_context`; in tests a fake context drives them by hand.
//
// Local time. The device's local clock counts picoseconds and is only ever stepped by the
// role. Its value modulo the cluster cycle IS the AS6802 state: local mod cluster_cycle =
// local_integration_cycle x int_cycle_duration + position in the cycle. So the cycle number
// and the in-cycle pit are derived (cycle_of, position_in_cycle), and "local_clock := X;
// local_integration_cycle := n" (as6802.md §3.7, §4) is one step of the clock, computed by
// alignment_step(). TT schedules, whose periods divide the cluster cycle, then line up on
// every device that agrees on the cycle number.
#include <cstdint>

#include "ttethernet/core/frame.h"

namespace tte {

enum class sync_role_kind : std::uint8_t { none, sm, cm, sc };
const char* to_string(sync_role_kind k);

// Union of the SM, CM (standard and high integrity) and SC states; the encoding of the
// first nine follows the SJA1105 sync-engine register (as6802.md §4.4).
enum class sync_state : std::uint8_t {
    init = 0,                 // before power-on
    integrate = 1,
    unsync = 2,
    wait_4_cycle_start = 3,
    ca_enabled = 4,           // SI CM
    wait_4_in = 5,            // SI CM
    tentative_sync = 6,
    sync = 7,
    stable = 8,
    flood = 9,                // SM
    wait_4_cycle_start_cs = 10,   // SM
};
const char* to_string(sync_state s);
bool is_synchronised(sync_state s);   // sync or stable

enum class pcf_type : std::uint8_t { integration = 0x2, coldstart = 0x4, coldstart_ack = 0x8 };

enum class integrity : std::uint8_t { standard, high };
// Compression of five inputs (as6802.md §3.4, §9): CoRE4INET (p2+p4)/2 or the median p3.
enum class five_input_rule : std::uint8_t { midpoint_p2_p4, median_p3 };

// Popcount thresholds (as6802.md §4.2–§4.5). Defaults are filled in by derive_sync_params()
// (sync_params.h), N = max_pcf_membership, f = faulty_sms:
//   [S] N - f (>= 1): entering or staying synchronised; f silent SMs are tolerated;
//   [W] f + 1 (<= N - f): tentative/wait entry; at least one correct SM vouches;
//   [A] f + 1 (<= N): asynchronous clique detection; f faulty SMs alone cannot trigger it.
// The C4 examples set every threshold to N (configure them so to reproduce C4).
struct sync_thresholds {
    // SM
    std::uint32_t sm_integrate_to_sync = 0, sm_integrate_to_wait = 0;           // [S], [W]
    std::uint32_t sm_unsync_to_sync = 0, sm_unsync_to_tentative = 0;            // [S], [W]
    std::uint32_t sm_tentative_to_sync = 0, sm_tentative_sync_sync = 0, sm_tentative_sync_async = 0;   // [S], [W], [A]
    std::uint32_t sm_sync_sync = 0, sm_sync_async = 0;                          // [S], [A]
    std::uint32_t sm_stable_sync = 0, sm_stable_async = 0;                      // [S], [A]
    std::uint32_t sm_wait_async = 0;                                            // [W]
    // CM
    std::uint32_t cm_integrate_to_sync = 0, cm_integrate_to_wait = 0;           // [S], [W]
    std::uint32_t cm_unsync_to_sync = 0, cm_unsync_to_tentative = 0;            // [S], [W]
    std::uint32_t cm_wait_sync = 0;                                             // [W]
    std::uint32_t cm_tentative_to_sync = 0, cm_tentative_sync_sync = 0, cm_tentative_sync_async = 0;   // [S], [W], [A]
    std::uint32_t cm_sync_sync = 0, cm_sync_async = 0;                          // [S], [A]
    std::uint32_t cm_stable_sync = 0, cm_stable_async = 0;                      // [S], [A]
    // SC
    std::uint32_t sc_integrate_to_sync = 0;                                     // [S]
    std::uint32_t sc_sync_sync = 0, sc_sync_async = 0;                          // [S], [A]
    std::uint32_t sc_stable_sync = 0, sc_stable_async = 0;                      // [S], [A]
};

// Every parameter of one synchronisation domain. Times are local-clock picoseconds; pits
// are offsets within the integration cycle (as6802.md §3.5, §4.1).
struct sync_params {
    // --- configuration (scenario) ---
    ps_t int_cycle_duration = 0;
    std::uint32_t max_integration_cycles = 1;   // cluster cycle = this x int_cycle_duration
    ps_t precision = 0;                         // P
    ps_t max_transmission_delay = 0;            // mtd (one cluster-wide value)
    ps_t observation_window = 0;                // OW (default P)
    std::uint32_t faulty_sms = 0;               // f, 0..2: up to f+1 observation windows
    ps_t calculation_overhead = 0;
    ps_t cm_hardware_delay = 0;
    integrity mode = integrity::standard;
    five_input_rule rule5 = five_input_rule::midpoint_p2_p4;
    std::uint8_t sync_domain = 2;
    std::uint8_t sync_priority = 4;
    std::uint32_t max_pcf_membership = 0;       // number of SMs (bits in use)
    bool relative_clique_detection = true;
    std::uint32_t num_stable_cycles = 3;
    std::uint32_t num_unstable_cycles = 0;
    bool sm_sync_to_stable_enabled = true, sm_tent_to_stable_enabled = true, stable_ca_enabled = true;
    bool cm_sync_to_stable_enabled = true, sc_sync_to_stable_enabled = true;
    std::uint32_t cv_local_integration_cycle = 0;

    // --- timing chain (derived unless configured) ---
    ps_t dispatch_delay = 0;                 // CM: compressed pit -> dispatch (2P + 1 tick)
    ps_t compression_master_delay = 0;       // max_OW*OW + calc + dispatch_delay (+ hw delay)
    ps_t acceptance_window = 0;              // AW: 2P (f <= 1) or 3P (f = 2)
    ps_t clock_corr_delay = 0;               // 2P + 1 tick (3P + 1 tick for f = 2)
    ps_t sm_dispatch_pit = 0;
    ps_t cm_scheduled_pit = 0;               // mtd + max_OW*OW + calc
    ps_t cm_clock_corr_pit = 0;              // cm_scheduled_pit + dispatch_delay
    ps_t cm_sync_eval_pit = 0;               // cm_scheduled_pit + AW/2
    ps_t smc_scheduled_receive_pit = 0;      // sm_dispatch_pit + 2*mtd + cmd
    ps_t smc_sync_eval_pit = 0;              // smc_scheduled_receive_pit + AW/2
    ps_t smc_clock_corr_pit = 0;             // smc_scheduled_receive_pit + clock_corr_delay

    // --- timeouts (defaults: sync_params.h) ---
    ps_t sm_listen_timeout = 0, sm_coldstart_timeout = 0;                             // int_cycle_duration
    ps_t sm_restart_timeout_sync = 0, sm_restart_timeout_async = 0, sm_restart_timeout = 0;   // int_cycle_duration
    ps_t cs_offset = 0;              // 2*mtd + cmd + 84 byte times (64-byte PCF + preamble + IFG)
    ps_t ca_offset = 0;              // cm_ca_enabled_timeout (must be >= it)
    ps_t ca_round_trip = 0;          // 2*mtd + cmd + cm_hardware_delay + P
    ps_t ca_acceptance_window = 0;   // 2P
    ps_t cm_listen_timeout = 0, cm_restart_timeout = 0;                               // int_cycle_duration
    ps_t cm_ca_enabled_timeout = 0;  // num_channels*(2*mtd + cs_offset + cmd) + P
    ps_t cm_wait_4_in_timeout = 0;   // 2*mtd + ca_offset + cmd + P
    ps_t tick = 80 * ps_per_ns;              // granularity for the "+1" terms

    sync_thresholds thresholds;

    std::uint32_t max_observation_windows() const { return faulty_sms + 1; }
    ps_t cluster_cycle() const { return int_cycle_duration * static_cast<ps_t>(max_integration_cycles); }
};

// A PCF that has become permanent at this device (as6802.md §3.3).
struct permanent_pcf {
    pcf_fields fields;
    ps_t permanence_pit = 0;   // local time at which it became permanent (== now when delivered)
    std::uint16_t port = 0;    // receiving port (= channel)
};

// What a role may ask of its device.
class sync_context {
  public:
    virtual ~sync_context() = default;
    virtual ps_t local_now() const = 0;
    // One-shot timer `id` (role-defined, < 32) at local time `at`; replaces a pending timer
    // with the same id. A time already passed fires at once (after the current call).
    virtual void set_timer(std::uint32_t id, ps_t at) = 0;
    // Like set_timer, for a timer that runs before every other action due at the same local
    // time however late it was armed (such timers among themselves by `rank`, < 16). A timer
    // armed only when needed (smc_rounds' lazy async events) then runs where one re-armed a
    // cycle earlier would have.
    static constexpr std::uint32_t timer_ranks = 16;
    virtual void set_ranked_timer(std::uint32_t id, ps_t at, std::uint32_t rank) = 0;
    virtual void cancel_timer(std::uint32_t id) = 0;
    // Send a PCF now on every port (TC starts at 0; the device accumulates it).
    virtual void dispatch_pcf(const pcf_fields& f) = 0;
    // Step the local clock: local += delta (both a correction and "local_clock := X").
    // Pending timers stay at their local times and fire accordingly.
    virtual void step_clock(ps_t delta, const char* why) = 0;
    virtual void state_changed(sync_state from, sync_state to, const char* reason) = 0;
};

// Aligned to cache lines: a role's per-event fields (its state, the cycle timers' instants)
// then take two lines, not three (an end system's role is cold in a large network).
class alignas(64) sync_role {
  public:
    virtual ~sync_role() = default;
    virtual void power_on() = 0;
    virtual void on_permanent(const permanent_pcf& p) = 0;
    virtual void on_timer(std::uint32_t id) = 0;
    virtual sync_state state() const = 0;
    virtual sync_role_kind kind() const = 0;
    // Integration cycle number the device is in (valid while synchronised).
    virtual std::uint32_t local_integration_cycle() const = 0;
};

std::uint32_t popcount(std::uint32_t membership);

// Position of local time `local` within its integration cycle, 0 .. int_cycle_duration-1.
inline ps_t position_in_cycle(ps_t local, const sync_params& p) {
    const ps_t r = local % p.int_cycle_duration;
    return r < 0 ? r + p.int_cycle_duration : r;
}
// local_integration_cycle at local time `local`, 0 .. max_integration_cycles-1.
inline std::uint32_t cycle_of(ps_t local, const sync_params& p) {
    const ps_t c = p.cluster_cycle();
    ps_t r = local % c;
    if (r < 0) r += c;
    return static_cast<std::uint32_t>(r / p.int_cycle_duration);
}
// The clock step that makes `now` read integration cycle `cycle` at position `pit`, i.e.
// local' mod cluster = cycle * int_cycle + pit; the smallest such step in magnitude,
// in (-cluster/2, cluster/2].
inline ps_t alignment_step(ps_t now, std::uint32_t cycle, ps_t pit, const sync_params& p) {
    const ps_t c = p.cluster_cycle();
    const ps_t target = static_cast<ps_t>(cycle % p.max_integration_cycles) * p.int_cycle_duration + pit;
    ps_t cur = now % c;
    if (cur < 0) cur += c;
    ps_t d = (target - cur) % c;
    if (d > c / 2) d -= c;
    if (d <= -c / 2) d += c;
    return d;
}

} // namespace tte
