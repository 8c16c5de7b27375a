#include "ttethernet/sync/compression.h"

#include <algorithm>
#include <array>
#include <stdexcept>

namespace tte {
namespace {

// Midpoint of a <= b, rounded down to the earlier ps.
ps_t midpoint(ps_t a, ps_t b) { return a + (b - a) / 2; }

// FT of sorted pits p[0..n), n >= 1.
ps_t fault_tolerant_of_sorted(const ps_t* p, std::size_t n, five_input_rule rule5, std::uint32_t faulty_sms) {
    switch (n) {
    case 1: return p[0];
    case 2: return midpoint(p[0], p[1]);
    case 3: return p[1];
    case 4: return midpoint(p[1], p[2]);
    case 5: return rule5 == five_input_rule::median_p3 ? p[2] : midpoint(p[1], p[3]);
    default: {
        const std::size_t drop = std::max<std::size_t>(faulty_sms, 1);
        return midpoint(p[drop], p[n - 1 - drop]);
    }
    }
}

} // namespace

ps_t fault_tolerant_value(std::vector<ps_t> p, five_input_rule rule5, std::uint32_t faulty_sms) {
    if (p.empty()) throw std::invalid_argument("fault_tolerant_value: no inputs");
    std::sort(p.begin(), p.end());
    return fault_tolerant_of_sorted(p.data(), p.size(), rule5, faulty_sms);
}

ps_t fault_tolerant_value(const ps_t* pits, std::size_t n, five_input_rule rule5, std::uint32_t faulty_sms) {
    if (n == 0) throw std::invalid_argument("fault_tolerant_value: no inputs");
    std::array<ps_t, 64> local;
    if (n > local.size()) return fault_tolerant_value(std::vector<ps_t>(pits, pits + n), rule5, faulty_sms);
    std::copy(pits, pits + n, local.begin());
    std::sort(local.begin(), local.begin() + static_cast<std::ptrdiff_t>(n));
    return fault_tolerant_of_sorted(local.data(), n, rule5, faulty_sms);
}

std::uint32_t membership_or(const std::vector<std::uint32_t>& memberships) {
    std::uint32_t m = 0;
    for (std::uint32_t x : memberships) m |= x;
    return m;
}

compression_config compression_config::from(const sync_params& p) {
    compression_config c;
    c.observation_window = p.observation_window;
    c.max_observation_windows = p.max_observation_windows();
    c.calculation_overhead = p.calculation_overhead;
    c.rule5 = p.rule5;
    c.faulty_sms = p.faulty_sms;
    return c;
}

compression_instance::compression_instance(const compression_config& cfg, std::uint32_t ic, ps_t first_pit,
                                           std::uint32_t membership)
    : cfg_(cfg), ic_(ic), membership_(membership), window_start_(first_pit) {
    pits_.reserve(8);
    pits_.push_back(first_pit);
}

bool compression_instance::add(ps_t pit, std::uint32_t membership) {
    const ps_t last_window_end = window_start_ + cfg_.observation_window;
    if (!collecting_ && pit > last_window_end) return false;
    pits_.push_back(pit);
    membership_ |= membership;
    return true;
}

ps_t compression_instance::deadline() const {
    return collecting_ ? window_start_ + cfg_.observation_window : result().compressed_pit;
}

void compression_instance::close_window() {
    if (!collecting_) return;
    const bool further_pcf = pits_.size() > inputs_at_window_start_;
    if (further_pcf && windows_ < cfg_.max_observation_windows) {
        ++windows_;
        window_start_ += cfg_.observation_window;
        inputs_at_window_start_ = pits_.size();
    } else {
        collecting_ = false;
    }
}

compression_result compression_instance::result() const {
    compression_result r;
    r.integration_cycle = ic_;
    r.membership = membership_;
    r.fault_tolerant_pit = fault_tolerant_value(pits_.data(), pits_.size(), cfg_.rule5, cfg_.faulty_sms);
    r.compressed_pit = r.fault_tolerant_pit + cfg_.constant_delay();
    r.inputs = static_cast<std::uint32_t>(pits_.size());
    r.windows_used = windows_;
    return r;
}

void compression_instance::shift(ps_t delta) {
    for (ps_t& p : pits_) p += delta;
    window_start_ += delta;
}

} // namespace tte
