#include "ttethernet/sync/sync_types.h"

namespace tte {

const char* to_string(sync_role_kind k) {
    switch (k) {
    case sync_role_kind::none: return "none";
    case sync_role_kind::sm: return "SM";
    case sync_role_kind::cm: return "CM";
    case sync_role_kind::sc: return "SC";
    }
    return "?";
}

const char* to_string(sync_state s) {
    switch (s) {
    case sync_state::init: return "INIT";
    case sync_state::integrate: return "INTEGRATE";
    case sync_state::unsync: return "UNSYNC";
    case sync_state::wait_4_cycle_start: return "WAIT_4_CYCLE_START";
    case sync_state::ca_enabled: return "CA_ENABLED";
    case sync_state::wait_4_in: return "WAIT_4_IN";
    case sync_state::tentative_sync: return "TENTATIVE_SYNC";
    case sync_state::sync: return "SYNC";
    case sync_state::stable: return "STABLE";
    case sync_state::flood: return "FLOOD";
    case sync_state::wait_4_cycle_start_cs: return "WAIT_4_CYCLE_START_CS";
    }
    return "?";
}

bool is_synchronised(sync_state s) { return s == sync_state::sync || s == sync_state::stable; }

// Bit-parallel count (without -mpopcnt, __builtin_popcount is a libgcc call).
std::uint32_t popcount(std::uint32_t m) {
    m = m - ((m >> 1) & 0x55555555u);
    m = (m & 0x33333333u) + ((m >> 2) & 0x33333333u);
    m = (m + (m >> 4)) & 0x0f0f0f0fu;
    return (m * 0x01010101u) >> 24;
}

} // namespace tte
