#pragma once
// ACC lower level (paper Fig. 8, Rajamani ch. 6): throttle or brake for a desired
// acceleration, from the inverse of the nominal vehicle model.
//
//   F = m_eff a_cmd + drag(v) + rolling       force wanted at the road
//   throttle: T_engine = F r / (ratio eta), throttle = T_engine / T_full(rpm(v))
//   brake:    brake = brake_gain (-F)
//   a_cmd = a_des + accel_feedback_gain (a_des - a_measured)   (optional)
//
// Pedal choice with hysteresis: in throttle mode it switches to the brake only when
// F < -hysteresis m_eff, in brake mode back to the throttle only when F > +hysteresis m_eff;
// inside the band the active pedal is released (the car coasts on drag and rolling).
// Outputs are clamped to [0, 1]; exactly one of throttle, brake can be non-zero.
#include "cosim/components/acc/acc_params.h"

namespace tte::components {

enum class pedal { throttle, brake };
const char* to_string(pedal p);

struct lower_inputs {
    double a_des_mps2 = 0;
    double v_host_mps = 0;
    double a_measured_mps2 = 0;   // used only if accel_feedback_gain > 0
};

struct lower_outputs {
    double throttle = 0;
    double brake = 0;
    pedal active = pedal::throttle;
    double force_n = 0;           // force wanted at the road
};

class lower_controller {
  public:
    // Throws std::invalid_argument listing every problem of p.check().
    explicit lower_controller(const acc_params& p);
    lower_outputs step(const lower_inputs& in);
    pedal active() const { return active_; }
    void reset() { active_ = pedal::throttle; }

    // The nominal model's full-throttle tractive force at v, N (for tests and planning).
    double full_throttle_force(double v_mps) const;
    double resistance(double v_mps) const;   // drag + rolling, N

  private:
    acc_params p_;
    pedal active_ = pedal::throttle;
};

} // namespace tte::components
