#include "cosim/components/acc/upper_controller.h"

#include <algorithm>
#include <stdexcept>

namespace tte::components {

const char* to_string(acc_mode m) { return m == acc_mode::speed ? "speed" : "spacing"; }

namespace {
void require_valid(const std::vector<std::string>& problems, const char* what) {
    if (problems.empty()) return;
    std::string msg = std::string(what) + ":";
    for (const auto& s : problems) msg += "\n  " + s;
    throw std::invalid_argument(msg);
}
} // namespace

upper_controller::upper_controller(const acc_params& p) : p_(p) { require_valid(p.check(), "upper_controller"); }

upper_outputs upper_controller::step(const upper_inputs& in) {
    upper_outputs out;
    const double a_speed = p_.speed_gain * (in.set_speed_mps - in.v_host_mps);
    double a = a_speed;
    mode_ = acc_mode::speed;
    if (in.target) {
        out.desired_gap_m = p_.standstill_gap_m + in.time_gap_s * in.v_host_mps;
        const double a_spacing = p_.gap_gain * (in.gap_m - out.desired_gap_m) + p_.range_rate_gain * in.rel_speed_mps;
        if (a_spacing < a_speed) {
            a = a_spacing;
            mode_ = acc_mode::spacing;
        }
    }
    out.a_des_mps2 = std::clamp(a, p_.min_accel_mps2, p_.max_accel_mps2);
    out.mode = mode_;
    return out;
}

} // namespace tte::components
