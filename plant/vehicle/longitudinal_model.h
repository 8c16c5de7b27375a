#pragma once
// Point-mass longitudinal vehicle model (Eigen). State x = [position, speed, throttle
// actuator, brake actuator]; the actuators follow their commands with a first-order lag.
//
//   m_eff dv/dt = F_tyre - drag(v) - rolling,   F_tyre = drive(v, u_t) - brake(u_b)
//   drive = u_t T_map(rpm(v)) ratio eta / r,  brake = u_b T_brake / r,
//   |F_tyre| <= mu m g (tyre-road friction; all four wheels brake),
//   m_eff = m + 4 I_wheel / r^2 (the wheels' rotational inertia, as in ode_vehicle).
//
// Resistances only ever oppose motion: a car at rest stays at rest unless the drive
// exceeds brake + rolling, and no force reverses it (a step that would end with v < 0 ends
// at v = 0, at the instant the speed reached zero).
#include <Eigen/Core>

#include "plant/vehicle/host_vehicle.h"
#include "plant/vehicle/vehicle_params.h"

namespace tte::plant {

class longitudinal_model : public host_vehicle {
  public:
    // Throws std::invalid_argument listing every bad parameter or initial value.
    longitudinal_model(const vehicle_params& p, double x0_m, double v0_mps);

    void set_commands(double throttle, double brake) override;
    void step(double dt_s) override;
    double position() const override { return state_[0]; }
    double speed() const override { return state_[1]; }
    double acceleration() const override { return accel_; }
    double throttle_actuator() const { return state_[2]; }
    double brake_actuator() const { return state_[3]; }
    // Net longitudinal force at speed v with actuator positions ut, ub (moving, v >= 0), N.
    double net_force(double v_mps, double ut, double ub) const;

  private:
    vehicle_params p_;
    double m_eff_;
    Eigen::Vector4d state_;
    double throttle_cmd_ = 0, brake_cmd_ = 0;
    double accel_ = 0;
};

} // namespace tte::plant
