#pragma once
// ACC upper level (paper Fig. 8, Rajamani ch. 5): the desired acceleration of the host.
//
//   speed control     a_v = speed_gain (v_set - v_host)
//   spacing control   a_s = gap_gain (gap - (standstill_gap + time_gap v_host))
//                         + range_rate_gain (v_lead - v_host)
//   a_des = a_v without a target, min(a_v, a_s) with one, limited to [min, max] accel.
//
// Taking the minimum is the usual arbitration: it is speed control when the target is far
// or pulls away (a_s > a_v: the host never exceeds the set speed, also behind a faster lead)
// and spacing control as soon as keeping the time gap needs less acceleration than
// reaching the set speed; the switch is continuous in a_des (both laws agree there), so
// the change of mode causes no jump.
#include "cosim/components/acc/acc_params.h"

namespace tte::components {

enum class acc_mode { speed, spacing };
const char* to_string(acc_mode m);

struct upper_inputs {
    double v_host_mps = 0;
    bool target = false;          // radar has a target; gap and rel_speed are valid only then
    double gap_m = 0;
    double rel_speed_mps = 0;     // v_lead - v_host
    double set_speed_mps = 0;     // driver's setting
    double time_gap_s = 0;        // driver's setting, > 0
};

struct upper_outputs {
    double a_des_mps2 = 0;
    acc_mode mode = acc_mode::speed;
    double desired_gap_m = 0;     // 0 without a target
};

class upper_controller {
  public:
    // Throws std::invalid_argument listing every problem of p.check().
    explicit upper_controller(const acc_params& p);
    // One sample: stateless apart from the mode it reports.
    upper_outputs step(const upper_inputs& in);
    acc_mode mode() const { return mode_; }
    void reset() { mode_ = acc_mode::speed; }

  private:
    acc_params p_;
    acc_mode mode_ = acc_mode::speed;
};

} // namespace tte::components
